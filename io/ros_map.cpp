#include "ros_map.h"

#include "bounded_file.h"
#include "pgm_image.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QImageReader>
#include <QSaveFile>

#include <cmath>

#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace waymark {

namespace {

/// A lookup table over 8-bit samples that is three runs of constant value (always so for trinary
/// maps): v <= low -> lowValue, v >= high -> highValue, else midValue. Compares vectorise; a table
/// gather does not.
struct ThreeRuns {
    int low = -1;
    int high = 256;
    std::int8_t lowValue = 0, midValue = 0, highValue = 0;

    static std::optional<ThreeRuns> of(const std::vector<std::int8_t>& lut) {
        ThreeRuns r;
        int i = 0;
        const int n = int(lut.size());
        r.lowValue = lut[0];
        while (i < n && lut[std::size_t(i)] == r.lowValue)
            ++i;
        r.low = i - 1;
        if (i < n) {
            r.midValue = lut[std::size_t(i)];
            while (i < n && lut[std::size_t(i)] == r.midValue)
                ++i;
        }
        r.high = i;
        r.highValue = i < n ? lut[std::size_t(i)] : r.midValue;
        while (i < n && lut[std::size_t(i)] == r.highValue)
            ++i;
        return i == n ? std::optional<ThreeRuns>(r) : std::nullopt;
    }

    void apply(const std::uint8_t* src, std::int8_t* dst, int n) const {
        int x = 0;
#ifdef __SSE2__
        // Unsigned byte compares by min/max: v <= low  <=>  min(v, low) == v.
        if (low >= 0 && high <= 255) {
            const __m128i lowBound = _mm_set1_epi8(char(low)), highBound = _mm_set1_epi8(char(high));
            const __m128i lowV = _mm_set1_epi8(lowValue), midV = _mm_set1_epi8(midValue),
                          highV = _mm_set1_epi8(highValue);
            for (; x + 16 <= n; x += 16) {
                const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(src + x));
                const __m128i isLow = _mm_cmpeq_epi8(_mm_min_epu8(v, lowBound), v);
                const __m128i isHigh = _mm_cmpeq_epi8(_mm_max_epu8(v, highBound), v);
                const __m128i isMid = _mm_andnot_si128(_mm_or_si128(isLow, isHigh), _mm_set1_epi8(-1));
                const __m128i out =
                    _mm_or_si128(_mm_or_si128(_mm_and_si128(isLow, lowV), _mm_and_si128(isHigh, highV)),
                                 _mm_and_si128(isMid, midV));
                _mm_storeu_si128(reinterpret_cast<__m128i*>(dst + x), out);
            }
        }
#endif
        for (; x < n; ++x) {
            const int v = src[x];
            dst[x] = v <= low ? lowValue : (v >= high ? highValue : midValue);
        }
    }
};

/// Streams PGM rows straight into a grid through the lookup table, flipping rows.
class GridSink : public PgmRowSink {
public:
    GridSink(const MapMetadata& metadata, OccupancyGrid& grid)
        : m_metadata(metadata)
        , m_grid(grid) {}

    Status begin(const PgmInfo& info) override {
        m_grid =
            OccupancyGrid::uninitialized(info.width, info.height, m_metadata.resolution, m_metadata.origin);
        m_lut = cellLookupTable(m_metadata, info.maxval);
        if (info.maxval <= 255)
            m_runs = ThreeRuns::of(m_lut);
        return std::nullopt;
    }
    void row8(int y, const std::uint8_t* samples) override {
        std::int8_t* dst = m_grid.row(m_grid.height() - 1 - y);
        if (m_runs) {
            m_runs->apply(samples, dst, m_grid.width());
            return;
        }
        const std::int8_t* lut = m_lut.data();
        for (int x = 0, w = m_grid.width(); x < w; ++x)
            dst[x] = lut[samples[x]];
    }
    void row16(int y, const std::uint16_t* samples) override {
        std::int8_t* dst = m_grid.row(m_grid.height() - 1 - y);
        for (int x = 0, w = m_grid.width(); x < w; ++x)
            dst[x] = m_lut[samples[x]];
    }

private:
    const MapMetadata& m_metadata;
    OccupancyGrid& m_grid;
    std::vector<std::int8_t> m_lut;
    std::optional<ThreeRuns> m_runs;
};

