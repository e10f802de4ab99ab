#pragma once

#include <cstdint>
#include <vector>

namespace waymark::demo {

/// What a robot's laser would make of a spot of the building.
enum class Surface : std::uint8_t {
    Outside, ///< never seen: unknown
    Free,
    Wall,   ///< walls, closed doors, furniture: occupied
    Hidden, ///< inside a closed room: unknown
};

/// An axis-aligned rectangle in the building frame, metres.
struct Rect {
    double x0, y0, x1, y1;
    bool contains(double x, double y) const { return x >= x0 && x < x1 && y >= y0 && y < y1; }
};

/// A storey drawn at 5 cm in the building frame (x east, y north, metres), with the few drawing
/// operations an architect's plan needs. Everything starts Outside.
class FloorPlan {
public:
    static constexpr double kCell = 0.05;

    FloorPlan(double widthM, double heightM);

    void fill(const Rect& r, Surface s);
    /// The four sides of `r`, `thickness` thick, inside r.
    void outline(const Rect& r, double thickness, Surface s = Surface::Wall);
    /// A horizontal wall along y from x0 to x1, centred on y.
    void wallH(double x0, double x1, double y, double thickness = 0.2);
    /// A vertical wall along x from y0 to y1, centred on x.
    void wallV(double x, double y0, double y1, double thickness = 0.2);
    /// An opening of `width` in a horizontal wall at (x, y) / a vertical wall at (x, y).
    void doorH(double x, double y, double width = 1.2);
    void doorV(double x, double y, double width = 1.2);

    Surface at(double x, double y) const;

private:
    int m_cols;
    int m_rows;
    std::vector<Surface> m_cells;
};

} // namespace waymark::demo
