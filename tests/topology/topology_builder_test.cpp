// Building the topology from grids, and keeping it current incrementally.
#include "model/document.h"
#include "model/live_topology.h"
#include "model/topology_builder.h"

#include <QSignalSpy>

#include <gtest/gtest.h>

#include <queue>
#include <random>

using namespace waymark;

namespace {

// A floor with rooms, doors and clutter; a closed room in the top right corner nobody can reach.
std::shared_ptr<const OccupancyGrid> randomGrid(std::mt19937& rng, int w, int h, Pose2D origin,
                                                double res = 0.1) {
    auto grid = std::make_shared<OccupancyGrid>(w, h, res, origin, OccupancyGrid::Free);
    std::uniform_int_distribution<int> coin(0, 999);
    for (int row = 0; row < h; ++row)
        for (int col = 0; col < w; ++col) {
            const bool wall = (col % 23 == 0 && row % 17 > 9) || (row % 19 == 0 && col % 29 > 11);
            const bool closed = col >= w - 12 && row >= h - 12 && (col == w - 12 || row == h - 12);
            if (wall || closed || coin(rng) < 4)
                grid->set(col, row, OccupancyGrid::Occupied);
        }
    return grid;
}

Point2D randomFreePoint(std::mt19937& rng, const OccupancyGrid& grid) {
    std::uniform_int_distribution<int> col(0, grid.width() - 1), row(0, grid.height() - 1);
    for (;;) {
        const int c = col(rng), r = row(rng);
        if (grid.at(c, r) == OccupancyGrid::Free) {
            const Point2D centre = grid.cellCenter(c, r);
            return {centre.x + 0.02, centre.y - 0.03}; // not exactly on a cell centre
        }
    }
}

// A point where a robot of the default radius fits (no snapping needed).
Point2D randomStandingPoint(std::mt19937& rng, const OccupancyGrid& grid) {
    const TraversabilityMask mask(grid, TraversalRules{});
    for (;;) {
        const Point2D p = randomFreePoint(rng, grid);
        const auto cell = grid.cellAt(p);
        if (mask.at(cell->col, cell->row) == TraversabilityMask::Free)
            return p;
    }
}

Project randomProject(std::mt19937& rng, int maps, int poisPerMap) {
    Project p;
    p.floors = {Floor{QStringLiteral("f"), QStringLiteral("Floor"), 0, 0, std::nullopt}};
    for (int m = 0; m < maps; ++m) {
        LocalMap map;
        map.id = QStringLiteral("m%1").arg(m);
        map.name = QStringLiteral("Map %1").arg(m);
        map.floorId = QStringLiteral("f");
        map.sourcePath = map.id + QStringLiteral(".yaml");
        map.grid = randomGrid(rng, 70 + 10 * m, 60, {-2.0 * m, 1.0, 0.1 * m});
        p.maps.push_back(map);
        for (int k = 0; k < poisPerMap; ++k) {
            Poi poi;
            poi.id = QStringLiteral("p%1-%2").arg(m).arg(k);
            poi.name = QStringLiteral("POI %1-%2").arg(m).arg(k);
            poi.mapId = map.id;
            const Point2D at = randomStandingPoint(rng, *map.grid);
            poi.pose = {at.x, at.y, 0.0};
            p.pois.push_back(poi);
        }
        Poi locked; // in the closed room
        locked.id = QStringLiteral("locked%1").arg(m);
        locked.name = QStringLiteral("Locked room %1").arg(m);
        locked.mapId = map.id;
        const TraversabilityMask mask(*map.grid, TraversalRules{});
        for (int c = map.grid->width() - 2; c > map.grid->width() - 11 && locked.pose.x == 0; --c)
            for (int r = map.grid->height() - 2; r > map.grid->height() - 11 && locked.pose.x == 0; --r)
                if (mask.at(c, r) == TraversabilityMask::Free) {
                    const Point2D at = map.grid->cellCenter(c, r);
                    locked.pose = {at.x, at.y, 0.0};
                }
        p.pois.push_back(locked);
    }
    for (int m = 0; m + 1 < maps; ++m) {
        SwitchingNode s;
        s.id = QStringLiteral("s%1").arg(m);
        s.tagId = m + 1;
        for (const int k : {m, m + 1}) {
            const Point2D at = randomStandingPoint(rng, *p.maps[std::size_t(k)].grid);
            s.placements.insert(p.maps[std::size_t(k)].id, {at.x, at.y, 0.0});
        }
        p.switchingNodes.push_back(s);
    }
    return p;
}

std::optional<std::uint64_t> referenceCost(const TraversabilityMask& mask, CellIndex from, CellIndex to) {
    const int w = mask.width();
    const auto free = [&](int c, int r) {
        return mask.contains(c, r) && mask.at(c, r) == TraversabilityMask::Free;
    };
    std::vector<std::uint64_t> dist(std::size_t(w) * std::size_t(mask.height()), UINT64_MAX);
    using Item = std::pair<std::uint64_t, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    dist[std::size_t(from.row * w + from.col)] = 0;
    open.push({0, from.row * w + from.col});
    while (!open.empty()) {
        const auto [d, i] = open.top();
        open.pop();
        if (d != dist[std::size_t(i)])
            continue;
        if (i == to.row * w + to.col)
            return d;
        const int c = i % w, r = i / w;
        for (int dr = -1; dr <= 1; ++dr)
            for (int dc = -1; dc <= 1; ++dc) {
                const bool diagonal = dc != 0 && dr != 0;
                if ((dc == 0 && dr == 0) || !free(c + dc, r + dr) ||
                    (diagonal && (!free(c + dc, r) || !free(c, r + dr))))
                    continue;
                const int j = (r + dr) * w + c + dc;
                if (d + (diagonal ? 577 : 408) < dist[std::size_t(j)]) {
                    dist[std::size_t(j)] = d + (diagonal ? 577 : 408);
                    open.push({dist[std::size_t(j)], j});
                }
            }
    }
    return std::nullopt;
}

double polylineLength(const std::vector<Point2D>& path) {
    double length = 0;
    for (std::size_t i = 0; i + 1 < path.size(); ++i)
        length += distance(path[i], path[i + 1]);
    return length;
}

// Equal as a graph: the same nodes, maps, problems and edges with the very same lengths. Where several
// grid paths are equally short, a path searched from the other end may take another of them: paths are
// compared by their ends and length only.
bool sameTopology(const Topology& x, const Topology& y) {
    if (!(x.nodes == y.nodes && x.maps == y.maps && x.problems == y.problems &&
          x.edges.size() == y.edges.size()))
        return false;
    for (std::size_t i = 0; i < x.edges.size(); ++i) {
        TopologyEdge a = x.edges[i], b = y.edges[i];
        if (a.path && b.path &&
            (a.path->front() != b.path->front() || a.path->back() != b.path->back() ||
             std::abs(polylineLength(*a.path) - polylineLength(*b.path)) > 1e-9 * (1 + a.lengthM)))
            return false;
        if (!a.path != !b.path)
            return false;
        a.path = b.path = nullptr;
        if (!(a == b))
            return false;
    }
    return true;
}

} // namespace

