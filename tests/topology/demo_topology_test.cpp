// The global topology, routes and alignment on the bundled demo hospital (DESIGN.md §6).
#include "resources/demo_generator/demo_hospital.h"

#include "io/project_file.h"
#include "model/document.h"
#include "model/live_topology.h"
#include "model/map_alignment.h"
#include "model/topology_builder.h"

#include "support/test_files.h"

#include <gtest/gtest.h>

using namespace waymark;

namespace {

Project loadDemo() {
    const QString path = test::sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark"));
    auto project = readProjectFile(path);
    EXPECT_TRUE(project) << project.error().toString().toStdString();
    Project p = project ? std::move(project).value() : Project{};
    EXPECT_TRUE(loadProjectMaps(p, path).empty());
    return p;
}

QString poiId(const Project& p, const char* name) {
    const Poi* poi = p.poiByName(QString::fromUtf8(name));
    EXPECT_TRUE(poi) << name;
    return poi ? poi->id : QString();
}

std::vector<QString> switchingNodes(const Route& r) {
    std::vector<QString> ids;
    for (const RouteNode& n : r.nodes)
        if (n.kind == TopologyNode::Kind::SwitchingNode)
            ids.push_back(n.id);
    return ids;
}

std::vector<QString> legMaps(const Route& r) {
    std::vector<QString> ids;
    for (const RouteLeg& leg : r.legs)
        ids.push_back(leg.kind == RouteLeg::Kind::Local ? leg.mapId
                                                        : QStringLiteral("connector:") + leg.connectorId);
    return ids;
}

const QString kIcs = QStringLiteral("Intensive Care Station");

} // namespace

TEST(DemoTopology, HasNoProblems) {
    const Project p = loadDemo();
    const Topology t = TopologyBuilder().build(p);
    for (const Problem& problem : t.problems)
        ADD_FAILURE() << problem.toString(p).toStdString();
    EXPECT_EQ(t.nodes.size(), p.pois.size() + 15); // 14 POIs; 8 switching nodes, all but sn-11 on two maps
    EXPECT_EQ(t.countEdges(TopologyEdge::Kind::Link), 7u);
    EXPECT_EQ(t.countEdges(TopologyEdge::Kind::Connector), 2u); // sn-11 to both placements of sn-4
}

TEST(DemoTopology, IntensiveCareStationToAmaEntranceCrossesThreeSwitchingNodesAndFourMaps) {
    const Project p = loadDemo();
    const Topology t = TopologyBuilder().build(p);
    const Router router(t, p.schedules);
    for (const WeekTime departure : {weekTime(1, 9, 30), weekTime(3, 14, 0), weekTime(7, 3, 15)}) {
        const auto route =
            router.route(poiId(p, "Intensive Care Station"), poiId(p, "AMA Entrance"), departure);
        ASSERT_TRUE(route) << route.error().message.toStdString();
        const Route& r = route.value();
        EXPECT_EQ(switchingNodes(r), (std::vector<QString>{QStringLiteral("sn-1"), QStringLiteral("sn-2"),
                                                           QStringLiteral("sn-3")}));
        EXPECT_EQ(legMaps(r), (std::vector<QString>{QStringLiteral("icu"), QStringLiteral("waiting"),
                                                    QStringLiteral("offices"), QStringLiteral("ama")}));
        // The building is 112 m long; ICS is 14 m from its west end, the entrance 2 m from the east end.
        EXPECT_GT(r.lengthM, 96.0);
        EXPECT_LT(r.lengthM, 115.0);
        EXPECT_NEAR(r.durationS, r.lengthM / 1.0, 1e-6); // 1 m/s, no schedule on the 1st floor
        // Every leg's path lies on its own map, on cells a robot of 0.3 m radius fits.
        for (const RouteLeg& leg : r.legs) {
            const LocalMap* map = p.find<LocalMap>(leg.mapId);
            const TraversabilityMask mask(*map->grid, TraversalRules{});
            ASSERT_GE(leg.path.size(), 2u);
            for (std::size_t i = 1; i + 1 < leg.path.size(); ++i) {
                const auto cell = map->grid->cellAt(leg.path[i]);
                ASSERT_TRUE(cell);
                EXPECT_EQ(mask.at(cell->col, cell->row), TraversabilityMask::Free) << leg.mapId.toStdString();
            }
        }
    }
}

