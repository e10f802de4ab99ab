#include "io/pgm_image.h"
#include "io/ros_map.h"

#include "support/test_files.h"

#include <QImage>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace waymark;
using waymark::test::writeFile;

namespace {

class RosMapTest : public ::testing::Test {
protected:
    QTemporaryDir dir;
    QString path(const QString& name) const { return dir.filePath(name); }

    /// A one-row PGM holding `values` and a YAML around it.
    QString writeMap(const std::vector<int>& values, const QByteArray& yamlExtra, int maxval = 255) {
        GreyImage img{int(values.size()), 1, maxval, {}};
        for (int v : values)
            img.pixels.push_back(std::uint16_t(v));
        EXPECT_FALSE(writePgm(path(QStringLiteral("m.pgm")), img));
        writeFile(path(QStringLiteral("m.yaml")),
                  "image: m.pgm\nresolution: 0.1\norigin: [1.0, 2.0, 0.0]\n" + yamlExtra);
        return path(QStringLiteral("m.yaml"));
    }

    std::vector<int> cells(const QString& yaml) {
        auto map = loadRosMap(yaml);
        EXPECT_TRUE(map) << map.error().toString().toStdString();
        std::vector<int> out;
        if (map)
            for (int x = 0; x < map.value().grid.width(); ++x)
                out.push_back(map.value().grid.at(x, 0));
        return out;
    }
};

} // namespace

TEST_F(RosMapTest, TrinaryThresholdsAreStrictAsInNav2) {
    // p = 1 - v / 255, in doubles as nav2 computes it. occupied_thresh 0.6: v = 102 gives p = 0.6 (the
    // double nearest it, as the threshold), not above it, so unknown. free_thresh 0.2: v = 203 gives
    // 0.2039 -> unknown; v = 204 gives 1 - 0.8 = 0.19999999999999996, just below the double 0.2 -> free.
    const QString yaml =
        writeMap({0, 101, 102, 103, 150, 203, 204, 205, 255}, "occupied_thresh: 0.6\nfree_thresh: 0.2\n");
    EXPECT_EQ(cells(yaml), (std::vector<int>{100, 100, -1, -1, -1, -1, 0, 0, 0}));
    // 1 - 0.4 is exactly the double 0.6: on the threshold, so a threshold a hair lower makes it occupied.
    EXPECT_EQ(cells(writeMap({102}, "occupied_thresh: 0.5999999999\nfree_thresh: 0.2\n")),
              (std::vector<int>{100}));
    // With 1.0 and 0.0 nothing is strictly beyond either: all unknown.
    EXPECT_EQ(cells(writeMap({0, 255}, "occupied_thresh: 1.0\nfree_thresh: 0.0\n")),
              (std::vector<int>{-1, -1}));
}

TEST_F(RosMapTest, NegateSwapsBlackAndWhite) {
    const QString yaml = writeMap({0, 128, 255}, "occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 1\n");
    EXPECT_EQ(cells(yaml), (std::vector<int>{0, -1, 100}));
    const QString asBool = writeMap({0, 255}, "occupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: true\n");
    EXPECT_EQ(cells(asBool), (std::vector<int>{0, 100}));
}

TEST_F(RosMapTest, ScaleMapsTheBandLinearly) {
    // free 0.2, occupied 0.8: v = 102 -> p = 0.6 -> round((0.6 - 0.2) / 0.6 * 100) = 67.
    const QString yaml =
        writeMap({255, 204, 203, 102, 52, 51, 0}, "mode: scale\noccupied_thresh: 0.8\nfree_thresh: 0.2\n");
    const double p203 = (255.0 - 203) / 255, p52 = (255.0 - 52) / 255;
    EXPECT_EQ(cells(yaml), (std::vector<int>{0, 0, int(std::lround((p203 - 0.2) / 0.6 * 100)), 67,
                                             int(std::lround((p52 - 0.2) / 0.6 * 100)), 100, 100}));
}

TEST_F(RosMapTest, RawTakesTheValueItself) {
    const QString yaml = writeMap({0, 1, 50, 100, 101, 255},
                                  "mode: raw\noccupied_thresh: 0.65\nfree_thresh: 0.196\nnegate: 1\n");
    EXPECT_EQ(cells(yaml), (std::vector<int>{0, 1, 50, 100, -1, -1}));
}