bool looksLikePgm(const QString& path) {
    QFile f;
    if (openRegularFile(f, path, QStringLiteral("a map image")))
        return false;
    const QByteArray magic = f.read(2);
    return magic == "P2" || magic == "P5";
}

/// Any other image format through QImage, as nav2's loader reads it (GraphicsMagick there): the shade is
/// the mean of red, green and blue; in trinary an alpha channel is averaged in as a fourth channel
/// (opaque = 1); in scale any pixel not fully opaque is unknown; raw ignores alpha.
Result<OccupancyGrid> loadImageGrid(const QString& imagePath, const MapMetadata& metadata) {
    QFile file;
    if (Status s = openRegularFile(file, imagePath, QStringLiteral("a map image")))
        return *s;
    QImageReader reader(&file);
    reader.setAutoTransform(false);
    QImage image;
    if (!reader.read(&image))
        return Error{
            imagePath, {}, QStringLiteral("cannot decode the image: %1").arg(reader.errorString()), {}};
    if (qint64(image.width()) * image.height() > kMaxPgmPixels)
        return Error{imagePath, {}, QStringLiteral("image is larger than %1 pixels").arg(kMaxPgmPixels), {}};

    const bool alpha = image.hasAlphaChannel();
    const bool alphaAveraged = alpha && metadata.mode == MapMode::Trinary;
    const bool alphaMeansUnknown = alpha && metadata.mode == MapMode::Scale;
    OccupancyGrid grid =
        OccupancyGrid::uninitialized(image.width(), image.height(), metadata.resolution, metadata.origin);
    const int h = image.height(), w = image.width();
    if (image.format() == QImage::Format_Grayscale8 || image.format() == QImage::Format_Grayscale16) {
        const bool wide = image.format() == QImage::Format_Grayscale16;
        const auto lut = cellLookupTable(metadata, wide ? 65535 : 255);
        for (int y = 0; y < h; ++y) {
            std::int8_t* dst = grid.row(h - 1 - y);
            if (wide) {
                const auto* src = reinterpret_cast<const std::uint16_t*>(image.constScanLine(y));
                for (int x = 0; x < w; ++x)
                    dst[x] = lut[src[x]];
            } else {
                const uchar* src = image.constScanLine(y);
                for (int x = 0; x < w; ++x)
                    dst[x] = lut[src[x]];
            }
        }
    } else if (image.depth() > 32) {
        image.convertTo(QImage::Format_RGBA64);
        const auto lut = cellLookupTable(metadata, 65535, alphaAveraged ? 4 : 3);
        for (int y = 0; y < h; ++y) {
            std::int8_t* dst = grid.row(h - 1 - y);
            const auto* src = reinterpret_cast<const QRgba64*>(image.constScanLine(y));
            for (int x = 0; x < w; ++x) {
                const QRgba64 c = src[x];
                const int sum = c.red() + c.green() + c.blue() + (alphaAveraged ? c.alpha() : 0);
                dst[x] =
                    alphaMeansUnknown && c.alpha() < 65535 ? OccupancyGrid::Unknown : lut[std::size_t(sum)];
            }
        }
    } else {
        image.convertTo(alpha ? QImage::Format_ARGB32 : QImage::Format_RGB32);
        const auto lut = cellLookupTable(metadata, 255, alphaAveraged ? 4 : 3);
        for (int y = 0; y < h; ++y) {
            std::int8_t* dst = grid.row(h - 1 - y);
            const auto* src = reinterpret_cast<const QRgb*>(image.constScanLine(y));
            for (int x = 0; x < w; ++x) {
                const QRgb c = src[x];
                const int sum = qRed(c) + qGreen(c) + qBlue(c) + (alphaAveraged ? qAlpha(c) : 0);
                dst[x] =
                    alphaMeansUnknown && qAlpha(c) < 255 ? OccupancyGrid::Unknown : lut[std::size_t(sum)];
            }
        }
    }
    return grid;
}

