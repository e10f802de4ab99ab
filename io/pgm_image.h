#pragma once

#include "model/result.h"

#include <QString>
#include <QtGlobal>

#include <cstdint>
#include <vector>

namespace waymark {

/// Header facts of a Netpbm greymap.
struct PgmInfo {
    int width = 0;
    int height = 0;
    int maxval = 0;     ///< 1..65535; above 255 samples are 16-bit
    bool ascii = false; ///< P2 (ASCII) rather than P5 (binary)
};

/// Receives a PGM row by row, top row first, without the whole image ever being held in memory.
class PgmRowSink {
public:
    virtual ~PgmRowSink() = default;
    /// Called once the header is read; an error stops decoding.
    virtual Status begin(const PgmInfo& info) = 0;
    /// Row `y` (0 = top) as 8-bit samples (maxval <= 255, binary files).
    virtual void row8(int y, const std::uint8_t* samples) = 0;
    /// Row `y` (0 = top) as samples in host byte order (16-bit files and all ASCII files).
    virtual void row16(int y, const std::uint16_t* samples) = 0;
};

/// Largest image accepted, in pixels: a header beyond this is refused before anything is allocated.
constexpr qint64 kMaxPgmPixels = qint64(1) << 31;

/// Decodes a P2 or P5 greymap (8 or 16 bit). Errors name the file and the byte offset or line; a header
/// that promises more pixels than the file holds is refused before decoding.
Status readPgm(const QString& path, PgmRowSink& sink);

/// A whole greymap in memory, top row first.
struct GreyImage {
    int width = 0;
    int height = 0;
    int maxval = 255;
    std::vector<std::uint16_t> pixels;

    std::uint16_t at(int x, int y) const {
        return pixels[std::size_t(y) * std::size_t(width) + std::size_t(x)];
    }
    friend bool operator==(const GreyImage&, const GreyImage&) = default;
};

Result<GreyImage> readPgmImage(const QString& path);

enum class PgmEncoding { Binary, Ascii };

/// Writes P5 or P2, 8-bit when maxval <= 255 else 16-bit big-endian; atomic (QSaveFile).
Status writePgm(const QString& path, const GreyImage& image, PgmEncoding encoding = PgmEncoding::Binary);

} // namespace waymark
