// Every grey level, threshold pair, negate and mode, with and without alpha, loads as nav2's map_io.cpp
// says (the oracle in support/nav2_map_io.h is transcribed from it), and saving then reloading gives what
// nav2's map_saver then map_server give.
#include "io/pgm_image.h"
#include "io/ros_map.h"

#include "support/nav2_map_io.h"
#include "support/test_files.h"

#include <QImage>
#include <QRandomGenerator>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace waymark;
namespace nav2 = waymark::test::nav2;

namespace {

struct Thresholds {
    double occupied;
    double free;
};

// The defaults of ROS 1 and nav2, the audit's 1.0 / 0.0, pairs whose p falls exactly on a grey level
// (0.6 = 153/255, 0.2 = 51/255, 0.25 and 0.75 on the RGBA averages) and a narrow band.
const Thresholds kThresholds[] = {{0.65, 0.196}, {0.65, 0.25}, {1.0, 0.0},  {0.6, 0.2}, {0.75, 0.25},
                                  {0.9, 0.1},    {0.8, 0.2},   {0.5, 0.49}, {0.65, 0.1}};

const char* modeName(nav2::Mode m) {
    return m == nav2::Mode::Trinary ? "trinary" : m == nav2::Mode::Scale ? "scale" : "raw";
}

class Nav2SemanticsTest : public ::testing::Test {
protected:
    QTemporaryDir dir;
    QString path(const QString& name) const { return dir.filePath(name); }

    /// A YAML for `image` with these parameters.
    QString writeYaml(const QString& image, const nav2::LoadParameters& p) {
        const QString yaml = path(image + QStringLiteral(".yaml"));
        test::writeFile(yaml, QStringLiteral("image: %1\nresolution: 0.1\norigin: [0, 0, 0]\nmode: %2\n"
                                             "negate: %3\noccupied_thresh: %4\nfree_thresh: %5\n")
                                  .arg(image, QLatin1String(modeName(p.mode)))
                                  .arg(p.negate ? 1 : 0)
                                  .arg(p.occupied_thresh, 0, 'g', 17)
                                  .arg(p.free_thresh, 0, 'g', 17)
                                  .toUtf8());
        return yaml;
    }

    /// Loads `image` under every parameter set and compares each pixel with nav2's cell.
    void expectNav2(const QString& image, const std::vector<nav2::Pixel8>& pixels, int width, bool matte) {
        int compared = 0;
        for (const Thresholds& t : kThresholds)
            for (bool negate : {false, true})
                for (nav2::Mode mode : {nav2::Mode::Trinary, nav2::Mode::Scale, nav2::Mode::Raw}) {
                    const nav2::LoadParameters p{t.occupied, t.free, negate, mode};
                    auto map = loadRosMap(writeYaml(image, p));
                    ASSERT_TRUE(map) << map.error().toString().toStdString();
                    const OccupancyGrid& g = map.value().grid;
                    const int height = int(pixels.size()) / width;
                    ASSERT_EQ(g.width(), width);
                    ASSERT_EQ(g.height(), height);
                    for (int i = 0; i < int(pixels.size()); ++i) {
                        const nav2::Pixel8& px = pixels[std::size_t(i)];
                        const int x = i % width, y = i / width;
                        ASSERT_EQ(g.at(x, height - 1 - y), nav2::loadCell(px, matte, p))
                            << image.toStdString() << " rgba " << px.red << ' ' << px.green << ' ' << px.blue
                            << ' ' << px.alpha << ", " << modeName(mode) << " negate " << negate
                            << " occupied " << t.occupied << " free " << t.free;
                        ++compared;
                    }
                }
        EXPECT_EQ(compared, int(pixels.size()) * int(std::size(kThresholds)) * 2 * 3);
    }

