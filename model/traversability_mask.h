#pragma once

#include "occupancy_grid.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace waymark {

/// What a robot may drive over on a grid.
struct TraversalRules {
    double robotRadiusM = 0.3;  ///< occupied cells are inflated by this (cell centre to cell centre)
    bool unknownIsFree = false; ///< unknown cells are blocked unless this is set
    /// Cells with an occupancy of at least this (0..100) are obstacles; below it they count as free.
    /// 65 is nav2's default occupied_thresh.
    int occupiedThreshold = 65;

    friend bool operator==(const TraversalRules&, const TraversalRules&) = default;
};

/// The cells of one grid a robot's centre may occupy: obstacles (and unknown cells, unless allowed) are
/// blocked, and free cells closer than the robot radius to an obstacle are "inflated". Unknown cells
/// are not inflated (as nav2's inflation layer does by default): a robot may drive along the edge of
/// what was mapped, but never into it.
///
/// The cells are stored with a one-cell blocked border, so a search never needs a bounds check.
class TraversabilityMask {
public:
    enum Cell : std::uint8_t { Blocked = 0, Inflated = 1, Free = 2 };

    TraversabilityMask() = default;
    TraversabilityMask(const OccupancyGrid& grid, const TraversalRules& rules);
    /// A mask from explicit cells (row-major, row 0 at the bottom), for tests and benchmarks.
    static TraversabilityMask fromCells(int width, int height, const std::vector<Cell>& cells);

    int width() const { return m_width; }
    int height() const { return m_height; }
    /// Cells per padded row.
    int stride() const { return m_width + 2; }
    std::size_t paddedSize() const { return std::size_t(stride()) * std::size_t(m_height + 2); }
    bool contains(int col, int row) const { return col >= 0 && row >= 0 && col < m_width && row < m_height; }
    std::size_t index(int col, int row) const {
        return std::size_t(row + 1) * std::size_t(stride()) + std::size_t(col + 1);
    }
    CellIndex cellOf(std::size_t index) const {
        return {int(index % std::size_t(stride())) - 1, int(index / std::size_t(stride())) - 1};
    }
    Cell at(int col, int row) const { return Cell(m_cells[index(col, row)]); }
    Cell atIndex(std::size_t index) const { return Cell(m_cells[index]); }
    const std::uint8_t* cells() const { return m_cells.data(); }
    std::size_t count(Cell value) const;

    /// The Free cells of a padded row as bits (bit c % 64 of word c / 64 is padded column c), and of a
    /// padded column likewise: for scans that test 64 cells at a time.
    int rowWords() const { return m_rowWords; }
    int columnWords() const { return m_columnWords; }
    const std::uint64_t* rowBits(int paddedRow) const {
        return m_rowBits.data() + std::size_t(paddedRow) * std::size_t(m_rowWords);
    }
    const std::uint64_t* columnBits(int paddedColumn) const {
        return m_columnBits.data() + std::size_t(paddedColumn) * std::size_t(m_columnWords);
    }

private:
    void buildBits();

    int m_width = 0;
    int m_height = 0;
    std::vector<std::uint8_t> m_cells; // padded
    int m_rowWords = 0;
    int m_columnWords = 0;
    std::vector<std::uint64_t> m_rowBits;
    std::vector<std::uint64_t> m_columnBits;
};

} // namespace waymark