/// nav2's map_saver grey for a cell; trinary compares with the thresholds in whole percent.
int greyOf(std::int8_t cell, MapMode mode, int freePercent, int occupiedPercent) {
    const bool known = cell >= 0 && cell <= 100;
    switch (mode) {
    case MapMode::Trinary:
        if (!known)
            return 205;
        if (cell <= freePercent)
            return 254;
        if (cell >= occupiedPercent)
            return 0;
        return 205;
    case MapMode::Scale:
        return int(std::lround(255.0 * (100 - std::clamp<int>(cell, 0, 100)) / 100.0));
    case MapMode::Raw:
        return known ? cell : 255;
    }
    return 205;
}

/// nav2's map_saver checks (occupied <= 1, free >= 0, free < occupied), and that the three greys it writes
/// read back as what they stand for: nav2's default free_thresh 0.25 would read 205 (p = 0.196) as free.
Status checkTrinaryThresholds(const QString& yamlPath, const MapMetadata& meta) {
    if (!(meta.occupiedThresh <= 1.0 && meta.freeThresh >= 0.0 && meta.freeThresh < meta.occupiedThresh))
        return Error{yamlPath,
                     QStringLiteral("thresholds"),
                     QStringLiteral("need 0 <= free_thresh < occupied_thresh <= 1, got free_thresh %1 and "
                                    "occupied_thresh %2")
                         .arg(meta.freeThresh)
                         .arg(meta.occupiedThresh),
                     {}};
    const auto lut = cellLookupTable(meta, 255);
    struct Grey {
        int value;
        std::int8_t cell;
        const char* name;
    };
    for (const Grey& g :
         {Grey{254, OccupancyGrid::Free, "free"}, Grey{0, OccupancyGrid::Occupied, "occupied"},
          Grey{205, OccupancyGrid::Unknown, "unknown"}})
        if (lut[std::size_t(g.value)] != g.cell)
            return Error{yamlPath,
                         QStringLiteral("thresholds"),
                         QStringLiteral("free_thresh %1 and occupied_thresh %2 would not read the %3 grey %4 "
                                        "(p = %5) back as %3 (nav2 compares strictly)")
                             .arg(meta.freeThresh)
                             .arg(meta.occupiedThresh)
                             .arg(QLatin1String(g.name))
                             .arg(g.value)
                             .arg((255 - g.value) / 255.0, 0, 'f', 5),
                         {}};
    return std::nullopt;
}

} // namespace

std::vector<std::int8_t> cellLookupTable(const MapMetadata& m, int maxval, int channels) {
    const int denominator = maxval * channels;
    std::vector<std::int8_t> lut(std::size_t(denominator) + 1);
    // nav2's order of operations (the mean of GraphicsMagick's 16-bit quanta, which hold an 8-bit sample v
    // as 257 v, then scaled to 0..1, then 1 - shade), so that a shade on a threshold compares as it does
    // there, to the last bit.
    const int quantum = 65535 % maxval == 0 ? 65535 / maxval : 1;
    for (int sum = 0; sum <= denominator; ++sum) {
        const double shade =
            double(sum) * quantum / channels / (double(maxval) * quantum); // 0 black .. 1 white
        std::int8_t cell;
        if (m.mode == MapMode::Raw) {
            const double v = std::round(shade * 255.0);
            cell = v >= 0 && v <= 100 ? std::int8_t(v) : OccupancyGrid::Unknown;
        } else {
            const double p = m.negate ? shade : 1.0 - shade;
            if (m.occupiedThresh < p)
                cell = OccupancyGrid::Occupied;
            else if (p < m.freeThresh)
                cell = OccupancyGrid::Free;
            else if (m.mode == MapMode::Trinary)
                cell = OccupancyGrid::Unknown;
            else
                cell = std::int8_t(std::rint((p - m.freeThresh) / (m.occupiedThresh - m.freeThresh) * 100.0));
        }
        lut[std::size_t(sum)] = cell;
    }
    return lut;
}