// Every pair of nodes of each map: an edge exactly as long as an independent Dijkstra says (plus the
// ends' offsets from their cell centres), or no edge where there is no path. Returns {edges, missing}.
std::pair<int, int> checkLocalEdges(const Project& project, const Topology& t, const TraversalRules& rules) {
    int edges = 0, missing = 0;
    for (const LocalMap& map : project.maps) {
        const TraversabilityMask mask(*map.grid, rules);
        const TopologyMap& tm = t.maps[std::size_t(t.findMap(map.id))];
        for (std::size_t i = 0; i < tm.nodes.size(); ++i)
            for (std::size_t j = i + 1; j < tm.nodes.size(); ++j) {
                const TopologyNode& a = t.nodes[std::size_t(tm.nodes[i])];
                const TopologyNode& b = t.nodes[std::size_t(tm.nodes[j])];
                const auto ca = map.grid->cellAt(a.position), cb = map.grid->cellAt(b.position);
                const bool bothFree = mask.at(ca->col, ca->row) == TraversabilityMask::Free &&
                                      mask.at(cb->col, cb->row) == TraversabilityMask::Free;
                const TopologyEdge* edge = nullptr;
                for (const int e : t.incidentEdges()[std::size_t(tm.nodes[i])])
                    if (t.edges[std::size_t(e)].kind == TopologyEdge::Kind::Local &&
                        (t.edges[std::size_t(e)].a == tm.nodes[j] ||
                         t.edges[std::size_t(e)].b == tm.nodes[j]))
                        edge = &t.edges[std::size_t(e)];
                EXPECT_TRUE(bothFree); // the project puts every node where the robot fits
                const auto expected = referenceCost(mask, *ca, *cb);
                EXPECT_EQ(edge != nullptr, expected.has_value())
                    << a.id.toStdString() << " " << b.id.toStdString();
                if (!bothFree || (edge != nullptr) != expected.has_value())
                    continue;
                if (!edge) {
                    ++missing;
                    continue;
                }
                ++edges;
                const double offsets = distance(a.position, map.grid->cellCenter(ca->col, ca->row)) +
                                       distance(b.position, map.grid->cellCenter(cb->col, cb->row));
                EXPECT_NEAR(edge->lengthM, double(*expected) / 408 * map.grid->resolution() + offsets, 1e-9);
            }
    }
    for (const TopologyEdge& e : t.edges) {
        if (e.kind != TopologyEdge::Kind::Local)
            continue;
        // The path runs from node a to node b, and its polyline is as long as the edge says.
        EXPECT_TRUE(e.path);
        if (!e.path)
            continue;
        EXPECT_EQ(e.path->front(), t.nodes[std::size_t(e.a)].position);
        EXPECT_EQ(e.path->back(), t.nodes[std::size_t(e.b)].position);
        EXPECT_NEAR(polylineLength(*e.path), e.lengthM, 1e-5 * e.lengthM + 1e-9);
    }
    return {edges, missing};
}