TEST_F(RosMapTest, SixteenBitShadesScaleToTheMaximum) {
    const QString yaml = writeMap({0, 65535, 32768}, "occupied_thresh: 0.65\nfree_thresh: 0.196\n", 65535);
    EXPECT_EQ(cells(yaml), (std::vector<int>{100, 0, -1}));
}

TEST_F(RosMapTest, RowsFlipAndTheOriginIsKept) {
    GreyImage img{2, 3, 255, {0, 0, 254, 254, 254, 254}}; // image row 0 (top) is black
    ASSERT_FALSE(writePgm(path(QStringLiteral("f.pgm")), img));
    writeFile(path(QStringLiteral("f.yaml")), "image: f.pgm\nresolution: 0.5\norigin: [-3, 4.5, 0.25]\n"
                                              "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
    auto map = loadRosMap(path(QStringLiteral("f.yaml")));
    ASSERT_TRUE(map) << map.error().toString().toStdString();
    const OccupancyGrid& g = map.value().grid;
    EXPECT_EQ(g.at(0, 2), OccupancyGrid::Occupied); // top image row = highest grid row
    EXPECT_EQ(g.at(0, 0), OccupancyGrid::Free);
    EXPECT_EQ(g.resolution(), 0.5);
    EXPECT_EQ(g.origin(), (Pose2D{-3, 4.5, 0.25}));
}

TEST_F(RosMapTest, ImagePathsRelativeToTheYamlOrAbsolute) {
    GreyImage img{1, 1, 255, {0}};
    QDir(dir.path()).mkpath(QStringLiteral("images"));
    ASSERT_FALSE(writePgm(path(QStringLiteral("images/a.pgm")), img));
    writeFile(path(QStringLiteral("sub/m.yaml")), "image: ../images/a.pgm\nresolution: 1\norigin: [0,0,0]\n"
                                                  "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
    EXPECT_TRUE(loadRosMap(path(QStringLiteral("sub/m.yaml"))));
    writeFile(path(QStringLiteral("abs.yaml")),
              "image: " + path(QStringLiteral("images/a.pgm")).toUtf8() +
                  "\nresolution: 1\norigin: [0,0,0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n");
    EXPECT_TRUE(loadRosMap(path(QStringLiteral("abs.yaml"))));
}

TEST_F(RosMapTest, PngAlphaIsAveragedInTrinaryAndUnknownInScale) {
    QImage img(4, 1, QImage::Format_ARGB32);
    img.setPixel(0, 0, qRgba(255, 255, 255, 255));
    img.setPixel(1, 0, qRgba(255, 0, 0, 255));     // (255 + 0 + 0 + 255) / 4 -> p = 0.5
    img.setPixel(2, 0, qRgba(255, 255, 255, 100)); // (3 * 255 + 100) / 4 -> p = 0.152
    img.setPixel(3, 0, qRgba(0, 0, 0, 255));       // 255 / 4 -> p = 0.75
    ASSERT_TRUE(img.save(path(QStringLiteral("c.png"))));
    const QByteArray head =
        "image: c.png\nresolution: 1\norigin: [0,0,0]\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
    writeFile(path(QStringLiteral("c.yaml")), head);
    EXPECT_EQ(cells(path(QStringLiteral("c.yaml"))), (std::vector<int>{0, -1, 0, 100}));
    // Scale: the colours alone ((255 + 0 + 0) / 3 -> p = 0.667), the translucent pixel unknown.
    writeFile(path(QStringLiteral("c.yaml")), head + "mode: scale\n");
    EXPECT_EQ(cells(path(QStringLiteral("c.yaml"))), (std::vector<int>{0, 100, -1, 100}));
    writeFile(path(QStringLiteral("c.yaml")), head + "mode: raw\n");
    EXPECT_EQ(cells(path(QStringLiteral("c.yaml"))), (std::vector<int>{-1, 85, -1, 0})); // raw ignores alpha
}

TEST_F(RosMapTest, SaveAndLoadRoundTripsEveryMode) {
    OccupancyGrid grid(7, 5, 0.05, {-1.5, 2.25, 0.1}, OccupancyGrid::Free);
    grid.set(0, 0, OccupancyGrid::Occupied);
    grid.set(6, 4, OccupancyGrid::Unknown);
    grid.set(3, 2, OccupancyGrid::Occupied);
    OccupancyGrid partial = grid;
    for (int v = 1; v < 7; ++v)
        partial.set(v, 1, std::int8_t(v * 14));

    struct Case {
        MapMode mode;
        const char* image;
        const OccupancyGrid& grid;
    };
    for (const Case& c : {Case{MapMode::Trinary, "t.pgm", grid}, Case{MapMode::Trinary, "t.png", grid},
                          Case{MapMode::Scale, "s.png", partial}, Case{MapMode::Raw, "r.pgm", partial},
                          Case{MapMode::Raw, "r.png", partial}}) {
        const QString yaml = path(QString::fromLatin1(c.image) + QStringLiteral(".yaml"));
        ASSERT_FALSE(saveRosMap(yaml, c.grid, c.mode, QString::fromLatin1(c.image))) << c.image;
        auto back = loadRosMap(yaml);
        ASSERT_TRUE(back) << back.error().toString().toStdString();
        EXPECT_EQ(back.value().metadata.mode, c.mode);
        EXPECT_EQ(back.value().grid, c.grid) << c.image;
    }
}

TEST_F(RosMapTest, TrinaryWritesTheMapServerGreys) {
    OccupancyGrid grid(3, 1, 0.1, {}, OccupancyGrid::Free);
    grid.set(1, 0, OccupancyGrid::Occupied);
    grid.set(2, 0, OccupancyGrid::Unknown);
    ASSERT_FALSE(saveRosMap(path(QStringLiteral("g.yaml")), grid, MapMode::Trinary, QStringLiteral("g.pgm")));
    auto img = readPgmImage(path(QStringLiteral("g.pgm")));
    ASSERT_TRUE(img);
    EXPECT_EQ(img.value().pixels, (std::vector<std::uint16_t>{254, 0, 205}));
}

TEST_F(RosMapTest, ScaleWithUnknownCellsNeedsPng) {
    const OccupancyGrid grid(2, 2, 0.1, {}, OccupancyGrid::Unknown);
    auto error = saveRosMap(path(QStringLiteral("s.yaml")), grid, MapMode::Scale, QStringLiteral("s.pgm"));
    ASSERT_TRUE(error);
    EXPECT_TRUE(error->message.contains(QStringLiteral(".png")));
}

TEST_F(RosMapTest, LongRowsDecodeExactlyAsTheLookupTableSays) {
    // Rows long enough for the vectorised path, every grey value, in every mode.
    std::vector<int> values;
    for (int i = 0; i < 700; ++i)
        values.push_back((i * 7) % 256);
    for (const char* extra :
         {"", "negate: 1\n", "mode: scale\n", "mode: scale\nnegate: 1\n", "mode: raw\n"}) {
        const QString yaml =
            writeMap(values, QByteArray("occupied_thresh: 0.65\nfree_thresh: 0.196\n") + extra);
        MapMetadata meta = readMapYaml(yaml).value();
        const auto lut = cellLookupTable(meta, 255);
        const std::vector<int> got = cells(yaml);
        ASSERT_EQ(got.size(), values.size());
        for (std::size_t i = 0; i < values.size(); ++i)
            ASSERT_EQ(got[i], lut[std::size_t(values[i])]) << extra << " value " << values[i];
    }
}

TEST_F(RosMapTest, LookupTableCoversTheWholeRange) {
    MapMetadata m;
    EXPECT_EQ(cellLookupTable(m, 255).size(), 256u);
    EXPECT_EQ(cellLookupTable(m, 765).size(), 766u);
    EXPECT_EQ(cellLookupTable(m, 255).front(), OccupancyGrid::Occupied);
    EXPECT_EQ(cellLookupTable(m, 255).back(), OccupancyGrid::Free);
}

TEST_F(RosMapTest, MissingOrBrokenImage) {
    writeFile(path(QStringLiteral("m.yaml")), "image: gone.pgm\nresolution: 1\norigin: [0,0,0]\n"
                                              "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
    auto missing = loadRosMap(path(QStringLiteral("m.yaml")));
    ASSERT_FALSE(missing);
    EXPECT_TRUE(missing.error().message.contains(QStringLiteral("gone.pgm")));

    writeFile(path(QStringLiteral("gone.pgm")), "P5\n10 10\n255\nshort");
    auto truncated = loadRosMap(path(QStringLiteral("m.yaml")));
    ASSERT_FALSE(truncated);
    EXPECT_TRUE(truncated.error().message.contains(QStringLiteral("truncated")));

    writeFile(path(QStringLiteral("gone.pgm")), "this is not an image at all");
    auto garbage = loadRosMap(path(QStringLiteral("m.yaml")));
    ASSERT_FALSE(garbage);
    EXPECT_TRUE(garbage.error().message.contains(QStringLiteral("cannot decode")));
}
