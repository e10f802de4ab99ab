#pragma once

#include "model/doorplate_template.h"

#include <QByteArray>
#include <QImage>
#include <QString>

#include <optional>

namespace waymark {

/// The decoders a printed code is checked with.
enum class CodeReader {
    Zxing,   ///< zxing-cpp: Data Matrix and QR; fast (the default)
    Libdmtx, ///< libdmtx: Data Matrix only; the encoder's own decoder, slower
};
QString toString(CodeReader reader);
std::optional<CodeReader> codeReaderFromString(const QString& text);

/// The bytes of the Data Matrix or QR code zxing-cpp finds in the image (which must show one code
/// upright, as a camera aimed at it would), or nullopt.
std::optional<QByteArray> readWithZxing(const QImage& image, Symbology symbology);

/// The bytes of the first Data Matrix libdmtx finds within `timeoutMs`, or nullopt.
std::optional<QByteArray> readWithLibdmtx(const QImage& image, int timeoutMs = 3000);

/// The reader asked for; libdmtx reads Data Matrix only, so QR always goes to zxing-cpp.
std::optional<QByteArray> readCode(const QImage& image, Symbology symbology, CodeReader reader);

} // namespace waymark
