#include "test_files.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

#include <gtest/gtest.h>

namespace waymark::test {

QString dataPath(const QString& relative) {
    return QStringLiteral(WAYMARK_TEST_DATA_DIR "/") + relative;
}

QString sourcePath(const QString& relative) {
    return QStringLiteral(WAYMARK_SOURCE_DIR "/") + relative;
}

void writeFile(const QString& path, const QByteArray& content) {
    QDir().mkpath(QFileInfo(path).absolutePath());
    QFile file(path);
    ASSERT_TRUE(file.open(QIODevice::WriteOnly)) << path.toStdString();
    ASSERT_EQ(file.write(content), content.size());
}

QByteArray readFile(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    return file.readAll();
}

} // namespace waymark::test