TEST(TopologyBuilder, LocalEdgesAreTheGridPathLengthsBetweenEveryPairOfNodes) {
    std::mt19937 rng(11);
    const Project project = randomProject(rng, 3, 7);
    TopologyBuilder builder;
    const Topology t = builder.build(project);
    EXPECT_EQ(t.nodes.size(), 3u * (7 + 1) + 4);
    const auto [edges, missing] = checkLocalEdges(project, t, builder.rules());
    EXPECT_GT(edges, 30);
    EXPECT_GT(missing, 5); // the locked rooms
    // Every unreachable group is reported, naming the map.
    EXPECT_FALSE(t.problems.empty());
    for (const Problem& p : t.problems)
        EXPECT_TRUE(p.message.contains(QStringLiteral("no grid path on map")) ||
                    p.message.contains(QStringLiteral("obstacle")))
            << p.message.toStdString();
    EXPECT_EQ(t.countEdges(TopologyEdge::Kind::Link), 2u);
}

TEST(TopologyBuilder, ManyNodesOnOneMapAreJoinedByOneDijkstraEach) {
    // 70 POIs: beyond the jump point search limit, the first sources use one-to-many Dijkstra.
    std::mt19937 rng(12);
    const Project project = randomProject(rng, 1, 70);
    TopologyBuilder builder;
    const Topology t = builder.build(project);
    EXPECT_EQ(builder.lastStats().pathsComputed, 71 * 70 / 2);
    EXPECT_LT(builder.lastStats().searches, 71 * 70 / 2);
    const auto [edges, missing] = checkLocalEdges(project, t, builder.rules());
    EXPECT_EQ(edges + missing, 71 * 70 / 2);
    EXPECT_GE(missing, 70); // the locked room
}

TEST(TopologyBuilder, ReachabilityOnlyReportsWhatThePathSearchReports) {
    // Issue 15, fault 6: `validate` groups nodes by free region instead of searching every pair. The
    // oracle is the pair-by-pair search: the same nodes, the same problems in the same order, for rooms
    // nobody reaches, nodes against walls and on obstacles, over several random floors.
    for (const unsigned seed : {21u, 22u, 23u, 24u}) {
        std::mt19937 rng(seed);
        Project project = randomProject(rng, 3, 12);
        for (const LocalMap& map : std::vector<LocalMap>(project.maps))
            for (int k = 0; k < 8; ++k) { // anywhere free: some snap, some stand too close to a wall
                Poi poi;
                poi.id = QStringLiteral("loose-%1-%2").arg(map.id).arg(k);
                poi.name = poi.id;
                poi.mapId = map.id;
                const Point2D at = randomFreePoint(rng, *map.grid);
                poi.pose = {at.x, at.y, 0.0};
                project.pois.push_back(poi);
            }
        project.pois[1].pose = {-50.0, -50.0, 0.0}; // outside its map
        TopologyBuilder searched;
        TopologyBuilder reachability(TraversalRules{}, TopologyBuilder::LocalPaths::ReachabilityOnly);
        const Topology full = searched.build(project);
        const Topology quick = reachability.build(project);
        EXPECT_EQ(quick.problems, full.problems) << "seed " << seed;
        EXPECT_GT(full.problems.size(), 3u) << "seed " << seed;
        EXPECT_EQ(quick.nodes.size(), full.nodes.size());
        EXPECT_EQ(quick.countEdges(TopologyEdge::Kind::Local), 0u);
        EXPECT_EQ(quick.countEdges(TopologyEdge::Kind::Link), full.countEdges(TopologyEdge::Kind::Link));
        EXPECT_EQ(reachability.lastStats().searches, 0);
        EXPECT_EQ(reachability.lastStats().pathsComputed, 0);
    }
}