TEST(DemoTopology, RemovingASwitchingNodePlacementBreaksTheRouteWithAClearReason) {
    Document doc(loadDemo(), QString());
    LiveTopology live(&doc);
    const QString from = poiId(doc.project(), "Intensive Care Station"),
                  to = poiId(doc.project(), "AMA Entrance");
    ASSERT_TRUE(live.route(from, to, weekTime(2, 10, 0)));

    ASSERT_TRUE(doc.setPlacement(QStringLiteral("sn-2"), QStringLiteral("offices"), std::nullopt));
    const auto broken = live.route(from, to, weekTime(2, 10, 0));
    ASSERT_FALSE(broken);
    const QString reason = broken.error().message;
    EXPECT_TRUE(
        reason.contains(QStringLiteral("no route from POI “Intensive Care Station” to POI “AMA Entrance”")))
        << reason.toStdString();
    EXPECT_TRUE(reason.contains(QStringLiteral("map “ama” is reached only from map(s) “offices”, “ama”")))
        << reason.toStdString();
    EXPECT_TRUE(reason.contains(
        QStringLiteral("switching node “Waiting Room / Offices” is placed on map “waiting” only")))
        << reason.toStdString();
    // The topology says so too: offices and ama are cut off from the rest.
    bool reported = false;
    for (const Problem& problem : live.problems())
        reported =
            reported || problem.message.contains(QStringLiteral("not connected to the rest of the topology"));
    EXPECT_TRUE(reported);

    doc.undoStack()->undo();
    EXPECT_TRUE(live.route(from, to, weekTime(2, 10, 0)));
}

TEST(DemoTopology, TheTunnelScheduleChangesTheRouteAtHalfPastNineButNotAtTwo) {
    const Project p = loadDemo();
    ASSERT_EQ(p.schedules.size(), 1u);
    EXPECT_EQ(p.find<LocalMap>(QStringLiteral("tunnel"))->scheduleId, p.schedules[0].id);
    Document doc{Project(p), QString()};
    LiveTopology live(&doc);
    const QString from = poiId(p, "Main Entrance"), to = poiId(p, "Goods Reception");
    const auto at = [&](int day, int hour, int minute) {
        const auto r = live.route(from, to, weekTime(day, hour, minute));
        EXPECT_TRUE(r) << r.error().message.toStdString();
        return r ? r.value() : Route{};
    };
    const std::vector<QString> tunnel{QStringLiteral("entrance"), QStringLiteral("tunnel"),
                                      QStringLiteral("service")};
    const std::vector<QString> corridor{QStringLiteral("entrance"), QStringLiteral("service")};

    for (int weekday = 1; weekday <= 5; ++weekday) {
        const Route rush = at(weekday, 9, 30), afternoon = at(weekday, 14, 0);
        EXPECT_EQ(legMaps(rush), corridor);
        EXPECT_EQ(switchingNodes(rush), std::vector<QString>{QStringLiteral("sn-12")});
        EXPECT_EQ(legMaps(afternoon), tunnel);
        EXPECT_EQ(switchingNodes(afternoon),
                  (std::vector<QString>{QStringLiteral("sn-13"), QStringLiteral("sn-14")}));
        // Through the tunnel is shorter; at 9:30 the corridor is faster.
        EXPECT_LT(afternoon.lengthM, rush.lengthM);
        EXPECT_NEAR(rush.durationS, rush.lengthM, 1e-6);
        EXPECT_LT(afternoon.durationS, rush.durationS);
    }
    // Weekends have no rush; and without the schedule 9:30 is like 14:00.
    EXPECT_EQ(legMaps(at(6, 9, 30)), tunnel);
    ASSERT_TRUE(doc.setProperty(ObjectKind::Map, QStringLiteral("tunnel"), Property::Schedule, QString()));
    EXPECT_EQ(legMaps(at(2, 9, 30)), tunnel);
    doc.undoStack()->undo();
    EXPECT_EQ(legMaps(at(2, 9, 30)), corridor);
    // Leaving just before 9 the robot is in the tunnel before the rush starts.
    EXPECT_EQ(legMaps(at(2, 8, 58)), tunnel);
}

