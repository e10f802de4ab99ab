#include "grid_planner.h"

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <functional>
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
// Dijkstra's open costs lie within one diagonal step of the cost being expanded, so a ring of buckets
// this large holds all of them at once.
constexpr std::size_t kRingSize = 2048;
static_assert(kRingSize > GridPlanner::kDiagonalCost);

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

void GridPlanner::dijkstra(const TraversabilityMask& mask, std::size_t start, std::size_t targetsLeft) {
    const std::uint8_t* cells = mask.cells();
    const std::ptrdiff_t stride = m_stride;
    std::ptrdiff_t offset[8];
    for (int d = 0; d < 8; ++d)
        offset[d] = kDx[d] + kDy[d] * stride;

    m_g[start] = 0;
    m_touched.push_back(std::uint32_t(start));
    std::uint64_t current = 0;
    m_buckets[0].push_back(std::uint32_t(start));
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
            m_buckets[ng % kRingSize].push_back(std::uint32_t(next));
            ++open;
        }
    }
}

namespace {

// Jump point search (Harabor and Grastien 2011) for 8-connected grids without corner cutting, pruning as
// PathFinding.js's JumpPointFinder "move diagonally if no obstacles" does: from a jump point only the
// directions an optimal path can continue in are scanned, and a scan stops at the next cell where some
// path could turn (a forced neighbour), at the goal, or at a wall. Every cell between two jump points lies
// on one straight or diagonal run, so the search keeps jump points only. Straight scans test 64 cells at
// a time on the mask's bit rows and columns (as block-based JPS does).
class Jumper {
public:
    static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

    Jumper(const TraversabilityMask& mask, std::size_t goal)
        : m_mask(mask)
        , m_cells(mask.cells())
        , m_stride(mask.stride())
        , m_goal(goal)
        , m_goalCol(int(goal % std::size_t(m_stride)))
        , m_goalRow(int(goal / std::size_t(m_stride))) {}

    /// The first jump point from `from` in direction (dx, dy), and how many steps away it is.
    std::size_t jump(std::size_t from, int dx, int dy, std::uint32_t& steps) const {
        const int col = int(from % std::size_t(m_stride)), row = int(from / std::size_t(m_stride));
        if (dy == 0) {
            const int at = scan(m_mask.rowBits(row), m_mask.rowBits(row + 1), m_mask.rowBits(row - 1),
                                m_mask.rowWords(), col, dx, row == m_goalRow ? m_goalCol : -1);
            steps = std::uint32_t(std::abs(at - col));
            return at < 0 ? kNone : std::size_t(row) * std::size_t(m_stride) + std::size_t(at);
        }
        if (dx == 0) {
            const int at =
                scan(m_mask.columnBits(col), m_mask.columnBits(col + 1), m_mask.columnBits(col - 1),
                     m_mask.columnWords(), row, dy, col == m_goalCol ? m_goalRow : -1);
            steps = std::uint32_t(std::abs(at - row));
            return at < 0 ? kNone : std::size_t(at) * std::size_t(m_stride) + std::size_t(col);
        }
        std::size_t cur = from;
        steps = 0;
        for (;;) {
            if (!free(std::size_t(std::ptrdiff_t(cur) + dx)) ||
                !free(std::size_t(std::ptrdiff_t(cur) + dy * m_stride)))
                return kNone; // the diagonal step would cut a corner
            cur = std::size_t(std::ptrdiff_t(cur) + dx + dy * m_stride);
            if (!free(cur))
                return kNone;
            ++steps;
            std::uint32_t ignored;
            if (cur == m_goal || jump(cur, dx, 0, ignored) != kNone || jump(cur, 0, dy, ignored) != kNone)
                return cur;
        }
    }

private:
    bool free(std::size_t i) const { return m_cells[i] == TraversabilityMask::Free; }

    // Along a line of bits from position `from` in direction `dir` (+1 or -1), with the two lines beside
    // it: the first position that is the goal or has a forced neighbour (a side cell that is free where
    // the one behind it is not), or -1 when a blocked cell comes first. The padding guarantees a blocked
    // cell before the line ends.
    static int scan(const std::uint64_t* line, const std::uint64_t* sideA, const std::uint64_t* sideB,
                    int words, int from, int dir, int goal) {
        const int p = from + dir;
        if (dir > 0) {
            std::uint64_t first = ~std::uint64_t(0) << (p & 63);
            for (int k = p >> 6; k < words; ++k, first = ~std::uint64_t(0)) {
                const std::uint64_t a = sideA[k], b = sideB[k];
                const std::uint64_t aBefore = k > 0 ? sideA[k - 1] >> 63 : 0,
                                    bBefore = k > 0 ? sideB[k - 1] >> 63 : 0;
                const std::uint64_t forced = (a & ~((a << 1) | aBefore)) | (b & ~((b << 1) | bBefore));
                const std::uint64_t blocked = ~line[k];
                const std::uint64_t target =
                    goal >= 0 && goal >> 6 == k ? std::uint64_t(1) << (goal & 63) : 0;
                const std::uint64_t events = (forced | blocked | target) & first;
                if (events) {
                    const int i = std::countr_zero(events);
                    return (blocked >> i) & 1 ? -1 : (k << 6) + i;
                }
            }
            return -1;
        }
        std::uint64_t first = (p & 63) == 63 ? ~std::uint64_t(0) : (std::uint64_t(1) << ((p & 63) + 1)) - 1;
        for (int k = p >> 6; k >= 0; --k, first = ~std::uint64_t(0)) {
            const std::uint64_t a = sideA[k], b = sideB[k];
            const std::uint64_t aAfter = k + 1 < words ? sideA[k + 1] << 63 : 0;
            const std::uint64_t bAfter = k + 1 < words ? sideB[k + 1] << 63 : 0;
            const std::uint64_t forced = (a & ~((a >> 1) | aAfter)) | (b & ~((b >> 1) | bAfter));
            const std::uint64_t blocked = ~line[k];
            const std::uint64_t target = goal >= 0 && goal >> 6 == k ? std::uint64_t(1) << (goal & 63) : 0;
            const std::uint64_t events = (forced | blocked | target) & first;
            if (events) {
                const int i = 63 - std::countl_zero(events);
                return (blocked >> i) & 1 ? -1 : (k << 6) + i;
            }
        }
        return -1;
    }

