#pragma once

#include <QByteArray>
#include <QString>

namespace waymark::test {

/// The folder of the sample maps and other test data.
QString dataPath(const QString& relative);
/// The repository's root.
QString sourcePath(const QString& relative);
/// Writes `content` to `path`, creating folders; fails the test if it cannot.
void writeFile(const QString& path, const QByteArray& content);
QByteArray readFile(const QString& path);

} // namespace waymark::test
