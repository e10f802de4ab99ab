#pragma once

#include "geometry.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>

namespace waymark {

struct CellIndex {
    int col = 0;
    int row = 0;
    friend bool operator==(const CellIndex&, const CellIndex&) = default;
};

/// Counts of cells by class. In trinary grids only free, occupied and unknown occur.
struct CellCounts {
    std::size_t free = 0;     ///< value 0
    std::size_t occupied = 0; ///< value 100
    std::size_t unknown = 0;  ///< value -1
    std::size_t partial = 0;  ///< 1..99
};

/// An occupancy grid as ROS defines it: cells of -1 (unknown) or 0..100 (occupancy percent), row-major,
/// row 0 at the bottom; the origin is the pose of the lower-left corner of cell (0, 0) in the map frame.
/// Cells are one byte each and are not initialised by the storage constructor (the loaders fill them).
class OccupancyGrid {
public:
    static constexpr std::int8_t Unknown = -1;
    static constexpr std::int8_t Free = 0;
    static constexpr std::int8_t Occupied = 100;

    OccupancyGrid() = default;
    /// A grid filled with `fill`.
    OccupancyGrid(int width, int height, double resolution, Pose2D origin, std::int8_t fill);
    /// A grid whose cells the caller fills (uninitialised storage: no extra pass over large maps).
    static OccupancyGrid uninitialized(int width, int height, double resolution, Pose2D origin);

    OccupancyGrid(const OccupancyGrid& other);
    OccupancyGrid& operator=(const OccupancyGrid& other);
    OccupancyGrid(OccupancyGrid&&) noexcept = default;
    OccupancyGrid& operator=(OccupancyGrid&&) noexcept = default;

    int width() const { return m_width; }
    int height() const { return m_height; }
    double resolution() const { return m_resolution; }
    const Pose2D& origin() const { return m_origin; }
    std::size_t cellCount() const { return std::size_t(m_width) * std::size_t(m_height); }
    bool isEmpty() const { return cellCount() == 0; }

    bool contains(int col, int row) const { return col >= 0 && row >= 0 && col < m_width && row < m_height; }
    std::int8_t at(int col, int row) const { return m_cells[index(col, row)]; }
    void set(int col, int row, std::int8_t value) { m_cells[index(col, row)] = value; }
    std::int8_t* data() { return m_cells.get(); }
    const std::int8_t* data() const { return m_cells.get(); }
    /// Row `row` (0 = bottom), `width()` cells.
    std::int8_t* row(int row) { return m_cells.get() + std::size_t(row) * std::size_t(m_width); }
    const std::int8_t* row(int row) const { return m_cells.get() + std::size_t(row) * std::size_t(m_width); }

    /// Map-frame position of the centre of a cell.
    Point2D cellCenter(int col, int row) const;
    /// The cell containing a map-frame point, if it is inside the grid.
    std::optional<CellIndex> cellAt(const Point2D& p) const;
    /// Continuous grid coordinates (cells, from the lower-left corner) of a map-frame point.
    Point2D toGridCoordinates(const Point2D& p) const;

    CellCounts countCells() const;

    friend bool operator==(const OccupancyGrid& a, const OccupancyGrid& b);

private:
    std::size_t index(int col, int row) const {
        return std::size_t(row) * std::size_t(m_width) + std::size_t(col);
    }

    int m_width = 0;
    int m_height = 0;
    double m_resolution = 0.05;
    Pose2D m_origin;
    std::unique_ptr<std::int8_t[]> m_cells;
};

} // namespace waymark
