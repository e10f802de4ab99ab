// An elevator candidate of a pressure map made a connector with its switching nodes, as one undo step.
#include "io/project_file.h"
#include "model/document.h"
#include "model/elevator_plan.h"
#include "model/floor_segmentation.h"
#include "model/pressure_map.h"
#include "sim/route_run.h"

#include "support/test_files.h"

#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>

using namespace waymark;

namespace {

/// Three floors 4.2 m apart, a free 40 m square map on each: the ground floor's in the floor's frame, the
/// 1st floor's placed at (10, 5) turned a quarter left, the 2nd floor's at (−3, 0).
Project stackedProject(bool elevations) {
    Project p;
    const char* ids[] = {"ground", "first", "second"};
    const Pose2D placements[] = {{0, 0, 0}, {10, 5, std::numbers::pi / 2}, {-3, 0, 0}};
    for (int i = 0; i < 3; ++i) {
        p.floors.push_back(Floor{QString::fromLatin1(ids[i]), QStringLiteral("Floor %1").arg(i), i,
                                 elevations ? 4.2 * i : 0.0, std::nullopt});
        LocalMap m;
        m.id = QStringLiteral("map-%1").arg(ids[i]);
        m.name = m.id;
        m.floorId = QString::fromLatin1(ids[i]);
        m.grid = std::make_shared<OccupancyGrid>(400, 400, 0.1, Pose2D{-20, -20, 0}, OccupancyGrid::Free);
        m.floorPlacement = placements[i];
        p.maps.push_back(m);
    }
    return p;
}

/// What the segmentation of a ride from the ground floor to the 1st (and, with `upTo2`, the 2nd) says.
Segmentation rides(bool upTo2) {
    Segmentation s;
    for (int i = 0; i < (upTo2 ? 3 : 2); ++i) {
        DetectedFloor f;
        f.order = i;
        f.elevationM = 4.1 * i; // a barometer's elevation is a little off the building's
        s.floors.push_back(f);
    }
    return s;
}

ElevatorCandidate candidateAt(double x, double y, bool upTo2) {
    ElevatorCandidate c;
    c.x = x;
    c.y = y;
    c.rides = {{100, 110}, {200, 210}};
    c.floorsJoined = {{0, 1}, {1, upTo2 ? 2 : 0}};
    return c;
}

} // namespace

TEST(ElevatorPlan, MakesAConnectorWithANodeOnEachFloorAtTheShaftsPlaceAsOneUndoStep) {
    Document doc(stackedProject(true), {});
    const Project before = doc.project();
    auto plan = planElevatorFromCandidate(doc.project(), QStringLiteral("map-ground"),
                                          candidateAt(3, 4, true), rides(true), 0);
    ASSERT_TRUE(plan) << plan.error().toString().toStdString();
    const ElevatorPlan& p = plan.value();
    EXPECT_TRUE(p.newConnector);
    ASSERT_EQ(p.stops.size(), 3u);
    EXPECT_EQ(p.stops[0].mapId, QStringLiteral("map-ground"));
    EXPECT_NEAR(p.stops[0].placement.x, 3.0, 1e-9);
    EXPECT_NEAR(p.stops[0].placement.y, 4.0, 1e-9);
    // (3, 4) of the floor's frame on the 1st floor's map, placed at (10, 5, 90°): (−1, 7), worked by hand:
    // (3 − 10, 4 − 5) = (−7, −1) turned a quarter right.
    EXPECT_EQ(p.stops[1].mapId, QStringLiteral("map-first"));
    EXPECT_NEAR(p.stops[1].placement.x, -1.0, 1e-9);
    EXPECT_NEAR(p.stops[1].placement.y, 7.0, 1e-9);
    EXPECT_EQ(p.stops[2].mapId, QStringLiteral("map-second"));
    EXPECT_NEAR(p.stops[2].placement.x, 6.0, 1e-9);
    EXPECT_NEAR(p.stops[2].placement.y, 4.0, 1e-9);
    EXPECT_NE(p.stops[0].nodeId, p.stops[1].nodeId);
    EXPECT_NE(p.stops[1].tagId, p.stops[2].tagId);

    ASSERT_TRUE(applyElevatorPlan(doc, p));
    EXPECT_EQ(doc.undoStack()->count(), 1);
    ASSERT_EQ(doc.project().connectors.size(), 1u);
    const Connector& c = doc.project().connectors.front();
    EXPECT_EQ(c.kind, ConnectorKind::Elevator);
    ASSERT_EQ(c.nodeIds.size(), 3);
    for (int i = 0; i < 3; ++i) {
        const SwitchingNode* n = doc.project().find<SwitchingNode>(c.nodeIds[i]);
        ASSERT_TRUE(n);
        EXPECT_EQ(n->placements.size(), 1);
        EXPECT_TRUE(n->placements.contains(p.stops[std::size_t(i)].mapId));
    }
    // The ids and tags are new and distinct.
    EXPECT_EQ(doc.project().switchingNodes.size(), 3u);
    doc.undoStack()->undo();
    EXPECT_TRUE(doc.project().connectors.empty());
    EXPECT_TRUE(doc.project().switchingNodes.empty());
    EXPECT_EQ(doc.project().floors, before.floors);
    doc.undoStack()->redo();
    EXPECT_EQ(doc.project().connectors.size(), 1u);
}

