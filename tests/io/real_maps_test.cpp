// The sample maps from nav2 (tests/data/maps), decoded by OpenCV as an independent reference.
#include "io/ros_map.h"

#include "support/test_files.h"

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

int referenceCell(int v, const MapMetadata& m) {
    const double p = m.negate ? v / 255.0 : (255.0 - v) / 255.0;
    if (p >= m.occupiedThresh)
        return 100;
    if (p <= m.freeThresh)
        return 0;
    return -1;
}

} // namespace

TEST_P(RealMapTest, LoadsWithTheRightGeometryAndEveryCellAgreesWithOpenCv) {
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
    CellCounts reference;
    int mismatches = 0;
    for (int y = 0; y < img.rows; ++y)
        for (int x = 0; x < img.cols; ++x) {
            const int cell = referenceCell(img.at<std::uint8_t>(y, x), map.value().metadata);
            (cell == 0 ? reference.free : cell == 100 ? reference.occupied : reference.unknown)++;
            mismatches += g.at(x, g.height() - 1 - y) != cell;
        }
    EXPECT_EQ(mismatches, 0);
    const CellCounts counts = g.countCells();
    EXPECT_EQ(counts.free, reference.free);
    EXPECT_EQ(counts.occupied, reference.occupied);
    EXPECT_EQ(counts.unknown, reference.unknown);
    EXPECT_EQ(counts.partial, 0u);
    EXPECT_GT(counts.free, 0u);
    EXPECT_GT(counts.occupied, 0u);
}

INSTANTIATE_TEST_SUITE_P(Nav2, RealMapTest,
                         ::testing::Values(RealMap{"turtlebot3_world.yaml", 384, 384, 0.05, {-10, -10, 0}},
                                           RealMap{"warehouse.yaml", 1006, 1674, 0.03, {-15.1, -25, 0}},
                                           RealMap{"depot.yaml", 604, 307, 0.05, {0, 0, 0}}),
                         [](const auto& info) { return std::string(info.param.file).substr(0, 5); });
