#include "occupancy_grid.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>

namespace waymark {

OccupancyGrid::OccupancyGrid(int width, int height, double resolution, Pose2D origin, std::int8_t fill)
    : OccupancyGrid(uninitialized(width, height, resolution, origin)) {
    std::fill_n(m_cells.get(), cellCount(), fill);
}

OccupancyGrid OccupancyGrid::uninitialized(int width, int height, double resolution, Pose2D origin) {
    OccupancyGrid g;
    g.m_width = std::max(0, width);
    g.m_height = std::max(0, height);
    g.m_resolution = resolution;
    g.m_origin = origin;
    g.m_cells = std::make_unique_for_overwrite<std::int8_t[]>(g.cellCount());
    return g;
}

OccupancyGrid::OccupancyGrid(const OccupancyGrid& other)
    : m_width(other.m_width)
    , m_height(other.m_height)
    , m_resolution(other.m_resolution)
    , m_origin(other.m_origin)
    , m_cells(std::make_unique_for_overwrite<std::int8_t[]>(other.cellCount())) {
    if (other.cellCount() > 0)
        std::memcpy(m_cells.get(), other.m_cells.get(), other.cellCount());
}

OccupancyGrid& OccupancyGrid::operator=(const OccupancyGrid& other) {
    if (this != &other)
        *this = OccupancyGrid(other);
    return *this;
}

Point2D OccupancyGrid::cellCenter(int col, int row) const {
    return transformPoint(m_origin, {(col + 0.5) * m_resolution, (row + 0.5) * m_resolution});
}

Point2D OccupancyGrid::toGridCoordinates(const Point2D& p) const {
    const Point2D local = transformPoint(inverse(m_origin), p);
    return {local.x / m_resolution, local.y / m_resolution};
}

std::optional<CellIndex> OccupancyGrid::cellAt(const Point2D& p) const {
    const Point2D g = toGridCoordinates(p);
    if (!std::isfinite(g.x) || !std::isfinite(g.y))
        return std::nullopt;
    const double col = std::floor(g.x), row = std::floor(g.y);
    if (col < 0 || row < 0 || col >= m_width || row >= m_height)
        return std::nullopt;
    return CellIndex{int(col), int(row)};
}

CellCounts OccupancyGrid::countCells() const {
    // Histogram over the byte values, then fold: one tight pass even over 10^8 cells.
    std::array<std::size_t, 256> histogram{};
    const auto* bytes = reinterpret_cast<const std::uint8_t*>(m_cells.get());
    for (std::size_t i = 0, n = cellCount(); i < n; ++i)
        ++histogram[bytes[i]];
    CellCounts counts;
    for (int v = 0; v < 256; ++v) {
        const auto value = static_cast<std::int8_t>(v);
        if (value == Free)
            counts.free += histogram[v];
        else if (value == Occupied)
            counts.occupied += histogram[v];
        else if (value > Free && value < Occupied)
            counts.partial += histogram[v];
        else
            counts.unknown += histogram[v];
    }
    return counts;
}

bool operator==(const OccupancyGrid& a, const OccupancyGrid& b) {
    return a.m_width == b.m_width && a.m_height == b.m_height && a.m_resolution == b.m_resolution &&
           a.m_origin == b.m_origin &&
           (a.cellCount() == 0 || std::memcmp(a.m_cells.get(), b.m_cells.get(), a.cellCount()) == 0);
}

} // namespace waymark
