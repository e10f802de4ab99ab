// Issue #4 (b): grid A* across a 4000 x 4000 map, goal < 100 ms, against boost::astar_search on the same
// grid graph (the same cells, 8 neighbours without corner cutting, the same 408 / 577 step costs and the
// same octile heuristic) in the same run. The map is a 200 m x 200 m floor at 5 cm: a corridor grid every
// 40 m, rooms with doors off the corridors, furniture, laser speckle; the robot radius is 0.3 m. The path
// runs from a room in the south-west corner to one in the north-east corner.
#include "model/grid_planner.h"

#include <boost/graph/astar_search.hpp>
#include <boost/graph/graph_traits.hpp>
#include <boost/iterator/counting_iterator.hpp>
#include <boost/property_map/function_property_map.hpp>
#include <boost/property_map/property_map.hpp>

#include <QCoreApplication>

#include <benchmark/benchmark.h>

#include <random>

using namespace waymark;

namespace {

constexpr int kSize = 4000;

OccupancyGrid buildingFloor() {
    OccupancyGrid g(kSize, kSize, 0.05, {}, OccupancyGrid::Free);
    const auto fill = [&](int c0, int r0, int c1, int r1, std::int8_t v) {
        for (int r = std::max(0, r0); r < std::min(kSize, r1); ++r)
            for (int c = std::max(0, c0); c < std::min(kSize, c1); ++c)
                g.set(c, r, v);
    };
    // Blocks of rooms between corridors 3 m (60 cells) wide every 40 m (800 cells).
    std::mt19937 rng(60);
    std::uniform_int_distribution<int> pick(0, 1 << 20);
    for (int by = 0; by < kSize; by += 800)
        for (int bx = 0; bx < kSize; bx += 800) {
            const int x0 = bx + 60, y0 = by + 60, x1 = bx + 800, y1 = by + 800;
            // Rooms 5 m x 7 m in two rows facing the corridors; a closed core between them.
            fill(x0, y0, x1, y1, OccupancyGrid::Occupied);
            for (int rowSide = 0; rowSide < 2; ++rowSide)
                for (int rx = x0 + 3; rx + 100 <= x1; rx += 103) {
                    const int ry0 = rowSide == 0 ? y0 + 3 : y1 - 143, ry1 = ry0 + 140;
                    fill(rx, ry0, rx + 100, ry1, OccupancyGrid::Free);
                    const int door = rx + 10 + pick(rng) % 60; // 1.2 m door onto the corridor
                    if (rowSide == 0)
                        fill(door, y0, door + 24, ry0, OccupancyGrid::Free);
                    else
                        fill(door, ry1, door + 24, y1, OccupancyGrid::Free);
                    for (int k = 0; k < 3; ++k) { // furniture
                        const int fx = rx + 5 + pick(rng) % 70, fy = ry0 + 20 + pick(rng) % 90;
                        fill(fx, fy, fx + 20, fy + 12, OccupancyGrid::Occupied);
                    }
                }
            fill(x0 + 3, y0 + 150, x1 - 3, y1 - 150, OccupancyGrid::Unknown); // the unseen core
        }
    for (int i = 0; i < kSize * kSize / 20000; ++i) // laser speckle
        g.set(pick(rng) % kSize, pick(rng) % kSize, OccupancyGrid::Occupied);
    return g;
}

struct Setup {
    TraversabilityMask mask;
    CellIndex from, to;
};

CellIndex freeCellNear(const TraversabilityMask& mask, int col, int row) {
    for (int r = 0; r < 400; ++r)
        for (int dc = -r; dc <= r; ++dc)
            for (const int dr : {-r, r})
                if (mask.contains(col + dc, row + dr) &&
                    mask.at(col + dc, row + dr) == TraversabilityMask::Free)
                    return {col + dc, row + dr};
    return {col, row};
}

const Setup& setup() {
    static const Setup s = [] {
        const OccupancyGrid grid = buildingFloor();
        TraversabilityMask mask(grid, TraversalRules{0.3, false, 65});
        // Inside the first room of the south-west block and the last south-facing room of the north-east
        // block (the north-facing rooms of the top blocks open onto the map's edge: nobody mapped there).
        const CellIndex from = freeCellNear(mask, 60 + 3 + 50, 60 + 3 + 70);
        const CellIndex to = freeCellNear(mask, kSize - 800 + 700, kSize - 800 + 60 + 3 + 70);
        return Setup{std::move(mask), from, to};
    }();
    return s;
}

// --- The same grid as a Boost.Graph implicit graph -----------------------------------------------

struct GridGraph {
    const TraversabilityMask* mask;
};

struct GridEdge {
    std::uint32_t source = 0;
    int direction = 0;
    friend bool operator==(const GridEdge& a, const GridEdge& b) {
        return a.source == b.source && a.direction == b.direction;
    }
};

constexpr int kDx[8] = {1, 0, -1, 0, 1, -1, -1, 1};
constexpr int kDy[8] = {0, 1, 0, -1, 1, 1, -1, -1};

std::uint32_t neighbour(const GridGraph& g, std::uint32_t v, int d) {
    return std::uint32_t(std::int64_t(v) + kDx[d] + std::int64_t(kDy[d]) * g.mask->stride());
}

bool passable(const GridGraph& g, std::uint32_t v, int d) {
    const std::uint8_t* cells = g.mask->cells();
    const auto free = [&](std::int64_t i) { return cells[i] == TraversabilityMask::Free; };
    if (!free(neighbour(g, v, d)))
        return false;
    return d < 4 || (free(std::int64_t(v) + kDx[d]) &&
                     free(std::int64_t(v) + std::int64_t(kDy[d]) * g.mask->stride()));
}

class OutEdgeIterator {
public:
    using iterator_category = std::forward_iterator_tag;
    using value_type = GridEdge;
    using difference_type = std::ptrdiff_t;
    using pointer = const GridEdge*;
    using reference = GridEdge;

