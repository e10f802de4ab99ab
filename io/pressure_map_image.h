#pragma once

#include "map_image_renderer.h"

#include "model/pressure_map.h"

#include <QImage>
#include <QRgb>

namespace waymark {

struct PressureMapImageOptions {
    MapImageOptions map;  ///< the map underneath (its legend off by default: the layer has its own)
    double opacity = 0.8; ///< of the layer over the map
    bool path = true;     ///< draw the robot's path
    bool candidates = true;
};

/// The colour of `u` in [0, 1] on the viridis scale (perceptually uniform, readable in grey).
QRgb viridis(double u);

/// The layer's cells as an image, one pixel per cell, top row first, transparent where there is no value;
/// colours span [grid.min, grid.max].
QImage renderQuantityLayer(const QuantityGrid& grid, double opacity);

/// Layer cell pixels -> map-frame metres (compose with mapToImageTransform to draw the layer on a map).
QTransform layerToMapTransform(const QuantityGrid& grid);

/// The map with the pressure or temperature layer, the path, the elevator candidates and a colour
/// legend (thesis §4.5, figures 25–27): what `waymark pressure-map` writes.
QImage renderPressureMap(const Project& project, const LocalMap& map, const PressureMap& layer,
                         const Trajectory& path, MapQuantity quantity,
                         const PressureMapImageOptions& options = {});

} // namespace waymark
