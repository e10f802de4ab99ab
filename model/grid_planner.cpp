#include "grid_planner.h"

#include <algorithm>
#include <limits>

namespace waymark {

namespace {

constexpr std::uint32_t kUnseen = std::numeric_limits<std::uint32_t>::max();
// Costs this close to the 32-bit limit are not expanded further: a path of more than 7 million
// diagonal steps is treated as no path rather than overflowing.
constexpr std::uint32_t kMaxExpandable = kUnseen - 4 * GridPlanner::kDiagonalCost;
constexpr std::uint8_t kDirectionBits = 0x07;
constexpr std::uint8_t kClosed = 0x08;
constexpr std::uint8_t kTarget = 0x10;
// f grows by at most two diagonal steps per expansion (step cost plus heuristic change), so a ring of
// buckets this large holds every open f value at once.
constexpr std::size_t kRingSize = 2048;
static_assert(kRingSize > 2 * GridPlanner::kDiagonalCost);

// Directions 0-3 straight (+x, +y, -x, -y), 4-7 diagonal (+x+y, -x+y, -x-y, +x-y).
constexpr int kDx[8] = {1, 0, -1, 0, 1, -1, -1, 1};
constexpr int kDy[8] = {0, 1, 0, -1, 1, 1, -1, -1};

} // namespace

double GridPath::lengthCells() const {
    return double(cost) / GridPlanner::kStraightCost;
}

std::uint32_t GridPlanner::octile(int dx, int dy) {
    const std::uint32_t ax = std::uint32_t(dx < 0 ? -dx : dx), ay = std::uint32_t(dy < 0 ? -dy : dy);
    const std::uint32_t lo = std::min(ax, ay), hi = std::max(ax, ay);
    return kStraightCost * (hi - lo) + kDiagonalCost * lo;
}

void GridPlanner::prepare(const TraversabilityMask& mask) {
    m_expansions = 0;
    m_stride = mask.stride();
    if (m_size != mask.paddedSize()) {
        m_size = mask.paddedSize();
        m_g.assign(m_size, kUnseen);
        m_state.assign(m_size, 0);
        m_touched.clear();
    }
    if (m_buckets.size() != kRingSize)
        m_buckets.resize(kRingSize);
}

void GridPlanner::reset() {
    for (const std::uint32_t i : m_touched) {
        m_g[i] = kUnseen;
        m_state[i] = 0;
    }
    m_touched.clear();
    for (auto& bucket : m_buckets)
        bucket.clear();
}

template <bool AStar>
void GridPlanner::search(const TraversabilityMask& mask, std::size_t start, CellIndex goal,
                         std::size_t targetsLeft) {
    const std::uint8_t* cells = mask.cells();
    const std::ptrdiff_t stride = m_stride;
    std::ptrdiff_t offset[8];
    for (int d = 0; d < 8; ++d)
        offset[d] = kDx[d] + kDy[d] * stride;
    // Padded coordinates, as the indices are.
    const int goalCol = goal.col + 1, goalRow = goal.row + 1;
    const auto heuristic = [&](int col, int row) -> std::uint32_t {
        if constexpr (AStar)
            return octile(col - goalCol, row - goalRow);
        else
            return 0;
    };

    m_g[start] = 0;
    m_touched.push_back(std::uint32_t(start));
    std::uint64_t current = heuristic(int(start % std::size_t(stride)), int(start / std::size_t(stride)));
    m_buckets[current % kRingSize].push_back(std::uint32_t(start));
    std::size_t open = 1;

    while (open > 0) {
        auto& bucket = m_buckets[current % kRingSize];
        if (bucket.empty()) {
            ++current;
            continue;
        }
        const std::uint32_t index = bucket.back();
        bucket.pop_back();
        --open;
        std::uint8_t& state = m_state[index];
        if (state & kClosed)
            continue; // a stale entry: the cell was reached more cheaply and settled already
        state |= kClosed;
        ++m_expansions;
        if ((state & kTarget) && --targetsLeft == 0)
            break;
        const std::uint32_t g = m_g[index];
        if (g > kMaxExpandable)
            continue;
        const int col = int(index % std::uint32_t(stride)), row = int(index / std::uint32_t(stride));
        for (int d = 0; d < 8; ++d) {
            const std::size_t next = std::size_t(std::ptrdiff_t(index) + offset[d]);
            if (cells[next] != TraversabilityMask::Free)
                continue;
            if (d >= 4 &&
                (cells[std::size_t(std::ptrdiff_t(index) + kDx[d])] != TraversabilityMask::Free ||
                 cells[std::size_t(std::ptrdiff_t(index) + kDy[d] * stride)] != TraversabilityMask::Free))
                continue; // no squeezing between two blocked cells
            const std::uint32_t ng = g + (d < 4 ? kStraightCost : kDiagonalCost);
            if (ng >= m_g[next])
                continue;
            if (m_g[next] == kUnseen)
                m_touched.push_back(std::uint32_t(next));
            m_g[next] = ng;
            m_state[next] = std::uint8_t((m_state[next] & ~kDirectionBits) | d);
            const std::uint64_t f = std::uint64_t(ng) + heuristic(col + kDx[d], row + kDy[d]);
            m_buckets[f % kRingSize].push_back(std::uint32_t(next));
            ++open;
        }
    }
}

GridPath GridPlanner::extract(const TraversabilityMask& mask, std::size_t start, std::size_t goal) const {
    GridPath path;
    path.cost = m_g[goal];
    path.corners.push_back(mask.cellOf(goal));
    std::size_t index = goal;
    int lastDirection = -1;
    while (index != start) {
        const int d = m_state[index] & kDirectionBits;
        if (lastDirection >= 0 && d != lastDirection)
            path.corners.push_back(mask.cellOf(index));
        lastDirection = d;
        index = std::size_t(std::ptrdiff_t(index) - (kDx[d] + kDy[d] * std::ptrdiff_t(m_stride)));
    }
    if (goal != start)
        path.corners.push_back(mask.cellOf(start));
    std::reverse(path.corners.begin(), path.corners.end());
    return path;
}

std::optional<GridPath> GridPlanner::findPath(const TraversabilityMask& mask, CellIndex from, CellIndex to) {
    prepare(mask);
    if (!mask.contains(from.col, from.row) || !mask.contains(to.col, to.row) ||
        mask.at(from.col, from.row) != TraversabilityMask::Free ||
        mask.at(to.col, to.row) != TraversabilityMask::Free)
        return std::nullopt;
    const std::size_t start = mask.index(from.col, from.row), goal = mask.index(to.col, to.row);
    m_state[goal] |= kTarget;
    m_touched.push_back(std::uint32_t(goal));
    search<true>(mask, start, to, 1);
    std::optional<GridPath> result;
    if (m_state[goal] & kClosed)
        result = extract(mask, start, goal);
    reset();
    return result;
}

std::vector<std::optional<GridPath>> GridPlanner::findPaths(const TraversabilityMask& mask, CellIndex from,
                                                            const std::vector<CellIndex>& targets) {
    prepare(mask);
    std::vector<std::optional<GridPath>> results(targets.size());
    if (!mask.contains(from.col, from.row) || mask.at(from.col, from.row) != TraversabilityMask::Free)
        return results;
    const std::size_t start = mask.index(from.col, from.row);
    std::size_t distinct = 0;
    for (const CellIndex& t : targets) {
        if (!mask.contains(t.col, t.row) || mask.at(t.col, t.row) != TraversabilityMask::Free)
            continue;
        const std::size_t i = mask.index(t.col, t.row);
        if (!(m_state[i] & kTarget)) {
            m_state[i] |= kTarget;
            m_touched.push_back(std::uint32_t(i));
            ++distinct;
        }
    }
    if (distinct > 0)
        search<false>(mask, start, from, distinct);
    for (std::size_t k = 0; k < targets.size(); ++k) {
        const CellIndex& t = targets[k];
        if (!mask.contains(t.col, t.row))
            continue;
        const std::size_t i = mask.index(t.col, t.row);
        if ((m_state[i] & kTarget) && (m_state[i] & kClosed))
            results[k] = extract(mask, start, i);
    }
    reset();
    return results;
}

} // namespace waymark
