#pragma once

#include <QByteArray>
#include <QString>

#include <cstddef>
#include <cstdint>

// Shared by the fuzz targets: the Qt application some readers need, and the scratch files through which
// path-based readers are fed (they are fuzzed the way they are used: through a file).
namespace waymark::fuzz {

/// A QCoreApplication, created once (QObject timers and signals need one; nothing here needs a display).
void ensureApplication();

/// A private folder for this process, removed at exit.
QString scratchDir();

/// Writes `size` bytes to `name` in the scratch folder (replacing what was there) and returns its path.
QString writeInput(const QString& name, const std::uint8_t* data, std::size_t size);
QString writeInput(const QString& name, const QByteArray& bytes);

/// The input as bytes (a deep copy: libFuzzer's buffer must not be kept).
inline QByteArray bytesOf(const std::uint8_t* data, std::size_t size) {
    return QByteArray(reinterpret_cast<const char*>(data), qsizetype(size));
}

/// Splits the input at its first newline: a header line (a topic, a file name) and the rest.
struct SplitInput {
    QByteArray head;
    QByteArray body;
};
SplitInput splitFirstLine(const std::uint8_t* data, std::size_t size);

} // namespace waymark::fuzz
