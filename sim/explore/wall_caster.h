#pragma once

#include "model/geometry.h"
#include "model/occupancy_grid.h"

#include <cstdint>
#include <vector>

namespace waymark::explore {

/// The walls of an occupancy grid as the simulator renders them: every occupied (≥ 65) or unknown cell,
/// and everything outside the grid, is a solid column from the floor to the ceiling.
class WallCaster {
public:
    struct Hit {
        double distance = 0.0; ///< metres along the ray (horizontal)
        Point2D point;         ///< where the ray enters the solid cell, map frame
        Point2D normal;        ///< of the face entered, pointing back out of the cell (map frame)
    };

    explicit WallCaster(const OccupancyGrid& grid);

    bool solid(int col, int row) const {
        return col < 0 || row < 0 || col >= m_width || row >= m_height ||
               m_solid[std::size_t(row) * std::size_t(m_width) + std::size_t(col)] != 0;
    }
    /// The first solid cell along the ray from `from` (map frame) in direction `angle`, within
    /// `maxDistance` metres; a start inside a solid cell hits at distance 0. Past maxDistance the hit's
    /// distance is maxDistance (and its point and normal are meaningless).
    Hit cast(const Point2D& from, double angle, double maxDistance) const;
    /// True when the segment from a to b crosses no solid cell (b's own cell excluded when `toWall`).
    bool lineOfSight(const Point2D& a, const Point2D& b) const;

    const OccupancyGrid& grid() const { return m_grid; }

private:
    const OccupancyGrid& m_grid;
    int m_width = 0;
    int m_height = 0;
    double m_cos = 1.0, m_sin = 0.0; // the grid's rotation in the map frame
    std::vector<std::uint8_t> m_solid;
};

} // namespace waymark::explore
