#include "wall_caster.h"

#include <cmath>
#include <limits>

namespace waymark::explore {

WallCaster::WallCaster(const OccupancyGrid& grid)
    : m_grid(grid)
    , m_width(grid.width())
    , m_height(grid.height())
    , m_cos(std::cos(grid.origin().theta))
    , m_sin(std::sin(grid.origin().theta))
    , m_solid(grid.cellCount()) {
    for (int row = 0; row < m_height; ++row) {
        const std::int8_t* cells = grid.row(row);
        for (int col = 0; col < m_width; ++col) {
            const int v = cells[col];
            m_solid[std::size_t(row) * std::size_t(m_width) + std::size_t(col)] = (v < 0 || v >= 65) ? 1 : 0;
        }
    }
}

WallCaster::Hit WallCaster::cast(const Point2D& from, double angle, double maxDistance) const {
    // Amanatides & Woo's voxel traversal in grid coordinates (cells), the ray turned into the grid frame.
    const double res = m_grid.resolution();
    const Point2D g = m_grid.toGridCoordinates(from);
    const double c = std::cos(angle), s = std::sin(angle);
    const double dx = c * m_cos + s * m_sin; // direction in the grid frame
    const double dy = -c * m_sin + s * m_cos;
    int col = int(std::floor(g.x));
    int row = int(std::floor(g.y));
    const int stepX = dx > 0 ? 1 : -1;
    const int stepY = dy > 0 ? 1 : -1;
    constexpr double inf = std::numeric_limits<double>::infinity();
    const double tDeltaX = dx != 0 ? std::abs(1.0 / dx) : inf;
    const double tDeltaY = dy != 0 ? std::abs(1.0 / dy) : inf;
    double tMaxX = dx != 0 ? ((dx > 0 ? col + 1 - g.x : g.x - col) * tDeltaX) : inf;
    double tMaxY = dy != 0 ? ((dy > 0 ? row + 1 - g.y : g.y - row) * tDeltaY) : inf;
    const double maxCells = maxDistance / res;
    double t = 0.0;
    int faceAxis = -1; // 0: entered through an x face, 1: through a y face
    Hit hit;
    while (!solid(col, row)) {
        if (tMaxX < tMaxY) {
            t = tMaxX;
            tMaxX += tDeltaX;
            col += stepX;
            faceAxis = 0;
        } else {
            t = tMaxY;
            tMaxY += tDeltaY;
            row += stepY;
            faceAxis = 1;
        }
        if (t > maxCells) {
            hit.distance = maxDistance;
            return hit;
        }
    }
    hit.distance = t * res;
    hit.point = {from.x + c * hit.distance, from.y + s * hit.distance};
    Point2D n{0, 0}; // grid frame
    if (faceAxis == 0)
        n.x = -stepX;
    else if (faceAxis == 1)
        n.y = -stepY;
    hit.normal = {n.x * m_cos - n.y * m_sin, n.x * m_sin + n.y * m_cos};
    return hit;
}

bool WallCaster::lineOfSight(const Point2D& a, const Point2D& b) const {
    const double length = distance(a, b);
    if (length < 1e-9)
        return true;
    const Hit hit = cast(a, std::atan2(b.y - a.y, b.x - a.x), length);
    return hit.distance >= length - 1e-9;
}

} // namespace waymark::explore