TEST(TopologyBuilder, NodesNextToAWallSnapToTheNearestCellWhereTheRobotFits) {
    auto grid = std::make_shared<OccupancyGrid>(60, 40, 0.1, Pose2D{}, OccupancyGrid::Free);
    for (int row = 0; row < 40; ++row)
        for (int col = 28; col < 32; ++col)
            grid->set(col, row, OccupancyGrid::Occupied); // a wall across the map, 0.4 m thick
    Project p;
    p.maps = {LocalMap{QStringLiteral("m"), QStringLiteral("M"), {}, QStringLiteral("m.yaml"), grid, {}}};
    const auto poi = [&](const char* id, double x, double y) {
        Poi q;
        q.id = QString::fromLatin1(id);
        q.name = q.id;
        q.mapId = QStringLiteral("m");
        q.pose = {x, y, 0};
        p.pois.push_back(q);
    };
    poi("against-wall", 2.75, 2.0); // 0.05 m from the wall: inflated
    poi("in-wall", 2.85, 2.0);      // in its first column of cells
    poi("far", 0.5, 2.0);
    poi("other-side", 5.0, 2.0);
    const Topology t = TopologyBuilder().build(p);
    const auto length = [&](const char* a, const char* b) -> std::optional<double> {
        const int na = t.findNode(QString::fromLatin1(a), {}), nb = t.findNode(QString::fromLatin1(b), {});
        for (const int e : t.incidentEdges()[std::size_t(na)])
            if (t.edges[std::size_t(e)].a == nb || t.edges[std::size_t(e)].b == nb)
                return t.edges[std::size_t(e)].lengthM;
        return std::nullopt;
    };
    ASSERT_TRUE(length("against-wall", "far"));
    EXPECT_NEAR(*length("against-wall", "far"), 2.25, 0.15);
    // A node inside the wall snaps to the near side, never through the wall.
    ASSERT_TRUE(length("in-wall", "far"));
    EXPECT_FALSE(length("in-wall", "other-side"));
    EXPECT_FALSE(length("far", "other-side"));
    bool reported = false;
    for (const Problem& problem : t.problems)
        reported = reported || (problem.id == QStringLiteral("other-side") &&
                                problem.message.contains(QStringLiteral("no grid path on map “M”")));
    EXPECT_TRUE(reported);

    TraversalRules wide;
    wide.robotRadiusM = 3.0; // nothing fits anywhere near the wall
    const Topology none = TopologyBuilder(wide).build(p);
    int obstacleProblems = 0;
    for (const Problem& problem : none.problems)
        obstacleProblems += problem.message.contains(QStringLiteral("robot radius (3.00 m)")) ||
                            problem.message.contains(QStringLiteral("radius 3.00 m fits"));
    EXPECT_GE(obstacleProblems, 2);
}

TEST(TopologyBuilder, MapsWithoutGridsAndUnjoinedMapsAreReported) {
    std::mt19937 rng(3);
    Project p = randomProject(rng, 3, 2);
    p.maps[1].grid.reset();
    p.switchingNodes.pop_back(); // m2 is joined to nothing now
    const Topology t = TopologyBuilder().build(p);
    bool noGrid = false, unjoined = false;
    for (const Problem& problem : t.problems) {
        noGrid = noGrid ||
                 (problem.id == QStringLiteral("m1") && problem.message.contains(QStringLiteral("no grid")));
        unjoined = unjoined || (problem.id == QStringLiteral("m2") &&
                                problem.message.contains(QStringLiteral("not connected to the rest")));
    }
    EXPECT_TRUE(noGrid);
    EXPECT_TRUE(unjoined);
}