    static QImage toImage(const std::vector<nav2::Pixel8>& pixels, int width, QImage::Format format) {
        QImage image(width, int(pixels.size()) / width, format);
        for (int i = 0; i < int(pixels.size()); ++i) {
            const nav2::Pixel8& px = pixels[std::size_t(i)];
            image.setPixel(i % width, i / width, qRgba(px.red, px.green, px.blue, px.alpha));
        }
        return image;
    }
};

std::vector<nav2::Pixel8> everyGrey(int alpha = 255) {
    std::vector<nav2::Pixel8> pixels;
    for (int v = 0; v < 256; ++v)
        pixels.push_back({v, v, v, alpha});
    return pixels;
}

} // namespace

TEST_F(Nav2SemanticsTest, EveryGreyLevelOfAPgmBinaryAndAscii) {
    const auto pixels = everyGrey();
    GreyImage pgm{256, 1, 255, {}};
    for (const auto& px : pixels)
        pgm.pixels.push_back(std::uint16_t(px.red));
    ASSERT_FALSE(writePgm(path(QStringLiteral("grey.pgm")), pgm, PgmEncoding::Binary));
    expectNav2(QStringLiteral("grey.pgm"), pixels, 256, false);
    ASSERT_FALSE(writePgm(path(QStringLiteral("ascii.pgm")), pgm, PgmEncoding::Ascii));
    expectNav2(QStringLiteral("ascii.pgm"), pixels, 256, false);
}

TEST_F(Nav2SemanticsTest, EveryGreyLevelOfAGreyPng) {
    const auto pixels = everyGrey();
    ASSERT_TRUE(toImage(pixels, 256, QImage::Format_RGB32)
                    .convertToFormat(QImage::Format_Grayscale8)
                    .save(path(QStringLiteral("grey.png"))));
    expectNav2(QStringLiteral("grey.png"), pixels, 256, false);
}

TEST_F(Nav2SemanticsTest, EveryGreyLevelWithAlphaAveragedInTrinaryAndUnknownInScale) {
    // Opaque, nearly opaque, half and fully transparent rows of every grey, in an image with alpha: in
    // trinary the alpha is a fourth channel (so even an opaque 205 reads free under 0.196), in scale a
    // pixel not fully opaque is unknown, raw ignores alpha.
    std::vector<nav2::Pixel8> pixels;
    for (int alpha : {255, 254, 128, 1, 0})
        for (const auto& px : everyGrey(alpha))
            pixels.push_back(px);
    QImage image = toImage(pixels, 256, QImage::Format_ARGB32);
    ASSERT_TRUE(image.save(path(QStringLiteral("alpha.png"))));
    ASSERT_TRUE(QImage(path(QStringLiteral("alpha.png"))).hasAlphaChannel());
    expectNav2(QStringLiteral("alpha.png"), pixels, 256, true);
}

TEST_F(Nav2SemanticsTest, ColoursAreTheMeanOfTheirChannelsWithAndWithoutAlpha) {
    QRandomGenerator random(18);
    std::vector<nav2::Pixel8> opaque, translucent;
    for (int i = 0; i < 512; ++i) {
        const int r = random.bounded(256), g = random.bounded(256), b = random.bounded(256);
        opaque.push_back({r, g, b, 255});
        translucent.push_back({r, g, b, i % 3 == 0 ? 255 : random.bounded(256)});
    }
    ASSERT_TRUE(toImage(opaque, 32, QImage::Format_RGB32).save(path(QStringLiteral("rgb.png"))));
    expectNav2(QStringLiteral("rgb.png"), opaque, 32, false);
    ASSERT_TRUE(toImage(translucent, 32, QImage::Format_ARGB32).save(path(QStringLiteral("rgba.png"))));
    expectNav2(QStringLiteral("rgba.png"), translucent, 32, true);
}

TEST_F(Nav2SemanticsTest, TheAuditsThresholdsReadTheSampleMapAsAllUnknown) {
    // occupied_thresh 1.0 and free_thresh 0.0 leave no p strictly above or below: all unknown in nav2.
    GreyImage black{3, 1, 255, {0, 128, 255}};
    ASSERT_FALSE(writePgm(path(QStringLiteral("bw.pgm")), black));
    auto map = loadRosMap(writeYaml(QStringLiteral("bw.pgm"), {1.0, 0.0, false, nav2::Mode::Trinary}));
    ASSERT_TRUE(map);
    EXPECT_EQ(map.value().grid.countCells().unknown, 3u);
}

