// Grid A* and the inflated obstacle mask, each against an independent, deliberately plain implementation.
#include "model/grid_planner.h"

#include <gtest/gtest.h>

#include <cmath>
#include <queue>
#include <random>

using namespace waymark;

namespace {

using Cell = TraversabilityMask::Cell;

// Rooms and walls with doors, random blocks, some unknown: like a small scanned floor.
OccupancyGrid randomFloor(std::mt19937& rng, int w, int h) {
    OccupancyGrid grid(w, h, 0.1, {-1.0, 2.0, 0.0}, OccupancyGrid::Free);
    std::uniform_int_distribution<int> coin(0, 99);
    for (int row = 0; row < h; ++row)
        for (int col = 0; col < w; ++col) {
            const bool wall = (col % 17 == 0 && row % 11 > 2) || (row % 13 == 0 && col % 19 > 3);
            const int r = coin(rng);
            if (wall || r < 6)
                grid.set(col, row, OccupancyGrid::Occupied);
            else if (r < 9)
                grid.set(col, row, OccupancyGrid::Unknown);
            else if (r < 11)
                grid.set(col, row, std::int8_t(30 + r)); // partial: below the threshold, free
        }
    return grid;
}

// Plain Dijkstra over the same graph: Free cells, 8 neighbours, no corner cutting, 408 / 577.
std::optional<std::uint64_t> referenceDistance(const TraversabilityMask& mask, CellIndex from, CellIndex to) {
    const int w = mask.width(), h = mask.height();
    const auto free = [&](int c, int r) { return mask.contains(c, r) && mask.at(c, r) == Cell::Free; };
    if (!free(from.col, from.row) || !free(to.col, to.row))
        return std::nullopt;
    std::vector<std::uint64_t> dist(std::size_t(w) * std::size_t(h), UINT64_MAX);
    using Item = std::pair<std::uint64_t, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    dist[std::size_t(from.row * w + from.col)] = 0;
    open.push({0, from.row * w + from.col});
    while (!open.empty()) {
        const auto [d, i] = open.top();
        open.pop();
        if (d != dist[std::size_t(i)])
            continue;
        const int c = i % w, r = i / w;
        if (c == to.col && r == to.row)
            return d;
        for (int dr = -1; dr <= 1; ++dr)
            for (int dc = -1; dc <= 1; ++dc) {
                if ((dc == 0 && dr == 0) || !free(c + dc, r + dr))
                    continue;
                const bool diagonal = dc != 0 && dr != 0;
                if (diagonal && (!free(c + dc, r) || !free(c, r + dr)))
                    continue;
                const std::uint64_t nd = d + (diagonal ? 577 : 408);
                const int j = (r + dr) * w + c + dc;
                if (nd < dist[std::size_t(j)]) {
                    dist[std::size_t(j)] = nd;
                    open.push({nd, j});
                }
            }
    }
    return std::nullopt;
}

CellIndex randomFreeCell(std::mt19937& rng, const TraversabilityMask& mask) {
    std::uniform_int_distribution<int> col(0, mask.width() - 1), row(0, mask.height() - 1);
    for (;;) {
        const CellIndex c{col(rng), row(rng)};
        if (mask.at(c.col, c.row) == Cell::Free)
            return c;
    }
}

// The corners of a path expand to unit steps between Free cells that never cut a corner; their cost adds up.
std::uint64_t checkedCost(const TraversabilityMask& mask, const GridPath& path) {
    std::uint64_t cost = 0;
    for (std::size_t i = 0; i + 1 < path.corners.size(); ++i) {
        CellIndex c = path.corners[i];
        const CellIndex end = path.corners[i + 1];
        const int dc = (end.col > c.col) - (end.col < c.col), dr = (end.row > c.row) - (end.row < c.row);
        EXPECT_TRUE(std::abs(end.col - c.col) == std::abs(end.row - c.row) || dc == 0 || dr == 0)
            << "corners must be joined by straight or diagonal runs";
        while (!(c == end)) {
            if (dc != 0 && dr != 0) {
                EXPECT_EQ(mask.at(c.col + dc, c.row), Cell::Free);
                EXPECT_EQ(mask.at(c.col, c.row + dr), Cell::Free);
            }
            c = {c.col + dc, c.row + dr};
            EXPECT_EQ(mask.at(c.col, c.row), Cell::Free);
            cost += dc != 0 && dr != 0 ? 577 : 408;
        }
    }
    return cost;
}

} // namespace