TEST(TopologyBuilder, AnEditRecomputesOnlyThePathsItCanChange) {
    std::mt19937 rng(8);
    Document doc(randomProject(rng, 3, 8), QString());
    LiveTopology live(&doc);
    live.topology();
    EXPECT_EQ(live.lastStats().masksComputed, 3);
    EXPECT_EQ(live.lastStats().pathsComputed, 9 * 10 / 2 + 10 * 11 / 2 + 9 * 10 / 2);

    // Moving one POI: only its paths to its partners on its map are searched; every other one is reused.
    const Poi moved = doc.project().pois[3];
    const Point2D to = randomFreePoint(rng, *doc.project().maps[0].grid);
    ASSERT_TRUE(doc.setProperty(ObjectKind::Poi, moved.id, Property::Pose,
                                QVariant::fromValue(Pose2D{to.x, to.y, 0})));
    live.topology();
    EXPECT_EQ(live.lastStats().pathsComputed, 9); // 8 other POIs and 1 switching node share map m0
    EXPECT_LE(live.lastStats().searches, 9);
    EXPECT_GE(live.lastStats().searches, 1);
    EXPECT_EQ(live.lastStats().masksComputed, 0);

    // Renaming or turning it: nothing to search.
    ASSERT_TRUE(doc.setProperty(ObjectKind::Poi, moved.id, Property::Name, QStringLiteral("Renamed")));
    live.topology();
    EXPECT_EQ(live.lastStats().searches, 0);
    EXPECT_EQ(live.topology().nodes[std::size_t(live.topology().findNode(moved.id, {}))].name,
              QStringLiteral("Renamed"));
    ASSERT_TRUE(doc.setProperty(ObjectKind::Poi, moved.id, Property::Pose,
                                QVariant::fromValue(Pose2D{to.x, to.y, 1.0})));
    live.topology();
    EXPECT_EQ(live.lastStats().searches, 0);

    // A new annotated map: only its own paths are searched.
    LocalMap extra;
    extra.id = QStringLiteral("extra");
    extra.name = QStringLiteral("Extra");
    extra.sourcePath = QStringLiteral("extra.yaml");
    extra.grid = randomGrid(rng, 50, 50, {});
    doc.addMap(extra);
    for (int k = 0; k < 4; ++k) {
        Poi poi;
        poi.id = QStringLiteral("x%1").arg(k);
        poi.name = poi.id;
        poi.mapId = extra.id;
        const Point2D at = randomFreePoint(rng, *extra.grid);
        poi.pose = {at.x, at.y, 0};
        doc.addPoi(poi);
    }
    live.topology();
    EXPECT_EQ(live.lastStats().masksComputed, 1);
    EXPECT_EQ(live.lastStats().pathsComputed, 6); // 4 nodes: 6 pairs
    EXPECT_LE(live.lastStats().searches, 6);
}