TEST_F(Nav2SemanticsTest, SavingTrinaryWritesTheMapSaverGreysAndReloadsAsMapServer) {
    // Every value a cell can hold, saved under several threshold pairs, then loaded back.
    OccupancyGrid grid(103, 1, 0.05, {1, 2, 0}, OccupancyGrid::Unknown);
    for (int v = 0; v <= 100; ++v)
        grid.set(v + 1, 0, std::int8_t(v));
    grid.set(102, 0, std::int8_t(-128 + 1)); // any other byte is unknown too
    const Thresholds pairs[] = {{0.65, 0.196}, {0.65, 0.1}, {0.9, 0.05}, {0.5, 0.125}, {0.995, 0.005}};
    for (const Thresholds& t : pairs)
        for (const char* image : {"t.pgm", "t.png"}) {
            const QString yaml = path(QStringLiteral("t.yaml"));
            ASSERT_FALSE(saveRosMap(yaml, grid, MapMode::Trinary, QString::fromLatin1(image),
                                    MapSaveThresholds{t.occupied, t.free}))
                << t.occupied << ' ' << t.free;
            const QImage written(path(QString::fromLatin1(image)));
            auto back = loadRosMap(yaml);
            ASSERT_TRUE(back) << back.error().toString().toStdString();
            EXPECT_EQ(back.value().metadata.occupiedThresh, t.occupied);
            EXPECT_EQ(back.value().metadata.freeThresh, t.free);
            const nav2::LoadParameters served{t.occupied, t.free, false, nav2::Mode::Trinary};
            for (int x = 0; x < grid.width(); ++x) {
                const int grey = nav2::saveTrinaryGrey(grid.at(x, 0), t.free, t.occupied);
                ASSERT_EQ(qGray(written.pixel(x, 0)), grey) << image << " cell " << int(grid.at(x, 0));
                ASSERT_EQ(back.value().grid.at(x, 0), nav2::loadGrey(grey, served))
                    << image << " cell " << int(grid.at(x, 0)) << " thresholds " << t.occupied << ' '
                    << t.free;
            }
            // And the classes survive: what map_saver calls free, occupied and unknown reads back so.
            EXPECT_EQ(back.value().grid.at(1, 0), OccupancyGrid::Free);
            EXPECT_EQ(back.value().grid.at(101, 0), OccupancyGrid::Occupied);
            EXPECT_EQ(back.value().grid.at(0, 0), OccupancyGrid::Unknown);
        }
}

TEST_F(Nav2SemanticsTest, ThresholdsUnderWhichTheGreysWouldNotReadBackAreRefused) {
    const OccupancyGrid grid(2, 2, 0.1, {}, OccupancyGrid::Unknown);
    const QString yaml = path(QStringLiteral("r.yaml"));
    // nav2's map_saver default: 205 has p = 0.196 < 0.25, so unknown would come back free.
    auto loose = saveRosMap(yaml, grid, MapMode::Trinary, QStringLiteral("r.pgm"), {0.65, 0.25});
    ASSERT_TRUE(loose);
    EXPECT_TRUE(loose->message.contains(QStringLiteral("unknown grey 205")))
        << loose->toString().toStdString();
    // p(0) = 1 is never above 1.0.
    auto tight = saveRosMap(yaml, grid, MapMode::Trinary, QStringLiteral("r.pgm"), {1.0, 0.196});
    ASSERT_TRUE(tight);
    EXPECT_TRUE(tight->message.contains(QStringLiteral("occupied grey 0")))
        << tight->toString().toStdString();
    // map_saver's own checks.
    EXPECT_TRUE(saveRosMap(yaml, grid, MapMode::Trinary, QStringLiteral("r.pgm"), {0.1, 0.2}));
    EXPECT_TRUE(saveRosMap(yaml, grid, MapMode::Trinary, QStringLiteral("r.pgm"), {1.5, 0.1}));
    EXPECT_FALSE(QFile::exists(yaml));
}
