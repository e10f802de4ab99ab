#include "pgm_image.h"

#include "bounded_file.h"

#include <QFile>
#include <QSaveFile>

#include <algorithm>
#include <memory>

namespace waymark {

namespace {

// Small enough to stay in the L1/L2 cache between read() and the row sink, and below malloc's mmap
// threshold (fresh pages fault on every load), large enough for few syscalls.
constexpr qint64 kChunkBytes = qint64(64) << 10;

/// Buffered byte reader over a file that knows its offset and line, for headers and ASCII rasters.
class ByteReader {
public:
    explicit ByteReader(QFile& file)
        : m_file(file)
        , m_buffer(64 * 1024) {}

    int peek() {
        if (m_pos == m_end && !refill())
            return -1;
        return m_buffer[std::size_t(m_pos)];
    }
    int get() {
        const int c = peek();
        if (c >= 0) {
            ++m_pos;
            ++m_offset;
            if (c == '\n')
                ++m_line;
        }
        return c;
    }
    qint64 offset() const { return m_offset; }
    int line() const { return m_line; }

    /// Skips white space and '#' comments.
    void skipSpaceAndComments() {
        for (;;) {
            const int c = peek();
            if (c == '#') {
                while (peek() >= 0 && peek() != '\n')
                    get();
            } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f') {
                get();
            } else {
                return;
            }
        }
    }

    /// A decimal number of at most 9 digits, or -1 when there is none, -2 when too long.
    qint64 number() {
        qint64 value = 0;
        int digits = 0;
        while (peek() >= '0' && peek() <= '9') {
            value = value * 10 + (get() - '0');
            if (++digits > 9)
                return -2;
        }
        return digits == 0 ? -1 : value;
    }

private:
    bool refill() {
        const qint64 n = m_file.read(reinterpret_cast<char*>(m_buffer.data()), qint64(m_buffer.size()));
        m_pos = 0;
        m_end = std::max<qint64>(0, n);
        return m_end > 0;
    }

