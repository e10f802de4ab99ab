#pragma once

#include "grid_image.h"

#include "model/project.h"

#include <QImage>
#include <QPainter>
#include <QTransform>

namespace waymark {

struct MapImageOptions {
    ColorScheme scheme = ColorScheme::Map;
    int longestSidePx =
        1600; ///< small maps are enlarged by whole pixels per cell up to this, large ones reduced
    bool annotations = true;
    bool legend = true;
};

/// The scale renderAnnotatedMap draws `grid` at: whole pixels per cell up to `longestSidePx`, or less.
double mapImagePixelsPerCell(const OccupancyGrid& grid, int longestSidePx);

/// Map-frame metres -> image pixels for a grid drawn at `pixelsPerCell` (image row 0 at the top).
QTransform mapToImageTransform(const OccupancyGrid& grid, double pixelsPerCell);

/// Draws a POI as an arrow along its heading (radians, image frame counter-clockwise) with its name.
void drawPoiMarker(QPainter& painter, const QPointF& at, double headingRad, const QString& label);
/// Draws a switching node as a tag square turned by its heading, with "tag N" beside it.
void drawSwitchingNodeMarker(QPainter& painter, const QPointF& at, double headingRad, int tagId);

/// The grid of `map` with its annotations: the image `waymark export` writes.
QImage renderAnnotatedMap(const Project& project, const LocalMap& map, const MapImageOptions& options = {});

} // namespace waymark
