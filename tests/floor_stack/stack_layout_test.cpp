// The floor stack's geometry (no OpenGL): floors at their elevations, maps side by side or by their
// placement, elevators vertical.
#include "widgets/floor_stack/stack_layout.h"

#include "io/project_file.h"

#include "support/test_files.h"

#include <gtest/gtest.h>

using namespace waymark;

namespace {

Project demo() {
    const QString path = test::sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark"));
    auto p = readProjectFile(path);
    EXPECT_TRUE(p);
    Project project = std::move(p).value();
    EXPECT_TRUE(loadProjectMaps(project, path).empty());
    // Without the placements the demo ships with: these tests are about laying out unplaced maps.
    for (LocalMap& m : project.maps)
        m.floorPlacement.reset();
    return project;
}

struct Rect {
    double x0, y0, x1, y1;
};

Rect worldRect(const StackLayout& layout, const LocalMap& m) {
    Rect r{1e9, 1e9, -1e9, -1e9};
    for (const glm::dvec2& c : StackLayout::gridCornersInMap(*m.grid)) {
        const auto w = *layout.toWorld(m.id, {c.x, c.y});
        r = {std::min(r.x0, w.x), std::min(r.y0, w.y), std::max(r.x1, w.x), std::max(r.y1, w.y)};
    }
    return r;
}

} // namespace

TEST(StackLayout, TheDemoHospitalSideBySideWithAVerticalElevator) {
    const Project p = demo();
    const StackLayout layout = StackLayout::compute(p, 3.0);
    ASSERT_EQ(layout.floors().size(), 2u);
    EXPECT_EQ(layout.floors()[0].floorId, QStringLiteral("ground"));
    EXPECT_DOUBLE_EQ(layout.floors()[1].z, 4.2 * 3.0);
    EXPECT_EQ(layout.maps().size(), 8u);
    // Maps of one floor do not overlap when laid out side by side.
    for (const Floor& f : p.floors) {
        const auto maps = p.mapsOnFloor(f.id);
        for (std::size_t i = 0; i < maps.size(); ++i)
            for (std::size_t j = i + 1; j < maps.size(); ++j) {
                const Rect a = worldRect(layout, *maps[i]);
                const Rect b = worldRect(layout, *maps[j]);
                EXPECT_TRUE(a.x1 <= b.x0 || b.x1 <= a.x0 || a.y1 <= b.y0 || b.y1 <= a.y0)
                    << maps[i]->id.toStdString() << " overlaps " << maps[j]->id.toStdString();
            }
        for (const LocalMap* m : maps)
            EXPECT_DOUBLE_EQ(layout.toWorld(m->id, {0, 0})->z, f.elevationM * 3.0);
    }
    // Elevator A's two nodes are above each other.
    const Connector& elevator = p.connectors.front();
    std::vector<glm::dvec3> ends;
    for (const QString& id : elevator.nodeIds) {
        const SwitchingNode* n = p.find<SwitchingNode>(id);
        const auto first = n->placements.begin();
        ends.push_back(*layout.toWorld(first.key(), {first.value().x, first.value().y}));
    }
    ASSERT_EQ(ends.size(), 2u);
    EXPECT_NEAR(ends[0].x, ends[1].x, 1e-9);
    EXPECT_NEAR(ends[0].y, ends[1].y, 1e-9);
    EXPECT_NE(ends[0].z, ends[1].z);
}

TEST(StackLayout, AFloorPlacementPutsTheMapWhereItSays) {
    Project p = demo();
    LocalMap* icu = p.find<LocalMap>(QStringLiteral("icu"));
    icu->floorPlacement = Pose2D{10.0, 5.0, std::numbers::pi / 2};
    const StackLayout layout = StackLayout::compute(p, 1.0);
    ASSERT_TRUE(layout.map(QStringLiteral("icu"))->fromFloorPlacement);
    EXPECT_FALSE(layout.map(QStringLiteral("ama"))->fromFloorPlacement);
    // Map point (1, 0) is 1 m along the floor's +y from the map's placed origin.
    const glm::dvec3 o = *layout.toWorld(QStringLiteral("icu"), {0, 0});
    const glm::dvec3 x = *layout.toWorld(QStringLiteral("icu"), {1, 0});
    EXPECT_NEAR(x.x - o.x, 0.0, 1e-9);
    EXPECT_NEAR(x.y - o.y, 1.0, 1e-9);
    const glm::dvec2 heading = layout.headingToWorld(QStringLiteral("icu"), 0.0);
    EXPECT_NEAR(heading.y, 1.0, 1e-9);
}

TEST(StackLayout, LeavesOutMapsWithoutFloorOrGridAndScalesAutomatically) {
    Project p = demo();
    p.find<LocalMap>(QStringLiteral("icu"))->floorId.clear();
    p.find<LocalMap>(QStringLiteral("ama"))->grid.reset();
    const StackLayout layout = StackLayout::compute(p);
    EXPECT_EQ(layout.maps().size(), 6u);
    EXPECT_FALSE(layout.toWorld(QStringLiteral("icu"), {0, 0}));
    const double auto_ = StackLayout::autoExaggeration(p);
    EXPECT_GT(auto_, 1.0);
    EXPECT_LE(auto_, 50.0);
    Project flat;
    EXPECT_DOUBLE_EQ(StackLayout::autoExaggeration(flat), 1.0);
}