TEST(ElevatorPlan, FloorsWithoutElevationsAreMatchedByOrderAndAMissingFloorIsSaid) {
    Document doc(stackedProject(false), {});
    // From the 1st floor's map (its layer floor is the log's floor 1), rides down to 0 and up to 2.
    auto plan = planElevatorFromCandidate(doc.project(), QStringLiteral("map-first"),
                                          candidateAt(-1, 7, true), rides(true), 1);
    ASSERT_TRUE(plan) << plan.error().toString().toStdString();
    ASSERT_EQ(plan.value().stops.size(), 3u);
    EXPECT_EQ(plan.value().stops[1].floorId, QStringLiteral("ground"));
    EXPECT_NEAR(plan.value().stops[1].placement.x, 3.0, 1e-9);
    EXPECT_NEAR(plan.value().stops[1].placement.y, 4.0, 1e-9);
    EXPECT_EQ(plan.value().stops[2].floorId, QStringLiteral("second"));

    // Elevations known, but the log found a floor 8 m above the top one: that stop is left, and said.
    Document two(stackedProject(true), {});
    Segmentation s = rides(true);
    s.floors[2].elevationM = 16.0;
    auto partial =
        planElevatorFromCandidate(two.project(), QStringLiteral("map-ground"), candidateAt(3, 4, true), s, 0);
    ASSERT_TRUE(partial);
    EXPECT_EQ(partial.value().stops.size(), 2u);
    ASSERT_FALSE(partial.value().notes.isEmpty());
    EXPECT_TRUE(partial.value().notes.join(QLatin1Char(' ')).contains(QStringLiteral("16.0 m above")));
}

TEST(ElevatorPlan, AnExistingNodeNearTheCandidateIsReusedAndUnmappedPlacesRefused) {
    Document doc(stackedProject(true), {});
    SwitchingNode lobby;
    lobby.id = QStringLiteral("sn-lobby");
    lobby.name = QStringLiteral("Lobby");
    lobby.tagId = 7;
    lobby.placements.insert(QStringLiteral("map-ground"), Pose2D{3.8, 4.5, 1.0});
    doc.addSwitchingNode(lobby);
    auto plan = planElevatorFromCandidate(doc.project(), QStringLiteral("map-ground"),
                                          candidateAt(3, 4, false), rides(false), 0);
    ASSERT_TRUE(plan);
    EXPECT_FALSE(plan.value().stops[0].newNode);
    EXPECT_EQ(plan.value().stops[0].nodeId, QStringLiteral("sn-lobby"));
    EXPECT_EQ(plan.value().name, QStringLiteral("Elevator at Lobby"));
    EXPECT_EQ(plan.value().stops[1].tagId, 8);

    // A candidate outside every map of the other floor: no stop there, so no connector.
    auto outside = planElevatorFromCandidate(doc.project(), QStringLiteral("map-ground"),
                                             candidateAt(19, -19, false), rides(false), 0);
    ASSERT_FALSE(outside);
    EXPECT_TRUE(outside.error().message.contains(QStringLiteral("no map of Floor 1 covers")));
    EXPECT_FALSE(planElevatorFromCandidate(doc.project(), QStringLiteral("nope"), candidateAt(3, 4, false),
                                           rides(false), 0));
}

TEST(ElevatorPlan, TheDemoRouteRunsElevatorIsElevatorAAlready) {
    // The simulator rides Elevator A (sn-11) from the entrance map: the candidate is that elevator, which
    // already stops on the 1st floor, so the plan changes nothing and says why.
    const QString projectPath = test::sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark"));
    auto project = readProjectFile(projectPath);
    ASSERT_TRUE(project);
    ASSERT_TRUE(loadProjectMaps(project.value(), projectPath).empty());
    sim::PressureSimOptions o;
    o.seed = 3;
    auto route = sim::simulateRouteRun(project.value(), QStringLiteral("entrance"), o);
    ASSERT_TRUE(route);
    auto s = segmentPressure(route.value().run.log);
    ASSERT_TRUE(s);
    auto m = buildPressureMap(route.value().run.log, route.value().path, s.value(), {});
    ASSERT_TRUE(m);
    ASSERT_EQ(m.value().candidates.size(), 1u);
    Document doc(project.value(), projectPath);
    auto plan = planElevatorFromCandidate(doc.project(), QStringLiteral("entrance"),
                                          m.value().candidates.front(), s.value(), m.value().floorOrder);
    ASSERT_TRUE(plan) << plan.error().toString().toStdString();
    EXPECT_FALSE(plan.value().newConnector);
    EXPECT_EQ(plan.value().connectorId, QStringLiteral("elevator-a"));
    EXPECT_EQ(plan.value().stops.front().nodeId, QStringLiteral("sn-11"));
    EXPECT_FALSE(plan.value().changesProject());
    EXPECT_TRUE(plan.value()
                    .notes.join(QLatin1Char(' '))
                    .contains(QStringLiteral("Elevator A already stops on 1st floor")));
    EXPECT_FALSE(applyElevatorPlan(doc, plan.value()));
    EXPECT_EQ(doc.undoStack()->count(), 0);

    // Without Elevator A, the same ride makes an elevator at sn-11 with a node on the 1st floor.
    doc.remove(ObjectKind::Connector, QStringLiteral("elevator-a"));
    auto fresh = planElevatorFromCandidate(doc.project(), QStringLiteral("entrance"),
                                           m.value().candidates.front(), s.value(), m.value().floorOrder);
    ASSERT_TRUE(fresh) << fresh.error().toString().toStdString();
    EXPECT_TRUE(fresh.value().newConnector);
    ASSERT_EQ(fresh.value().stops.size(), 2u);
    EXPECT_EQ(fresh.value().stops[1].floorId, QStringLiteral("first"));
    ASSERT_TRUE(applyElevatorPlan(doc, fresh.value()));
    const Connector* made = doc.project().find<Connector>(fresh.value().connectorId);
    ASSERT_TRUE(made);
    EXPECT_TRUE(made->nodeIds.contains(QStringLiteral("sn-11")));
}
