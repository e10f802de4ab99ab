#pragma once

#include "model/occupancy_grid.h"

#include <QImage>
#include <QRect>
#include <QRgb>
#include <QString>

#include <array>
#include <optional>

namespace waymark {

enum class ColorScheme {
    Map,          ///< as map_server images: white free, black occupied, grey unknown
    HighContrast, ///< for projectors and low vision: pure white, pure black, saturated unknown
    Costmap,      ///< RViz costmap-like: dark free space, a blue-to-red ramp, magenta lethal
};

QString toString(ColorScheme scheme);
std::optional<ColorScheme> colorSchemeFromString(const QString& text);

/// The colour of every byte value of a cell (index = uint8_t(cell)), so drawing is one lookup per cell.
std::array<QRgb, 256> cellPalette(ColorScheme scheme);

/// The cells of `cells` (in grid coordinates, row 0 at the bottom) as an image, one pixel per cell,
/// top row first; the part outside the grid is left transparent.
QImage renderGridRegion(const OccupancyGrid& grid, const QRect& cells, const std::array<QRgb, 256>& palette);

} // namespace waymark