    const TraversabilityMask& m_mask;
    const std::uint8_t* m_cells;
    std::ptrdiff_t m_stride;
    std::size_t m_goal;
    int m_goalCol;
    int m_goalRow;
};

int directionOf(int dx, int dy) {
    for (int d = 0; d < 8; ++d)
        if (kDx[d] == dx && kDy[d] == dy)
            return d;
    return 0;
}

} // namespace

void GridPlanner::jumpPointSearch(const TraversabilityMask& mask, std::size_t start, CellIndex goal) {
    const std::size_t goalIndex = mask.index(goal.col, goal.row);
    const Jumper jumper(mask, goalIndex);
    const auto heuristic = [&](std::size_t index) {
        const CellIndex c = mask.cellOf(index);
        return octile(c.col - goal.col, c.row - goal.row);
    };
    struct Entry {
        std::uint64_t f;
        std::uint32_t h; // ties go to the entry nearer the goal
        std::uint32_t index;
        bool operator>(const Entry& o) const { return f != o.f ? f > o.f : h > o.h; }
    };
    std::vector<Entry> open;
    const auto push = [&](std::size_t index, std::uint32_t g) {
        const std::uint32_t h = heuristic(index);
        open.push_back({std::uint64_t(g) + h, h, std::uint32_t(index)});
        std::push_heap(open.begin(), open.end(), std::greater<Entry>());
    };

    m_g[start] = 0;
    m_touched.push_back(std::uint32_t(start));
    push(start, 0);
    while (!open.empty()) {
        std::pop_heap(open.begin(), open.end(), std::greater<Entry>());
        const std::size_t index = open.back().index;
        open.pop_back();
        std::uint8_t& state = m_state[index];
        if (state & kClosed)
            continue;
        state |= kClosed;
        ++m_expansions;
        if (index == goalIndex)
            return;
        const std::uint32_t g = m_g[index];
        if (g > kMaxExpandable)
            continue;

        // The directions worth scanning, from the direction the cell was reached in.
        int directions[8];
        int count = 0;
        if (index == start) {
            for (int d = 0; d < 8; ++d)
                directions[count++] = d;
        } else {
            const int d = state & kDirectionBits, dx = kDx[d], dy = kDy[d];
            if (dx != 0 && dy != 0) {
                for (const auto& [x, y] : {std::pair{dx, 0}, std::pair{0, dy}, std::pair{dx, dy}})
                    directions[count++] = directionOf(x, y);
            } else if (dx != 0) {
                for (const auto& [x, y] : {std::pair{dx, 0}, std::pair{dx, 1}, std::pair{dx, -1},
                                           std::pair{0, 1}, std::pair{0, -1}})
                    directions[count++] = directionOf(x, y);
            } else {
                for (const auto& [x, y] : {std::pair{0, dy}, std::pair{1, dy}, std::pair{-1, dy},
                                           std::pair{1, 0}, std::pair{-1, 0}})
                    directions[count++] = directionOf(x, y);
            }
        }
        for (int k = 0; k < count; ++k) {
            const int d = directions[k];
            std::uint32_t steps = 0;
            const std::size_t next = jumper.jump(index, kDx[d], kDy[d], steps);
            if (next == Jumper::kNone)
                continue;
            const std::uint32_t ng = g + steps * (d < 4 ? kStraightCost : kDiagonalCost);
            if (ng >= m_g[next])
                continue;
            if (m_g[next] == kUnseen)
                m_touched.push_back(std::uint32_t(next));
            m_g[next] = ng;
            m_state[next] = std::uint8_t((m_state[next] & ~kDirectionBits) | d);
            push(next, ng);
        }
    }
}

GridPath GridPlanner::extract(const TraversabilityMask& mask, std::size_t start, std::size_t goal) const {
    // Walk back from the goal along the direction each cell was reached in. Between two jump points the
    // cells in between were never labelled: keep stepping back until a settled cell whose cost accounts
    // for the steps taken (the jump's origin, or a settled cell on the way that is just as good).
    GridPath path;
    path.cost = m_g[goal];
    path.corners.push_back(mask.cellOf(goal));
    std::size_t index = goal;
    int lastDirection = -1;
    while (index != start) {
        const int d = m_state[index] & kDirectionBits;
        const std::uint32_t cost = d < 4 ? kStraightCost : kDiagonalCost;
        const std::ptrdiff_t back = -(kDx[d] + kDy[d] * std::ptrdiff_t(m_stride));
        if (lastDirection >= 0 && d != lastDirection)
            path.corners.push_back(mask.cellOf(index));
        lastDirection = d;
        const std::uint32_t g = m_g[index];
        std::size_t previous = index;
        std::uint32_t steps = 0;
        do {
            previous = std::size_t(std::ptrdiff_t(previous) + back);
            ++steps;
        } while (!((m_state[previous] & kClosed) && m_g[previous] + steps * cost == g));
        index = previous;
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
    jumpPointSearch(mask, start, to);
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
        dijkstra(mask, start, distinct);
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