    OutEdgeIterator() = default;
    OutEdgeIterator(const GridGraph* g, std::uint32_t v, int d)
        : m_g(g)
        , m_v(v)
        , m_d(d) {
        skip();
    }
    GridEdge operator*() const { return {m_v, m_d}; }
    OutEdgeIterator& operator++() {
        ++m_d;
        skip();
        return *this;
    }
    OutEdgeIterator operator++(int) {
        OutEdgeIterator copy = *this;
        ++*this;
        return copy;
    }
    friend bool operator==(const OutEdgeIterator& a, const OutEdgeIterator& b) {
        return a.m_d == b.m_d && a.m_v == b.m_v;
    }
    friend bool operator!=(const OutEdgeIterator& a, const OutEdgeIterator& b) { return !(a == b); }

private:
    void skip() {
        while (m_d < 8 && !passable(*m_g, m_v, m_d))
            ++m_d;
    }
    const GridGraph* m_g = nullptr;
    std::uint32_t m_v = 0;
    int m_d = 8;
};

} // namespace

namespace boost {
template <> struct graph_traits<GridGraph> {
    using vertex_descriptor = std::uint32_t;
    using edge_descriptor = GridEdge;
    using directed_category = directed_tag;
    using edge_parallel_category = disallow_parallel_edge_tag;
    struct traversal_category : incidence_graph_tag, vertex_list_graph_tag {};
    using out_edge_iterator = OutEdgeIterator;
    using degree_size_type = std::size_t;
    using vertex_iterator = boost::counting_iterator<std::uint32_t>;
    using vertices_size_type = std::size_t;
    using edges_size_type = std::size_t;
    using in_edge_iterator = void;
    using edge_iterator = void;
    using adjacency_iterator = void;
    static vertex_descriptor null_vertex() { return std::numeric_limits<std::uint32_t>::max(); }
};
} // namespace boost