TEST(LiveTopology, IncrementalRegenerationEqualsAFullRebuild) {
    std::mt19937 rng(77);
    Document doc(randomProject(rng, 4, 5), QString());
    LiveTopology live(&doc);
    QSignalSpy changed(&live, &LiveTopology::topologyChanged);
    std::uniform_int_distribution<int> pick(0, 1 << 20);
    int checks = 0;
    for (int step = 0; step < 120; ++step) {
        const Project& p = doc.project();
        const int what = pick(rng) % 9;
        const auto anyPoi = [&]() -> const Poi* {
            return p.pois.empty() ? nullptr : &p.pois[std::size_t(pick(rng)) % p.pois.size()];
        };
        const auto anyMap = [&]() -> const LocalMap& {
            return p.maps[std::size_t(pick(rng)) % p.maps.size()];
        };
        switch (what) {
        case 0: // move a POI
            if (const Poi* poi = anyPoi()) {
                const LocalMap* map = p.find<LocalMap>(poi->mapId);
                const Point2D at = randomFreePoint(rng, *map->grid);
                doc.setProperty(ObjectKind::Poi, poi->id, Property::Pose,
                                QVariant::fromValue(Pose2D{at.x, at.y, 0.2}));
            }
            break;
        case 1: { // add a POI
            const LocalMap& map = anyMap();
            Poi poi;
            poi.id = doc.newId(ObjectKind::Poi);
            poi.name = poi.id;
            poi.mapId = map.id;
            const Point2D at = randomFreePoint(rng, *map.grid);
            poi.pose = {at.x, at.y, 0};
            doc.addPoi(poi);
            break;
        }
        case 2: // remove a POI
            if (const Poi* poi = anyPoi())
                doc.remove(ObjectKind::Poi, poi->id);
            break;
        case 3: // move it to another map
            if (const Poi* poi = anyPoi()) {
                const LocalMap& map = anyMap();
                const QString id = poi->id;
                doc.undoStack()->beginMacro(QStringLiteral("Move to another map"));
                doc.setProperty(ObjectKind::Poi, id, Property::MapId, map.id);
                const Point2D at = randomFreePoint(rng, *map.grid);
                doc.setProperty(ObjectKind::Poi, id, Property::Pose,
                                QVariant::fromValue(Pose2D{at.x, at.y, 0}));
                doc.undoStack()->endMacro();
            }
            break;
        case 4: // place, move or remove a switching node on a map
            if (!p.switchingNodes.empty()) {
                const SwitchingNode s = p.switchingNodes[std::size_t(pick(rng)) % p.switchingNodes.size()];
                const LocalMap& map = anyMap();
                const QString mapId = map.id;
                if (s.placements.contains(mapId) && pick(rng) % 2) {
                    doc.setPlacement(s.id, mapId, std::nullopt);
                } else {
                    const Point2D at = randomFreePoint(rng, *map.grid);
                    doc.setPlacement(s.id, mapId, Pose2D{at.x, at.y, 0});
                }
            }
            break;
        case 5: // rename something
            if (const Poi* poi = anyPoi())
                doc.setProperty(ObjectKind::Poi, poi->id, Property::Name,
                                QStringLiteral("name %1").arg(step));
            break;
        case 6:
            doc.undoStack()->undo();
            break;
        case 7:
            doc.undoStack()->redo();
            break;
        case 8: // remove a map (with its POIs and placements) or add one
            if (p.maps.size() > 2 && pick(rng) % 2) {
                const QString id = anyMap().id;
                doc.remove(ObjectKind::Map, id);
            } else {
                LocalMap map;
                map.id = doc.newId(ObjectKind::Map);
                map.name = map.id;
                map.sourcePath = map.id + QStringLiteral(".yaml");
                map.grid = randomGrid(rng, 40, 40, {1, 1, 0});
                doc.addMap(map);
            }
            break;
        }
        // Several edits in one event-loop turn, now and then, as the editor makes them.
        if (pick(rng) % 3 == 0)
            continue;
        const Topology& incremental = live.topology();
        const Topology full = TopologyBuilder().build(doc.project());
        ASSERT_TRUE(sameTopology(incremental, full)) << "after step " << step << " (edit " << what << ")";
        ++checks;
    }
    EXPECT_GT(checks, 60);
    EXPECT_GT(changed.count(), 30);
}

TEST(LiveTopology, RebuildsOnceTheEventLoopRunsAndSaysSo) {
    std::mt19937 rng(4);
    Document doc(randomProject(rng, 2, 3), QString());
    LiveTopology live(&doc);
    QSignalSpy changed(&live, &LiveTopology::topologyChanged);
    EXPECT_TRUE(live.isPending());
    ASSERT_TRUE(changed.wait(5000));
    EXPECT_FALSE(live.isPending());
    EXPECT_EQ(live.topology().nodes.size(), 2u * (3 + 1) + 2);
    // An edit that changes nothing the topology holds (a POI's phone number) is applied without a signal.
    doc.setProperty(ObjectKind::Poi, doc.project().pois[0].id, Property::Phone, QStringLiteral("+45 1234"));
    EXPECT_TRUE(live.isPending());
    live.topology();
    EXPECT_EQ(changed.count(), 1);
    doc.remove(ObjectKind::Poi, doc.project().pois[0].id);
    ASSERT_TRUE(changed.wait(5000));
    EXPECT_EQ(live.topology().nodes.size(), 2u * (3 + 1) + 1);
}
