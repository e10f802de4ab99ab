#include "traversability_mask.h"

#include <algorithm>
#include <cmath>

namespace waymark {

TraversabilityMask::TraversabilityMask(const OccupancyGrid& grid, const TraversalRules& rules)
    : m_width(grid.width())
    , m_height(grid.height())
    , m_cells(paddedSize(), Blocked) {
    const int w = m_width, h = m_height;
    if (w == 0 || h == 0) {
        buildBits();
        return;
    }
    const auto isObstacle = [&](std::int8_t v) { return v >= rules.occupiedThreshold; };

    const double radiusCells = std::max(0.0, rules.robotRadiusM) / grid.resolution();
    const int reach = int(std::floor(radiusCells + 1e-9));
    const double reach2 = radiusCells * radiusCells + 1e-9;

    // Distance along its row from each cell to the nearest obstacle, capped just beyond the radius; then
    // a cell is inflated when some row within the radius has an obstacle closer than the circle allows.
    // O(cells x (2r + 1)), exact for centre-to-centre distances.
    const int cap = reach + 1;
    std::vector<std::uint16_t> rowDistance(std::size_t(w) * std::size_t(h));
    for (int row = 0; row < h; ++row) {
        const std::int8_t* cells = grid.row(row);
        std::uint16_t* d = rowDistance.data() + std::size_t(row) * std::size_t(w);
        int run = cap;
        for (int col = 0; col < w; ++col) {
            run = isObstacle(cells[col]) ? 0 : std::min(run + 1, cap);
            d[col] = std::uint16_t(run);
        }
        run = cap;
        for (int col = w - 1; col >= 0; --col) {
            run = d[col] == 0 ? 0 : std::min(run + 1, cap);
            d[col] = std::min<std::uint16_t>(d[col], std::uint16_t(run));
        }
    }

    for (int row = 0; row < h; ++row) {
        const std::int8_t* cells = grid.row(row);
        std::uint8_t* out = m_cells.data() + index(0, row);
        const int dy0 = -std::min(reach, row), dy1 = std::min(reach, h - 1 - row);
        for (int col = 0; col < w; ++col) {
            const std::int8_t v = cells[col];
            if (isObstacle(v) || (v == OccupancyGrid::Unknown && !rules.unknownIsFree)) {
                out[col] = Blocked;
                continue;
            }
            bool inflated = false;
            for (int dy = dy0; dy <= dy1 && !inflated; ++dy) {
                const int dx = rowDistance[std::size_t(row + dy) * std::size_t(w) + std::size_t(col)];
                inflated = double(dx) * dx + double(dy) * dy <= reach2;
            }
            out[col] = inflated ? Inflated : Free;
        }
    }
    buildBits();
}

void TraversabilityMask::buildBits() {
    const int paddedRows = m_height + 2, paddedColumns = stride();
    m_rowWords = (paddedColumns + 63) / 64;
    m_columnWords = (paddedRows + 63) / 64;
    m_rowBits.assign(std::size_t(m_rowWords) * std::size_t(paddedRows), 0);
    m_columnBits.assign(std::size_t(m_columnWords) * std::size_t(paddedColumns), 0);
    for (int r = 0; r < paddedRows; ++r) {
        const std::uint8_t* cells = m_cells.data() + std::size_t(r) * std::size_t(paddedColumns);
        std::uint64_t* row = m_rowBits.data() + std::size_t(r) * std::size_t(m_rowWords);
        for (int c = 0; c < paddedColumns; ++c)
            if (cells[c] == Free) {
                row[c / 64] |= std::uint64_t(1) << (c % 64);
                m_columnBits[std::size_t(c) * std::size_t(m_columnWords) + std::size_t(r / 64)] |=
                    std::uint64_t(1) << (r % 64);
            }
    }
}

TraversabilityMask TraversabilityMask::fromCells(int width, int height, const std::vector<Cell>& cells) {
    TraversabilityMask mask;
    mask.m_width = std::max(0, width);
    mask.m_height = std::max(0, height);
    mask.m_cells.assign(mask.paddedSize(), Blocked);
    for (int row = 0; row < mask.m_height; ++row)
        for (int col = 0; col < mask.m_width; ++col)
            mask.m_cells[mask.index(col, row)] =
                cells[std::size_t(row) * std::size_t(width) + std::size_t(col)];
    mask.buildBits();
    return mask;
}

std::size_t TraversabilityMask::count(Cell value) const {
    std::size_t n = 0;
    for (int row = 0; row < m_height; ++row)
        for (int col = 0; col < m_width; ++col)
            n += at(col, row) == value;
    return n;
}

} // namespace waymark