    QFile& m_file;
    std::vector<std::uint8_t> m_buffer;
    qint64 m_pos = 0;
    qint64 m_end = 0;
    qint64 m_offset = 0;
    int m_line = 1;
};

Error pgmError(const QString& path, const QString& location, const QString& message) {
    return Error{path, location, message, {}};
}

Error sampleAboveMaxval(const QString& path, const QString& location, int x, int y, int value, int maxval) {
    return pgmError(path, location,
                    QStringLiteral("pixel (%1, %2) (column, row from the top) has the value %3, above the "
                                   "maximum grey value %4 of the header")
                        .arg(x)
                        .arg(y)
                        .arg(value)
                        .arg(maxval));
}

Status readBinaryRaster(QFile& file, const QString& path, qint64 dataOffset, const PgmInfo& info,
                        PgmRowSink& sink) {
    const qint64 bytesPerSample = info.maxval > 255 ? 2 : 1;
    const qint64 rowBytes = qint64(info.width) * bytesPerSample;
    if (!file.seek(dataOffset))
        return Error::io(path, QStringLiteral("cannot seek to the pixel data: %1").arg(file.errorString()));
    const qint64 rowsPerChunk = std::max<qint64>(1, kChunkBytes / rowBytes);
    const auto chunk = std::make_unique_for_overwrite<std::uint8_t[]>(
        std::size_t(std::min<qint64>(rowsPerChunk, info.height) * rowBytes));
    std::vector<std::uint16_t> row16(bytesPerSample == 2 ? std::size_t(info.width) : 0);
    for (int y = 0; y < info.height;) {
        const int rows = int(std::min<qint64>(rowsPerChunk, info.height - y));
        const qint64 want = rows * rowBytes;
        const qint64 got = file.read(reinterpret_cast<char*>(chunk.get()), want);
        if (got != want)
            return pgmError(
                path, QStringLiteral("byte %1").arg(dataOffset + y * rowBytes + std::max<qint64>(0, got)),
                QStringLiteral("file ends inside the pixel data (row %1 of %2)").arg(y + 1).arg(info.height));
        for (int r = 0; r < rows; ++r) {
            const std::uint8_t* src = chunk.get() + r * rowBytes;
            const qint64 rowOffset = dataOffset + qint64(y + r) * rowBytes;
            if (bytesPerSample == 1) {
                // Sinks index tables of maxval + 1 entries: a larger sample must not reach them.
                if (info.maxval < 255 && *std::max_element(src, src + info.width) > info.maxval) {
                    const auto x = int(
                        std::find_if(src, src + info.width, [&](std::uint8_t v) { return v > info.maxval; }) -
                        src);
                    return sampleAboveMaxval(path, QStringLiteral("byte %1").arg(rowOffset + x), x, y + r,
                                             src[x], info.maxval);
                }
                sink.row8(y + r, src);
            } else {
                std::uint16_t top = 0;
                for (int x = 0; x < info.width; ++x) {
                    row16[std::size_t(x)] = std::uint16_t(src[2 * x] << 8 | src[2 * x + 1]);
                    top = std::max(top, row16[std::size_t(x)]);
                }
                if (top > info.maxval) {
                    const auto x = int(std::find_if(row16.begin(), row16.end(),
                                                    [&](std::uint16_t v) { return v > info.maxval; }) -
                                       row16.begin());
                    return sampleAboveMaxval(path, QStringLiteral("byte %1").arg(rowOffset + 2 * x), x, y + r,
                                             row16[std::size_t(x)], info.maxval);
                }
                sink.row16(y + r, row16.data());
            }
        }
        y += rows;
    }
    return std::nullopt;
}

Status readAsciiRaster(ByteReader& in, const QString& path, const PgmInfo& info, PgmRowSink& sink) {
    std::vector<std::uint16_t> row(std::size_t(info.width));
    for (int y = 0; y < info.height; ++y) {
        for (int x = 0; x < info.width; ++x) {
            in.skipSpaceAndComments();
            const int line = in.line();
            if (in.peek() < 0)
                return pgmError(path, QStringLiteral("line %1").arg(line),
                                QStringLiteral("file ends after %1 of %2 pixels")
                                    .arg(qint64(y) * info.width + x)
                                    .arg(qint64(info.width) * info.height));
            const qint64 v = in.number();
            if (v < 0)
                return pgmError(path, QStringLiteral("line %1").arg(line),
                                QStringLiteral("expected a pixel value, found '%1'").arg(QChar(in.peek())));
            if (v > info.maxval)
                return sampleAboveMaxval(path, QStringLiteral("line %1").arg(line), x, y, int(v),
                                         info.maxval);
            row[std::size_t(x)] = std::uint16_t(v);
        }
        sink.row16(y, row.data());
    }
    return std::nullopt;
}

class GreyImageSink : public PgmRowSink {
public:
    explicit GreyImageSink(GreyImage& image)
        : m_image(image) {}
    Status begin(const PgmInfo& info) override {
        m_image.width = info.width;
        m_image.height = info.height;
        m_image.maxval = info.maxval;
        m_image.pixels.resize(std::size_t(info.width) * std::size_t(info.height));
        return std::nullopt;
    }
    void row8(int y, const std::uint8_t* samples) override {
        std::copy_n(samples, m_image.width, m_image.pixels.begin() + std::ptrdiff_t(y) * m_image.width);
    }
    void row16(int y, const std::uint16_t* samples) override {
        std::copy_n(samples, m_image.width, m_image.pixels.begin() + std::ptrdiff_t(y) * m_image.width);
    }

private:
    GreyImage& m_image;
};

} // namespace