TEST(TraversabilityMask, InflatesOccupiedCellsByTheRadiusExactly) {
    std::mt19937 rng(7);
    for (const double radius : {0.0, 0.1, 0.25, 0.3, 0.47}) {
        const OccupancyGrid grid = randomFloor(rng, 53, 41);
        TraversalRules rules;
        rules.robotRadiusM = radius;
        const TraversabilityMask mask(grid, rules);
        const double r = radius / grid.resolution();
        for (int row = 0; row < grid.height(); ++row)
            for (int col = 0; col < grid.width(); ++col) {
                const std::int8_t v = grid.at(col, row);
                Cell expected = Cell::Free;
                if (v >= 65 || v == OccupancyGrid::Unknown) {
                    expected = Cell::Blocked;
                } else {
                    for (int dr = -6; dr <= 6; ++dr)
                        for (int dc = -6; dc <= 6; ++dc)
                            if (grid.contains(col + dc, row + dr) && grid.at(col + dc, row + dr) >= 65 &&
                                dc * dc + dr * dr <= r * r + 1e-9)
                                expected = Cell::Inflated;
                }
                ASSERT_EQ(mask.at(col, row), expected) << "radius " << radius << " at " << col << "," << row;
            }
    }
}

TEST(TraversabilityMask, UnknownCellsAreFreeWhenAllowedButNeverInflate) {
    OccupancyGrid grid(9, 3, 0.1, {}, OccupancyGrid::Free);
    grid.set(4, 1, OccupancyGrid::Unknown);
    TraversalRules rules;
    rules.robotRadiusM = 0.2;
    EXPECT_EQ(TraversabilityMask(grid, rules).at(4, 1), Cell::Blocked);
    EXPECT_EQ(TraversabilityMask(grid, rules).at(3, 1), Cell::Free);
    rules.unknownIsFree = true;
    EXPECT_EQ(TraversabilityMask(grid, rules).at(4, 1), Cell::Free);
}

TEST(GridPlanner, AStarMatchesAnIndependentDijkstraOnRandomGrids) {
    std::mt19937 rng(2024);
    GridPlanner planner; // reused across grids and queries, as the topology builder does
    int reachable = 0, unreachable = 0;
    for (int g = 0; g < 12; ++g) {
        const OccupancyGrid grid = randomFloor(rng, 60 + g * 7, 45 + g * 3);
        TraversalRules rules;
        rules.robotRadiusM = g % 3 == 0 ? 0.0 : 0.1;
        const TraversabilityMask mask(grid, rules);
        for (int q = 0; q < 25; ++q) {
            const CellIndex a = randomFreeCell(rng, mask), b = randomFreeCell(rng, mask);
            const auto expected = referenceDistance(mask, a, b);
            const auto found = planner.findPath(mask, a, b);
            ASSERT_EQ(found.has_value(), expected.has_value());
            if (!found) {
                ++unreachable;
                continue;
            }
            ++reachable;
            EXPECT_EQ(found->cost, *expected);
            EXPECT_EQ(checkedCost(mask, *found), found->cost);
            EXPECT_EQ(found->corners.front(), a);
            EXPECT_EQ(found->corners.back(), b);
        }
    }
    // Both outcomes were exercised.
    EXPECT_GT(reachable, 100);
    EXPECT_GT(unreachable, 20);
}

