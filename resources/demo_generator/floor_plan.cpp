#include "floor_plan.h"

#include <algorithm>
#include <cmath>

namespace waymark::demo {

FloorPlan::FloorPlan(double widthM, double heightM)
    : m_cols(int(std::ceil(widthM / kCell)))
    , m_rows(int(std::ceil(heightM / kCell)))
    , m_cells(std::size_t(m_cols) * std::size_t(m_rows), Surface::Outside) {}

void FloorPlan::fill(const Rect& r, Surface s) {
    const int c0 = std::max(0, int(std::lround(r.x0 / kCell))),
              c1 = std::min(m_cols, int(std::lround(r.x1 / kCell)));
    const int r0 = std::max(0, int(std::lround(r.y0 / kCell))),
              r1 = std::min(m_rows, int(std::lround(r.y1 / kCell)));
    for (int row = r0; row < r1; ++row)
        std::fill(m_cells.begin() + std::ptrdiff_t(row) * m_cols + c0,
                  m_cells.begin() + std::ptrdiff_t(row) * m_cols + c1, s);
}

void FloorPlan::outline(const Rect& r, double t, Surface s) {
    fill({r.x0, r.y0, r.x1, r.y0 + t}, s);
    fill({r.x0, r.y1 - t, r.x1, r.y1}, s);
    fill({r.x0, r.y0, r.x0 + t, r.y1}, s);
    fill({r.x1 - t, r.y0, r.x1, r.y1}, s);
}

void FloorPlan::wallH(double x0, double x1, double y, double t) {
    fill({x0, y - t / 2, x1, y + t / 2}, Surface::Wall);
}

void FloorPlan::wallV(double x, double y0, double y1, double t) {
    fill({x - t / 2, y0, x + t / 2, y1}, Surface::Wall);
}

void FloorPlan::doorH(double x, double y, double width) {
    fill({x - width / 2, y - 0.2, x + width / 2, y + 0.2}, Surface::Free);
}

void FloorPlan::doorV(double x, double y, double width) {
    fill({x - 0.2, y - width / 2, x + 0.2, y + width / 2}, Surface::Free);
}

Surface FloorPlan::at(double x, double y) const {
    const int c = int(std::floor(x / kCell)), r = int(std::floor(y / kCell));
    if (c < 0 || r < 0 || c >= m_cols || r >= m_rows)
        return Surface::Outside;
    return m_cells[std::size_t(r) * std::size_t(m_cols) + std::size_t(c)];
}

} // namespace waymark::demo
