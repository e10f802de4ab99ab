// The sample maps from nav2 (tests/data/maps), decoded by OpenCV and classified by nav2's rule as
// transcribed from its map_io.cpp (support/nav2_map_io.h), under their own YAML and under other
// thresholds, negate and modes.
#include "io/ros_map.h"

#include "support/nav2_map_io.h"
#include "support/test_files.h"

#include <QTemporaryDir>

#include <opencv2/imgcodecs.hpp>

#include <gtest/gtest.h>

using namespace waymark;

namespace {

struct RealMap {
    const char* file;
    int width;
    int height;
    double resolution;
    Pose2D origin;
};

class RealMapTest : public ::testing::TestWithParam<RealMap> {};

test::nav2::Mode nav2Mode(MapMode mode) {
    return mode == MapMode::Trinary ? test::nav2::Mode::Trinary
           : mode == MapMode::Scale ? test::nav2::Mode::Scale
                                    : test::nav2::Mode::Raw;
}

/// Counts of nav2's cells for the image under `p`, and how many of `grid`'s cells differ from them.
struct Comparison {
    CellCounts reference;
    int mismatches = 0;
};

Comparison compare(const cv::Mat& img, const OccupancyGrid& g, const test::nav2::LoadParameters& p) {
    Comparison c;
    for (int y = 0; y < img.rows; ++y)
        for (int x = 0; x < img.cols; ++x) {
            const int cell = test::nav2::loadGrey(img.at<std::uint8_t>(y, x), p);
            (cell == 0     ? c.reference.free
             : cell == 100 ? c.reference.occupied
             : cell < 0    ? c.reference.unknown
                           : c.reference.partial)++;
            c.mismatches += g.at(x, g.height() - 1 - y) != cell;
        }
    return c;
}

} // namespace

TEST_P(RealMapTest, LoadsWithTheRightGeometryAndEveryCellAgreesWithNav2) {
    const RealMap& expected = GetParam();
    const QString yaml = test::dataPath(QStringLiteral("maps/nav2/%1").arg(QLatin1String(expected.file)));
    auto map = loadRosMap(yaml);
    ASSERT_TRUE(map) << map.error().toString().toStdString();
    const OccupancyGrid& g = map.value().grid;
    EXPECT_EQ(g.width(), expected.width);
    EXPECT_EQ(g.height(), expected.height);
    EXPECT_DOUBLE_EQ(g.resolution(), expected.resolution);
    EXPECT_EQ(g.origin(), expected.origin);

    const cv::Mat img = cv::imread(map.value().imagePath.toStdString(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(img.type(), CV_8UC1);
    ASSERT_EQ(img.cols, g.width());
    ASSERT_EQ(img.rows, g.height());
    const MapMetadata& m = map.value().metadata;
    const Comparison c = compare(img, g, {m.occupiedThresh, m.freeThresh, m.negate, nav2Mode(m.mode)});
    EXPECT_EQ(c.mismatches, 0);
    const CellCounts counts = g.countCells();
    EXPECT_EQ(counts.free, c.reference.free);
    EXPECT_EQ(counts.occupied, c.reference.occupied);
    EXPECT_EQ(counts.unknown, c.reference.unknown);
    EXPECT_EQ(counts.partial, 0u);
    EXPECT_GT(counts.free, 0u);
    EXPECT_GT(counts.occupied, 0u);
}

TEST_P(RealMapTest, OtherThresholdsNegateAndModesAgreeWithNav2) {
    const RealMap& expected = GetParam();
    const QString image = test::dataPath(QStringLiteral("maps/nav2/%1").arg(QLatin1String(expected.file)))
                              .replace(QStringLiteral(".yaml"), QStringLiteral(".pgm"));
    const cv::Mat img = cv::imread(image.toStdString(), cv::IMREAD_UNCHANGED);
    ASSERT_EQ(img.type(), CV_8UC1);
    QTemporaryDir dir;
    using test::nav2::Mode;
    const test::nav2::LoadParameters variants[] = {
        {1.0, 0.0, false, Mode::Trinary}, {0.65, 0.196, true, Mode::Trinary},
        {0.6, 0.2, false, Mode::Trinary}, {0.65, 0.196, false, Mode::Scale},
        {0.9, 0.1, true, Mode::Scale},    {0.65, 0.196, false, Mode::Raw}};
    for (const auto& p : variants) {
        const QString yaml = dir.filePath(QStringLiteral("v.yaml"));
        test::writeFile(yaml, QStringLiteral("image: %1\nresolution: 0.05\norigin: [0, 0, 0]\nmode: %2\n"
                                             "negate: %3\noccupied_thresh: %4\nfree_thresh: %5\n")
                                  .arg(image)
                                  .arg(QLatin1String(p.mode == Mode::Trinary ? "trinary"
                                                     : p.mode == Mode::Scale ? "scale"
                                                                             : "raw"))
                                  .arg(p.negate ? 1 : 0)
                                  .arg(p.occupied_thresh)
                                  .arg(p.free_thresh)
                                  .toUtf8());
        auto map = loadRosMap(yaml);
        ASSERT_TRUE(map) << map.error().toString().toStdString();
        const Comparison c = compare(img, map.value().grid, p);
        EXPECT_EQ(c.mismatches, 0) << "occupied " << p.occupied_thresh << " free " << p.free_thresh
                                   << " negate " << p.negate << " mode " << int(p.mode);
        if (p.occupied_thresh == 1.0 &&
            p.free_thresh == 0.0) { // the audit's case: nothing is strictly beyond
            EXPECT_EQ(map.value().grid.countCells().unknown, map.value().grid.cellCount());
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Nav2, RealMapTest,
                         ::testing::Values(RealMap{"turtlebot3_world.yaml", 384, 384, 0.05, {-10, -10, 0}},
                                           RealMap{"warehouse.yaml", 1006, 1674, 0.03, {-15.1, -25, 0}},
                                           RealMap{"depot.yaml", 604, 307, 0.05, {0, 0, 0}}),
                         [](const auto& info) { return std::string(info.param.file).substr(0, 5); });
