// Issue #4 (c): regenerating the topology after moving one POI on a map with 50 nodes; goal < 50 ms. The
// map is nav2's warehouse sample (1006 x 1674 cells at 3 cm, 30 m x 50 m), the robot radius 0.3 m; 50
// POIs stand at fixed pseudo-random places a robot fits. Each iteration moves one POI through the
// document (one undoable edit, as the editor makes it) and asks the live topology for the result.
#include "io/ros_map.h"
#include "model/document.h"
#include "model/live_topology.h"

#include <QCoreApplication>

#include <benchmark/benchmark.h>

#include <random>

using namespace waymark;

namespace {

constexpr int kNodes = 50;

Project warehouseProject(std::vector<Pose2D>& spareSpots, int nodes = kNodes) {
    Project p;
    auto loaded = loadRosMap(QStringLiteral(WAYMARK_TEST_DATA_DIR "/maps/nav2/warehouse.yaml"));
    if (!loaded)
        return p;
    LocalMap map;
    map.id = QStringLiteral("warehouse");
    map.name = QStringLiteral("Warehouse");
    map.sourcePath = QStringLiteral("warehouse.yaml");
    map.grid = std::make_shared<const OccupancyGrid>(std::move(loaded.value().grid));
    const TraversabilityMask mask(*map.grid, TraversalRules{});
    std::mt19937 rng(50);
    std::uniform_int_distribution<int> col(0, map.grid->width() - 1), row(0, map.grid->height() - 1);
    std::vector<Pose2D> spots;
    while (spots.size() < std::size_t(nodes) + 2) {
        const int c = col(rng), r = row(rng);
        if (mask.at(c, r) == TraversabilityMask::Free) {
            const Point2D at = map.grid->cellCenter(c, r);
            spots.push_back({at.x, at.y, 0.0});
        }
    }
    for (int k = 0; k < nodes; ++k) {
        Poi poi;
        poi.id = QStringLiteral("poi-%1").arg(k + 1);
        poi.name = QStringLiteral("Bay %1").arg(k + 1);
        poi.mapId = map.id;
        poi.pose = spots[std::size_t(k)];
        p.pois.push_back(poi);
    }
    spareSpots.assign(spots.begin() + nodes, spots.end());
    p.maps.push_back(std::move(map));
    return p;
}

void BM_MoveOnePoi_50Nodes_Warehouse(benchmark::State& state) {
    std::vector<Pose2D> spots;
    Document doc(warehouseProject(spots), QString());
    if (doc.project().maps.empty()) {
        state.SkipWithError("cannot load the warehouse map");
        return;
    }
    LiveTopology live(&doc);
    live.topology(); // the full build, not timed
    const std::size_t localEdges = live.topology().countEdges(TopologyEdge::Kind::Local);
    std::size_t searches = 0, paths = 0, expanded = 0, iterations = 0;
    for (auto _ : state) {
        doc.setProperty(ObjectKind::Poi, QStringLiteral("poi-7"), Property::Pose,
                        QVariant::fromValue(spots[iterations++ % spots.size()]));
        benchmark::DoNotOptimize(live.topology().edges.data());
        searches += std::size_t(live.lastStats().searches);
        paths += std::size_t(live.lastStats().pathsComputed);
        expanded += live.lastStats().cellsExpanded;
    }
    state.counters["searches_per_move"] = double(searches) / double(iterations);
    state.counters["paths_per_move"] = double(paths) / double(iterations);
    state.counters["cells_expanded_per_move"] = double(expanded) / double(iterations);
    state.counters["local_edges"] = double(localEdges);
}

void BM_FullBuild_50Nodes_Warehouse(benchmark::State& state) {
    std::vector<Pose2D> spots;
    const Project project = warehouseProject(spots);
    for (auto _ : state) {
        TopologyBuilder builder;
        benchmark::DoNotOptimize(builder.build(project).edges.size());
        state.counters["searches"] = builder.lastStats().searches;
    }
}

// Issue 15, fault 6: what `validate` asks of the topology (its problems) with many POIs on one map, by
// grid paths between every pair (the editor's topology) and by free regions (what validate now uses).
void BM_ValidateProblems_Warehouse(benchmark::State& state) {
    std::vector<Pose2D> spots;
    const Project project = warehouseProject(spots, int(state.range(0)));
    const auto mode = state.range(1) ? TopologyBuilder::LocalPaths::ReachabilityOnly
                                     : TopologyBuilder::LocalPaths::Searched;
    for (auto _ : state) {
        TopologyBuilder builder(TraversalRules{}, mode);
        benchmark::DoNotOptimize(builder.build(project).problems.size());
        state.counters["searches"] = builder.lastStats().searches;
    }
    state.SetLabel(state.range(1) ? "free regions" : "pair paths");
}

} // namespace

BENCHMARK(BM_ValidateProblems_Warehouse)
    ->ArgNames({"pois", "regions"})
    ->Args({500, 0})
    ->Args({1000, 0})
    ->Args({1000, 1})
    ->Args({5000, 1})
    ->Args({20000, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK(BM_MoveOnePoi_50Nodes_Warehouse)->Unit(benchmark::kMillisecond)->MinTime(3);
BENCHMARK(BM_FullBuild_50Nodes_Warehouse)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