Result<RosMap> loadRosMap(const QString& yamlPath) {
    auto meta = readMapYaml(yamlPath);
    if (!meta)
        return meta.error();
    RosMap map;
    map.metadata = meta.value();
    const QFileInfo imageInfo(QFileInfo(yamlPath).absoluteDir(), map.metadata.image);
    map.imagePath = imageInfo.absoluteFilePath();
    if (!imageInfo.exists())
        return Error{yamlPath,
                     QStringLiteral("field 'image'"),
                     QStringLiteral("the image '%1' does not exist (looked for %2)")
                         .arg(map.metadata.image, map.imagePath),
                     {}};

    if (looksLikePgm(map.imagePath)) {
        GridSink sink(map.metadata, map.grid);
        if (Status s = readPgm(map.imagePath, sink))
            return *s;
    } else {
        auto grid = loadImageGrid(map.imagePath, map.metadata);
        if (!grid)
            return grid.error();
        map.grid = std::move(grid).value();
    }
    return map;
}

Status saveRosMap(const QString& yamlPath, const OccupancyGrid& grid, MapMode mode,
                  const QString& imageFileName, const MapSaveThresholds& thresholds) {
    if (grid.isEmpty())
        return Error{yamlPath, {}, QStringLiteral("cannot save an empty map"), {}};
    const QString imagePath = QFileInfo(QFileInfo(yamlPath).absoluteDir(), imageFileName).absoluteFilePath();
    const bool png = imageFileName.endsWith(QStringLiteral(".png"), Qt::CaseInsensitive);
    const CellCounts counts = grid.countCells();
    if (mode == MapMode::Scale && !png && counts.unknown > 0)
        return Error{yamlPath,
                     {},
                     QStringLiteral("scale mode marks unknown cells by transparency; save the image as .png"),
                     {}};

    MapMetadata meta;
    meta.image = imageFileName;
    meta.resolution = grid.resolution();
    meta.origin = grid.origin();
    meta.mode = mode;
    // Scale spans the whole range so that every value reads back; trinary keeps the caller's thresholds.
    meta.occupiedThresh = mode == MapMode::Scale ? 1.0 : thresholds.occupied;
    meta.freeThresh = mode == MapMode::Scale ? 0.0 : thresholds.free;
    if (mode == MapMode::Trinary) {
        if (Status s = checkTrinaryThresholds(yamlPath, meta))
            return s;
    }
    const int freePercent = int(std::rint(meta.freeThresh * 100.0));
    const int occupiedPercent = int(std::rint(meta.occupiedThresh * 100.0));

    const int w = grid.width(), h = grid.height();
    if (png) {
        const bool alpha = mode == MapMode::Scale;
        QImage image(w, h, alpha ? QImage::Format_ARGB32 : QImage::Format_Grayscale8);
        for (int y = 0; y < h; ++y) {
            const std::int8_t* src = grid.row(h - 1 - y);
            uchar* line = image.scanLine(y);
            for (int x = 0; x < w; ++x) {
                const int g = greyOf(src[x], mode, freePercent, occupiedPercent);
                if (alpha)
                    reinterpret_cast<QRgb*>(line)[x] = qRgba(g, g, g, src[x] < 0 || src[x] > 100 ? 0 : 255);
                else
                    line[x] = uchar(g);
            }
        }
        QSaveFile file(imagePath);
        if (!file.open(QIODevice::WriteOnly) || !image.save(&file, "PNG") || !file.commit())
            return Error::io(imagePath, QStringLiteral("cannot write: %1").arg(file.errorString()));
    } else {
        GreyImage image{w, h, 255, std::vector<std::uint16_t>(grid.cellCount())};
        for (int y = 0; y < h; ++y) {
            const std::int8_t* src = grid.row(h - 1 - y);
            for (int x = 0; x < w; ++x)
                image.pixels[std::size_t(y) * std::size_t(w) + std::size_t(x)] =
                    std::uint16_t(greyOf(src[x], mode, freePercent, occupiedPercent));
        }
        if (Status s = writePgm(imagePath, image))
            return s;
    }
    return writeMapYaml(yamlPath, meta);
}

} // namespace waymark