TEST(GridPlanner, JumpPointSearchIsOptimalOnClutteredGrids) {
    // Scattered single cells, the hardest case for jump point pruning (forced neighbours everywhere).
    std::mt19937 rng(404);
    GridPlanner planner;
    int compared = 0;
    for (const int density : {2, 10, 25, 35}) {
        for (int g = 0; g < 8; ++g) {
            const int w = 30 + int(rng() % 50), h = 30 + int(rng() % 50);
            std::vector<Cell> cells(std::size_t(w) * std::size_t(h));
            for (Cell& c : cells)
                c = int(rng() % 100) < density ? Cell::Blocked : Cell::Free;
            const auto mask = TraversabilityMask::fromCells(w, h, cells);
            for (int q = 0; q < 40; ++q) {
                const CellIndex a = randomFreeCell(rng, mask), b = randomFreeCell(rng, mask);
                const auto expected = referenceDistance(mask, a, b);
                const auto found = planner.findPath(mask, a, b);
                ASSERT_EQ(found.has_value(), expected.has_value()) << density;
                if (found) {
                    ASSERT_EQ(found->cost, *expected) << "density " << density;
                    EXPECT_EQ(checkedCost(mask, *found), found->cost);
                    ++compared;
                }
            }
        }
    }
    EXPECT_GT(compared, 800);
}

TEST(GridPlanner, OneToManyDijkstraAgreesWithSingleSearches) {
    std::mt19937 rng(99);
    GridPlanner planner;
    for (int g = 0; g < 6; ++g) {
        const OccupancyGrid grid = randomFloor(rng, 70, 50);
        const TraversabilityMask mask(grid, TraversalRules{0.1, false, 65});
        const CellIndex from = randomFreeCell(rng, mask);
        std::vector<CellIndex> targets;
        for (int k = 0; k < 9; ++k)
            targets.push_back(randomFreeCell(rng, mask));
        targets.push_back(targets[2]); // a duplicate target
        targets.push_back(from);       // the start itself
        const auto all = planner.findPaths(mask, from, targets);
        ASSERT_EQ(all.size(), targets.size());
        for (std::size_t k = 0; k < targets.size(); ++k) {
            const auto single = referenceDistance(mask, from, targets[k]);
            ASSERT_EQ(all[k].has_value(), single.has_value()) << k;
            if (single) {
                EXPECT_EQ(all[k]->cost, *single);
                EXPECT_EQ(checkedCost(mask, *all[k]), *single);
            }
        }
        EXPECT_EQ(all.back()->cost, 0u);
    }
}

TEST(GridPlanner, DoesNotCutCornersOrEnterBlockedCells) {
    // Two blocked cells touching diagonally: the diagonal between them is closed.
    std::vector<Cell> cells(4, Cell::Free);
    cells[1] = Cell::Blocked; // (1, 0)
    cells[2] = Cell::Blocked; // (0, 1)
    const auto mask = TraversabilityMask::fromCells(2, 2, cells);
    GridPlanner planner;
    EXPECT_FALSE(planner.findPath(mask, {0, 0}, {1, 1}));
    EXPECT_FALSE(planner.findPath(mask, {0, 0}, {1, 0})); // the goal is blocked
    const auto open = TraversabilityMask::fromCells(2, 2, std::vector<Cell>(4, Cell::Free));
    ASSERT_TRUE(planner.findPath(open, {0, 0}, {1, 1}));
    EXPECT_EQ(planner.findPath(open, {0, 0}, {1, 1})->cost, GridPlanner::kDiagonalCost);
}

TEST(GridPlanner, StraightAndOctileLengthsAreExact) {
    const auto open = TraversabilityMask::fromCells(40, 30, std::vector<Cell>(1200, Cell::Free));
    GridPlanner planner;
    const auto straight = planner.findPath(open, {2, 5}, {37, 5});
    ASSERT_TRUE(straight);
    EXPECT_DOUBLE_EQ(straight->lengthCells(), 35.0);
    EXPECT_EQ(straight->corners.size(), 2u); // one straight run
    const auto diagonal = planner.findPath(open, {0, 0}, {20, 29});
    ASSERT_TRUE(diagonal);
    EXPECT_NEAR(diagonal->lengthCells(), 9 + 20 * std::sqrt(2.0), 20 * 3e-6);
    // On an open grid A* follows the heuristic: it expands little more than the path.
    EXPECT_LT(planner.lastExpansions(), 200u);
}
