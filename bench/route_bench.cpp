// Issue #4 (a): a route query on a synthetic campus of 2,000 local maps and 100,000 nodes; goal < 5 ms
// median. The campus: 10 buildings of 5 storeys, each storey 40 local maps of 25 m x 20 m (SLAM frames
// turned at random), neighbouring maps joined by a switching node on their common edge, two elevators
// per building, bridges between the buildings' ground floors; every map has 50 nodes (its switching
// node placements, the rest POIs) joined pairwise, 1,225 local edges per map. Edge lengths are the
// straight-line distance times a detour factor of the map (1.0-1.4). Every tenth map has a schedule.
#include "model/router.h"

#include <QCoreApplication>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <random>

using namespace waymark;

namespace {

constexpr int kBuildings = 10, kFloors = 5, kColumns = 8, kRows = 5, kNodesPerMap = 50;
constexpr double kMapW = 25.0, kMapH = 20.0;

struct Campus {
    Topology topology;
    std::vector<EdgeCostSchedule> schedules;
    std::vector<QString> pois;
};

Campus buildCampus() {
    std::mt19937 rng(2011);
    std::uniform_real_distribution<double> unit(0, 1);
    Campus c;
    Topology& t = c.topology;
    c.schedules = {
        EdgeCostSchedule{QStringLiteral("busy"), {}, {ScheduleWindow{0x1f, 8 * 60, 10 * 60, 2.5}}}};

    struct MapGeometry {
        Pose2D frame; // in the floor frame, which all buildings of a level share
        Point2D origin;
        double detour;
        std::vector<Point2D> points; // node positions, floor frame
    };
    std::vector<MapGeometry> geometry;
    const auto mapIndex = [](int b, int f, int col, int row) {
        return ((b * kFloors + f) * kRows + row) * kColumns + col;
    };
    for (int b = 0; b < kBuildings; ++b)
        for (int f = 0; f < kFloors; ++f)
            for (int row = 0; row < kRows; ++row)
                for (int col = 0; col < kColumns; ++col) {
                    TopologyMap m;
                    m.id = QStringLiteral("b%1-f%2-%3-%4").arg(b).arg(f).arg(col).arg(row);
                    m.floorId = QStringLiteral("level-%1").arg(f);
                    m.hasGrid = true;
                    if (mapIndex(b, f, col, row) % 10 == 3)
                        m.scheduleId = QStringLiteral("busy");
                    t.maps.push_back(m);
                    const Point2D origin{(b % 5) * 230.0 + col * kMapW, (b / 5) * 130.0 + row * kMapH};
                    geometry.push_back(
                        {{origin.x + unit(rng) * kMapW, origin.y + unit(rng) * kMapH, unit(rng) * 6.28},
                         origin,
                         1.0 + 0.4 * unit(rng),
                         {}});
                }
    int nextSwitch = 0;
    const auto addNode = [&](int map, TopologyNode::Kind kind, const QString& id, const Point2D& p) {
        TopologyNode n{kind, id, id, map, transformPoint(inverse(geometry[std::size_t(map)].frame), p), p};
        t.maps[std::size_t(map)].nodes.push_back(int(t.nodes.size()));
        geometry[std::size_t(map)].points.push_back(p);
        t.nodes.push_back(std::move(n));
        if (kind == TopologyNode::Kind::Poi)
            c.pois.push_back(id);
        return int(t.nodes.size()) - 1;
    };
    const auto shared = [&](int m1, int m2, const Point2D& p) {
        const QString id = QStringLiteral("sn-%1").arg(++nextSwitch);
        TopologyEdge link;
        link.kind = TopologyEdge::Kind::Link;
        link.a = addNode(m1, TopologyNode::Kind::SwitchingNode, id, p);
        link.b = addNode(m2, TopologyNode::Kind::SwitchingNode, id, p);
        t.edges.push_back(link);
    };
    for (int b = 0; b < kBuildings; ++b)
        for (int f = 0; f < kFloors; ++f)
            for (int row = 0; row < kRows; ++row)
                for (int col = 0; col < kColumns; ++col) {
                    const int m = mapIndex(b, f, col, row);
                    const Point2D o = geometry[std::size_t(m)].origin;
                    if (col + 1 < kColumns)
                        shared(m, mapIndex(b, f, col + 1, row),
                               {o.x + kMapW, o.y + kMapH * (0.2 + 0.6 * unit(rng))});
                    if (row + 1 < kRows)
                        shared(m, mapIndex(b, f, col, row + 1),
                               {o.x + kMapW * (0.2 + 0.6 * unit(rng)), o.y + kMapH});
                }
    // Bridges between the ground floors of neighbouring buildings (two rows of five, 30 m apart).
    for (int b = 0; b < kBuildings; ++b) {
        if (b % 5 != 4) {
            const int from = mapIndex(b, 0, kColumns - 1, 2), to = mapIndex(b + 1, 0, 0, 2);
            const Point2D a = geometry[std::size_t(from)].origin, z = geometry[std::size_t(to)].origin;
            shared(from, to, {(a.x + kMapW + z.x) / 2, a.y + kMapH / 2});
        }
        if (b + 5 < kBuildings) {
            const int from = mapIndex(b, 0, 3, kRows - 1), to = mapIndex(b + 5, 0, 3, 0);
            const Point2D a = geometry[std::size_t(from)].origin, z = geometry[std::size_t(to)].origin;
            shared(from, to, {a.x + kMapW / 2, (a.y + kMapH + z.y) / 2});
        }
    }
    // Two elevators per building, one node per storey.
    for (int b = 0; b < kBuildings; ++b)
        for (const int col : {1, 6}) {
            std::vector<int> stops;
            const Point2D spot{geometry[std::size_t(mapIndex(b, 0, col, 2))].origin.x + 12,
                               geometry[std::size_t(mapIndex(b, 0, col, 2))].origin.y + 10};
            for (int f = 0; f < kFloors; ++f)
                stops.push_back(addNode(mapIndex(b, f, col, 2), TopologyNode::Kind::SwitchingNode,
                                        QStringLiteral("lift-%1-%2-%3").arg(b).arg(col).arg(f), spot));
            const int connector = int(t.connectors.size());
            t.connectors.push_back({QStringLiteral("lift-%1-%2").arg(b).arg(col), {}, {}, 45.0});
            for (std::size_t i = 0; i < stops.size(); ++i)
                for (std::size_t j = i + 1; j < stops.size(); ++j) {
                    TopologyEdge e;
                    e.kind = TopologyEdge::Kind::Connector;
                    e.a = stops[i];
                    e.b = stops[j];
                    e.connector = connector;
                    t.edges.push_back(e);
                }
        }
    // POIs up to 50 nodes a map, then every pair of nodes of a map.
    for (int m = 0; m < int(t.maps.size()); ++m) {
        const Point2D o = geometry[std::size_t(m)].origin;
        for (int k = int(t.maps[std::size_t(m)].nodes.size()); k < kNodesPerMap; ++k)
            addNode(m, TopologyNode::Kind::Poi, QStringLiteral("poi-%1-%2").arg(m).arg(k),
                    {o.x + 1 + unit(rng) * (kMapW - 2), o.y + 1 + unit(rng) * (kMapH - 2)});
        const auto& nodes = t.maps[std::size_t(m)].nodes;
        const auto& points = geometry[std::size_t(m)].points;
        for (std::size_t i = 0; i < nodes.size(); ++i)
            for (std::size_t j = i + 1; j < nodes.size(); ++j) {
                TopologyEdge e;
                e.kind = TopologyEdge::Kind::Local;
                e.a = nodes[i];
                e.b = nodes[j];
                e.map = m;
                e.lengthM = distance(points[i], points[j]) * geometry[std::size_t(m)].detour;
                t.edges.push_back(e);
            }
    }
    t.reindex();
    return c;
}

const Campus& campus() {
    static const Campus c = buildCampus();
    return c;
}

// The same campus without floor placements: the heuristic is 0 off the goal's map (plain Dijkstra there).
const Topology& unplacedCampus() {
    static const Topology t = [] {
        Topology copy = campus().topology;
        for (TopologyNode& n : copy.nodes)
            n.floorPosition.reset();
        copy.reindex();
        return copy;
    }();
    return t;
}

void routeQueries(benchmark::State& state, const Topology& topology) {
    const Campus& c = campus();
    const Router router(topology, c.schedules);
    std::mt19937 rng(7);
    std::vector<std::pair<QString, QString>> queries;
    for (int i = 0; i < 500; ++i)
        queries.emplace_back(c.pois[rng() % c.pois.size()], c.pois[rng() % c.pois.size()]);
    std::vector<double> ms;
    std::size_t q = 0, expansions = 0, found = 0;
    for (auto _ : state) {
        const auto& [from, to] = queries[q++ % queries.size()];
        const auto begin = std::chrono::steady_clock::now();
        const auto route = router.route(from, to, weekTime(1 + int(q % 7), int(q % 24), 0));
        ms.push_back(
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin).count());
        benchmark::DoNotOptimize(route);
        expansions += router.lastExpansions();
        found += route.ok();
    }
    std::sort(ms.begin(), ms.end());
    state.counters["median_ms"] = ms[ms.size() / 2];
    state.counters["p90_ms"] = ms[ms.size() * 9 / 10];
    state.counters["max_ms"] = ms.back();
    state.counters["expanded_per_query"] = double(expansions) / double(ms.size());
    state.counters["routes_found_pct"] = 100.0 * double(found) / double(ms.size());
    state.counters["maps"] = double(topology.maps.size());
    state.counters["nodes"] = double(topology.nodes.size());
    state.counters["edges"] = double(topology.edges.size());
}

void BM_RouteQuery_Campus(benchmark::State& state) {
    routeQueries(state, campus().topology);
}

void BM_RouteQuery_Campus_NoFloorPlacements(benchmark::State& state) {
    routeQueries(state, unplacedCampus());
}

void BM_RouterConstruction_Campus(benchmark::State& state) {
    const Campus& c = campus();
    for (auto _ : state) {
        const Router router(c.topology, c.schedules);
        benchmark::DoNotOptimize(&router);
    }
}

} // namespace

BENCHMARK(BM_RouteQuery_Campus)->Unit(benchmark::kMillisecond)->Iterations(500);
BENCHMARK(BM_RouteQuery_Campus_NoFloorPlacements)->Unit(benchmark::kMillisecond)->Iterations(500);
BENCHMARK(BM_RouterConstruction_Campus)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
