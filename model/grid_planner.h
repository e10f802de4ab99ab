#pragma once

#include "traversability_mask.h"

#include <cstdint>
#include <optional>
#include <vector>

namespace waymark {

/// A shortest path on a grid, 8-connected.
struct GridPath {
    /// In step units: GridPlanner::kStraightCost per straight step, kDiagonalCost per diagonal one.
    std::uint64_t cost = 0;
    /// The cells where the path turns, from the start to the goal (both included).
    std::vector<CellIndex> corners;

    /// The length in cells (one straight step = 1).
    double lengthCells() const;
};

/// Shortest paths on a TraversabilityMask: 8-connected over Free cells, a diagonal step only where both
/// cells it passes between are Free too (no corner cutting). Step costs are integers in the ratio
/// 577 / 408 = 1.4142157 (sqrt 2 within 1.5e-6), so equal-cost ties are exact and the octile heuristic is
/// consistent. One-to-one searches are A* with jump point pruning (optimal on uniform-cost grids, and
/// expanding only the cells where a shortest path can turn); one-to-many searches are Dijkstra over a
/// bucket queue. The planner keeps its work arrays between searches (reset in time proportional to the
/// cells a search touched), so reuse one planner for many searches.
class GridPlanner {
public:
    static constexpr std::uint32_t kStraightCost = 408;
    static constexpr std::uint32_t kDiagonalCost = 577;

    /// A shortest path from `from` to `to` (A* with jump points). Nullopt when there is none or an end is
    /// not a Free cell.
    std::optional<GridPath> findPath(const TraversabilityMask& mask, CellIndex from, CellIndex to);
    /// Dijkstra from `from`, stopping once every target is settled: one result per target, in order.
    std::vector<std::optional<GridPath>> findPaths(const TraversabilityMask& mask, CellIndex from,
                                                   const std::vector<CellIndex>& targets);

    /// Cells expanded by the last search (jump points for findPath).
    std::size_t lastExpansions() const { return m_expansions; }

    /// The octile distance in step units: the cost of the shortest path on an obstacle-free grid.
    static std::uint32_t octile(int dx, int dy);

private:
    void prepare(const TraversabilityMask& mask);
    void dijkstra(const TraversabilityMask& mask, std::size_t start, std::size_t targetsLeft);
    void jumpPointSearch(const TraversabilityMask& mask, std::size_t start, CellIndex goal);
    GridPath extract(const TraversabilityMask& mask, std::size_t start, std::size_t goal) const;
    void reset();

    std::size_t m_size = 0;
    int m_stride = 0;
    std::vector<std::uint32_t> m_g;    // cost from the start; kUnseen when not reached
    std::vector<std::uint8_t> m_state; // bits 0-2: direction of the step that reached the cell; see .cpp
    std::vector<std::uint32_t> m_touched;
    std::vector<std::vector<std::uint32_t>> m_buckets;
    std::size_t m_expansions = 0;
};

} // namespace waymark