namespace {

std::pair<OutEdgeIterator, OutEdgeIterator> out_edges(std::uint32_t v, const GridGraph& g) {
    return {OutEdgeIterator(&g, v, 0), OutEdgeIterator(&g, v, 8)};
}
std::size_t out_degree(std::uint32_t v, const GridGraph& g) {
    const auto [b, e] = out_edges(v, g);
    return std::size_t(std::distance(b, e));
}
std::uint32_t source(const GridEdge& e, const GridGraph&) {
    return e.source;
}
std::uint32_t target(const GridEdge& e, const GridGraph& g) {
    return neighbour(g, e.source, e.direction);
}
std::pair<boost::counting_iterator<std::uint32_t>, boost::counting_iterator<std::uint32_t>>
vertices(const GridGraph& g) {
    return {boost::counting_iterator<std::uint32_t>(0),
            boost::counting_iterator<std::uint32_t>(std::uint32_t(g.mask->paddedSize()))};
}

struct FoundGoal {};

class GoalVisitor : public boost::default_astar_visitor {
public:
    explicit GoalVisitor(std::uint32_t goal)
        : m_goal(goal) {}
    void examine_vertex(std::uint32_t v, const GridGraph&) const {
        if (v == m_goal)
            throw FoundGoal();
    }

private:
    std::uint32_t m_goal;
};

class Octile : public boost::astar_heuristic<GridGraph, std::uint32_t> {
public:
    Octile(const TraversabilityMask* mask, CellIndex goal)
        : m_mask(mask)
        , m_goal(goal) {}
    std::uint32_t operator()(std::uint32_t v) const {
        const CellIndex c = m_mask->cellOf(v);
        return GridPlanner::octile(c.col - m_goal.col, c.row - m_goal.row);
    }

private:
    const TraversabilityMask* m_mask;
    CellIndex m_goal;
};

void BM_WaymarkGridAStar_4000x4000(benchmark::State& state) {
    const Setup& s = setup();
    GridPlanner planner;
    std::optional<GridPath> path;
    for (auto _ : state) {
        path = planner.findPath(s.mask, s.from, s.to);
        benchmark::DoNotOptimize(path);
    }
    if (!path) {
        state.SkipWithError("no path");
        return;
    }
    state.counters["length_m"] = path->lengthCells() * 0.05;
    state.counters["expanded"] = double(planner.lastExpansions());
    state.counters["cost"] = double(path->cost);
}

void BM_BoostAStar_4000x4000(benchmark::State& state) {
    const Setup& s = setup();
    const GridGraph graph{&s.mask};
    const std::size_t n = s.mask.paddedSize();
    // Property maps allocated once, outside the timed loop, as our planner keeps its arrays.
    std::vector<std::uint32_t> distance(n), cost(n), predecessor(n);
    std::vector<boost::default_color_type> color(n);
    const auto weight = boost::make_function_property_map<GridEdge, std::uint32_t>([](const GridEdge& e) {
        return e.direction < 4 ? GridPlanner::kStraightCost : GridPlanner::kDiagonalCost;
    });
    const std::uint32_t start = std::uint32_t(s.mask.index(s.from.col, s.from.row));
    const std::uint32_t goal = std::uint32_t(s.mask.index(s.to.col, s.to.row));
    std::size_t examined = 0;
    for (auto _ : state) {
        try {
            boost::astar_search(graph, start, Octile(&s.mask, s.to), GoalVisitor(goal), predecessor.data(),
                                cost.data(), distance.data(), weight, boost::identity_property_map(),
                                color.data(), std::less<std::uint32_t>(), boost::closed_plus<std::uint32_t>(),
                                std::numeric_limits<std::uint32_t>::max(), std::uint32_t(0));
        } catch (const FoundGoal&) {
        }
        benchmark::DoNotOptimize(distance[goal]);
    }
    examined = std::size_t(std::count(color.begin(), color.end(), boost::black_color));
    // Both must find the same optimum.
    GridPlanner planner;
    const auto ours = planner.findPath(s.mask, s.from, s.to);
    if (!ours || ours->cost != distance[goal]) {
        state.SkipWithError("boost and Waymark disagree on the path cost");
        return;
    }
    state.counters["cost"] = double(distance[goal]);
    state.counters["expanded"] = double(examined);
}

void BM_InflateObstacles_4000x4000(benchmark::State& state) {
    const OccupancyGrid grid = buildingFloor();
    for (auto _ : state) {
        const TraversabilityMask mask(grid, TraversalRules{0.3, false, 65});
        benchmark::DoNotOptimize(mask.cells());
    }
    state.counters["cells"] = double(grid.cellCount());
}

} // namespace

BENCHMARK(BM_WaymarkGridAStar_4000x4000)->Unit(benchmark::kMillisecond)->MinTime(2);
BENCHMARK(BM_BoostAStar_4000x4000)->Unit(benchmark::kMillisecond)->MinTime(2);
BENCHMARK(BM_InflateObstacles_4000x4000)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
