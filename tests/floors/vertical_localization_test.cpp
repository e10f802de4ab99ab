#include "model/barometry.h"
#include "model/vertical_localization.h"

#include <gtest/gtest.h>

using namespace waymark;

namespace {

std::vector<FloorLevel> stack() {
    std::vector<FloorLevel> floors;
    const double elevations[] = {0.0, 4.4, 11.0, 14.6};
    for (int i = 0; i < 4; ++i)
        floors.push_back({QStringLiteral("f%1").arg(i), barometry::pressureAbove(1010.0, elevations[i])});
    return floors;
}

} // namespace

TEST(VerticalLocalization, TheNearestFloorWithItsConfidence) {
    const auto floors = stack();
    for (std::size_t i = 0; i < floors.size(); ++i) {
        const auto e = localizeFloor(floors, floors[i].meanHpa + 0.01);
        ASSERT_TRUE(e);
        EXPECT_EQ(e->floorId, floors[i].floorId);
        EXPECT_GT(e->confidence, 0.95);
        EXPECT_NEAR(e->offsetHpa, 0.01, 1e-9);
        EXPECT_FALSE(e->outsideStack);
    }
    // Halfway between two floors: a coin toss.
    const double between = (floors[2].meanHpa + floors[3].meanHpa) / 2;
    const auto e = localizeFloor(floors, between);
    ASSERT_TRUE(e);
    EXPECT_NEAR(e->confidence, 0.5, 0.01);
    EXPECT_FALSE(localizeFloor({}, 1000.0));
}

TEST(VerticalLocalization, TheReferenceRemovesTheWeather) {
    const auto floors = stack();
    // The weather fell 3 hPa since mapping: without the reference the 4th floor reads like far above.
    const double reading = floors[1].meanHpa - 3.0;
    const auto wrong = localizeFloor(floors, reading);
    ASSERT_TRUE(wrong);
    EXPECT_EQ(wrong->floorId, QStringLiteral("f3"));
    EXPECT_TRUE(wrong->outsideStack);
    const auto right = localizeFloor(floors, reading, ReferenceReading{1007.0, 1010.0});
    ASSERT_TRUE(right);
    EXPECT_EQ(right->floorId, QStringLiteral("f1"));
    EXPECT_NEAR(right->correctedHpa, floors[1].meanHpa, 1e-9);
    EXPECT_GT(right->confidence, 0.99);
}

TEST(VerticalLocalization, FloorLevelsOfAProject) {
    Project p;
    p.floors = {{QStringLiteral("b"), QStringLiteral("B"), 1, 4.2, 1009.3},
                {QStringLiteral("a"), QStringLiteral("A"), 0, 0.0, 1009.8},
                {QStringLiteral("c"), QStringLiteral("C"), 2, 8.0, std::nullopt}};
    const auto levels = floorLevels(p);
    ASSERT_EQ(levels.size(), 2u);
    EXPECT_EQ(levels[0].floorId, QStringLiteral("a"));
    const auto e = localizeFloor(levels, 1009.35);
    ASSERT_TRUE(e);
    EXPECT_EQ(e->floorId, QStringLiteral("b"));
}