TEST(DemoAlignment, RecoversTheTrueRelativeFramesOfTheMaps) {
    const Project p = loadDemo();
    const AlignmentResult result = alignMaps(p);
    EXPECT_TRUE(result.problems.empty());
    ASSERT_EQ(result.floors.size(), 2u);
    QHash<QString, Pose2D> truth, placed;
    for (const auto& [id, frame] : demo::demoMapFrames())
        truth.insert(id, frame);
    for (const FloorAlignment& f : result.floors) {
        EXPECT_LT(f.maxResidualM, 0.02)
            << f.floorId.toStdString(); // annotations are rounded to the mm and mrad
        for (const AlignedMap& m : f.maps) {
            EXPECT_FALSE(m.flagged);
            placed.insert(m.mapId, m.placement);
        }
    }
    // The ground floor closes a loop (hall, tunnel, corridor): three tags, least squares.
    EXPECT_EQ(result.floors[0].observations, 3);
    int pairs = 0;
    for (const LocalMap& a : p.maps)
        for (const LocalMap& b : p.maps) {
            if (a.floorId != b.floorId || a.id == b.id)
                continue;
            const Pose2D expected = compose(inverse(truth.value(a.id)), truth.value(b.id));
            const Pose2D got = compose(inverse(placed.value(a.id)), placed.value(b.id));
            EXPECT_NEAR(got.x, expected.x, 0.05) << a.id.toStdString() << "<-" << b.id.toStdString();
            EXPECT_NEAR(got.y, expected.y, 0.05) << a.id.toStdString() << "<-" << b.id.toStdString();
            EXPECT_NEAR(normalizeAngle(got.theta - expected.theta), 0.0, 0.003);
            if (const auto direct = relativeTransform(p, a.id, b.id)) {
                // One tag: its heading, rounded to the mrad, turns a lever of up to 30 m.
                EXPECT_NEAR(direct->x, expected.x, 0.03);
                EXPECT_NEAR(direct->y, expected.y, 0.03);
                EXPECT_NEAR(normalizeAngle(direct->theta - expected.theta), 0.0, 0.002);
                ++pairs;
            }
        }
    EXPECT_EQ(pairs, 2 * (4 + 3)); // tag-sharing pairs, both ways: 4 on the 1st floor, 3 on the ground floor
}

/// The demo as the generator had it before aligning (it ships aligned).
Project loadUnplacedDemo() {
    Project p = loadDemo();
    for (LocalMap& m : p.maps)
        m.floorPlacement.reset();
    return p;
}

TEST(DemoAlignment, StoresThePlacementsAsOneUndoableStep) {
    Document doc(loadUnplacedDemo(), QString());
    const AlignmentResult result = alignMaps(doc.project());
    const int before = doc.undoStack()->count();
    EXPECT_EQ(applyAlignment(doc, result), 8);
    EXPECT_EQ(doc.undoStack()->count(), before + 1);
    for (const FloorAlignment& f : result.floors)
        for (const AlignedMap& m : f.maps)
            EXPECT_EQ(doc.project().find<LocalMap>(m.mapId)->floorPlacement, m.placement);
    EXPECT_EQ(applyAlignment(doc, alignMaps(doc.project())), 0); // the anchors kept their placement
    doc.undoStack()->undo();
    for (const LocalMap& m : doc.project().maps)
        EXPECT_FALSE(m.floorPlacement);

    // With placements the routing heuristic works across maps: the same routes, fewer expansions.
    doc.undoStack()->redo();
    const Topology placedTopology = TopologyBuilder().build(doc.project());
    const Project plain = loadUnplacedDemo();
    const Topology plainTopology = TopologyBuilder().build(plain);
    const Router withPlacements(placedTopology, plain.schedules), without(plainTopology, plain.schedules);
    const QString from = poiId(plain, "Intensive Care Station"), to = poiId(plain, "Kitchen");
    const auto a = withPlacements.route(from, to, weekTime(1, 12, 0));
    const std::size_t placedExpansions = withPlacements.lastExpansions();
    const auto b = without.route(from, to, weekTime(1, 12, 0));
    ASSERT_TRUE(a && b);
    EXPECT_NEAR(a.value().durationS, b.value().durationS, 1e-9);
    EXPECT_LE(placedExpansions, without.lastExpansions());
}