Status readPgm(const QString& path, PgmRowSink& sink) {
    QFile file;
    // A regular file: its size is what the header's promise is checked against.
    if (Status s = openRegularFile(file, path, QStringLiteral("a PGM image")))
        return s;
    const qint64 fileSize = file.size();
    ByteReader in(file);

    if (in.get() != 'P')
        return pgmError(path, QStringLiteral("byte 0"),
                        QStringLiteral("not a PGM file (expected the magic number P2 or P5)"));
    const int kind = in.get();
    if (kind != '2' && kind != '5')
        return pgmError(path, QStringLiteral("byte 1"),
                        QStringLiteral("not a greymap: magic number P%1 (only P2 and P5 are PGM)")
                            .arg(QChar(kind < 0 ? '?' : kind)));
    PgmInfo info;
    info.ascii = kind == '2';
    // Netpbm: white space after the magic number (libnetpbm also takes a comment there). "P55 ..." is
    // not a 5-pixel-wide P5.
    const int afterMagic = in.peek();
    if (afterMagic != ' ' && afterMagic != '\t' && afterMagic != '\n' && afterMagic != '\r' &&
        afterMagic != '\v' && afterMagic != '\f' && afterMagic != '#')
        return pgmError(
            path, QStringLiteral("byte 2"),
            QStringLiteral("header: expected white space after the magic number P%1").arg(QChar(kind)));

    const char* names[] = {"width", "height", "maximum grey value"};
    qint64 values[3] = {};
    for (int i = 0; i < 3; ++i) {
        in.skipSpaceAndComments();
        const int line = in.line();
        values[i] = in.number();
        if (values[i] == -2)
            return pgmError(path, QStringLiteral("line %1").arg(line),
                            QStringLiteral("%1 is too large").arg(QLatin1String(names[i])));
        if (values[i] <= 0)
            return pgmError(path, QStringLiteral("line %1").arg(line),
                            QStringLiteral("header: expected a positive %1").arg(QLatin1String(names[i])));
    }
    info.width = int(values[0]);
    info.height = int(values[1]);
    info.maxval = int(values[2]);
    if (info.maxval > 65535)
        return pgmError(path, QStringLiteral("header"),
                        QStringLiteral("maximum grey value %1 exceeds 65535").arg(info.maxval));
    const qint64 pixels = qint64(info.width) * qint64(info.height);
    if (pixels > kMaxPgmPixels)
        return pgmError(path, QStringLiteral("header"),
                        QStringLiteral("image of %1 x %2 pixels is larger than the limit of %3 pixels")
                            .arg(info.width)
                            .arg(info.height)
                            .arg(kMaxPgmPixels));
    // Exactly one white-space character separates the header from the raster.
    const int separator = in.get();
    if (separator != ' ' && separator != '\t' && separator != '\n' && separator != '\r')
        return pgmError(path, QStringLiteral("byte %1").arg(in.offset()),
                        QStringLiteral("header: expected white space after the maximum grey value"));

    const qint64 dataOffset = in.offset();
    const qint64 available = fileSize - dataOffset;
    const qint64 bytesPerSample = info.maxval > 255 ? 2 : 1;
    // Refuse a header that lies about the size before allocating anything for it.
    const qint64 needed = info.ascii ? 2 * pixels - 1 : pixels * bytesPerSample;
    if (available < needed)
        return pgmError(
            path, QStringLiteral("header"),
            QStringLiteral(
                "truncated: %1 x %2 pixels need %3%4 bytes of pixel data, but only %5 follow the header")
                .arg(info.width)
                .arg(info.height)
                .arg(info.ascii ? QStringLiteral("at least ") : QString())
                .arg(needed)
                .arg(available));

    if (Status s = sink.begin(info))
        return s;
    return info.ascii ? readAsciiRaster(in, path, info, sink)
                      : readBinaryRaster(file, path, dataOffset, info, sink);
}

Result<GreyImage> readPgmImage(const QString& path) {
    GreyImage image;
    GreyImageSink sink(image);
    if (Status s = readPgm(path, sink))
        return *s;
    return image;
}

Status writePgm(const QString& path, const GreyImage& image, PgmEncoding encoding) {
    if (image.width <= 0 || image.height <= 0 || image.maxval < 1 || image.maxval > 65535 ||
        image.pixels.size() != std::size_t(image.width) * std::size_t(image.height))
        return pgmError(path, {}, QStringLiteral("cannot write an empty or inconsistent image"));
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return Error::io(path, QStringLiteral("cannot write: %1").arg(file.errorString()));
    const bool ascii = encoding == PgmEncoding::Ascii;
    const QByteArray header = QStringLiteral("%1\n%2 %3\n%4\n")
                                  .arg(ascii ? QStringLiteral("P2") : QStringLiteral("P5"))
                                  .arg(image.width)
                                  .arg(image.height)
                                  .arg(image.maxval)
                                  .toLatin1();
    file.write(header);
    const bool wide = image.maxval > 255;
    QByteArray row;
    for (int y = 0; y < image.height; ++y) {
        row.clear();
        for (int x = 0; x < image.width; ++x) {
            const std::uint16_t v = std::min<std::uint16_t>(image.at(x, y), std::uint16_t(image.maxval));
            if (ascii) {
                row += QByteArray::number(v);
                row += (x + 1 == image.width || (x + 1) % 16 == 0) ? '\n' : ' ';
            } else if (wide) {
                row += char(v >> 8);
                row += char(v & 0xff);
            } else {
                row += char(v);
            }
        }
        file.write(row);
    }
    if (!file.commit())
        return Error::io(path, QStringLiteral("cannot write: %1").arg(file.errorString()));
    return std::nullopt;
}

} // namespace waymark
