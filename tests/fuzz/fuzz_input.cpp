#include "fuzz_input.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <cstdlib>

namespace waymark::fuzz {

void ensureApplication() {
    if (QCoreApplication::instance())
        return;
    static int argc = 1;
    static char name[] = "waymark-fuzz";
    static char* argv[] = {name, nullptr};
    static QCoreApplication app(argc, argv);
}

QString scratchDir() {
    static QTemporaryDir dir(QDir::tempPath() + QStringLiteral("/waymark-fuzz-XXXXXX"));
    if (!dir.isValid())
        std::abort();
    return dir.path();
}

QString writeInput(const QString& name, const QByteArray& bytes) {
    const QString path = scratchDir() + QLatin1Char('/') + name;
    QFile file(path);
    // An input must reach the reader whole; a scratch file that cannot be written is a broken harness.
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate) || file.write(bytes) != bytes.size())
        std::abort();
    return path;
}

QString writeInput(const QString& name, const std::uint8_t* data, std::size_t size) {
    return writeInput(name, bytesOf(data, size));
}

SplitInput splitFirstLine(const std::uint8_t* data, std::size_t size) {
    const QByteArray all = bytesOf(data, size);
    const qsizetype newline = all.indexOf('\n');
    if (newline < 0)
        return {all, {}};
    return {all.left(newline), all.mid(newline + 1)};
}

} // namespace waymark::fuzz
