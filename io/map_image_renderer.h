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

/// The font of the names drawn beside markers.
QFont markerLabelFont();
/// The light box a marker's label is drawn on, its top-left at (0, 0).
QRectF markerLabelBox(const QString& text);
/// Where the text's baseline starts in that box.
QPointF markerLabelBaseline(const QString& text);
/// Draws a marker's label in `box` (a markerLabelBox moved where the caller placed it).
void drawMarkerLabel(QPainter& painter, const QRectF& box, const QString& text, const QColor& color);
inline const QColor kPoiLabelColor{0, 70, 140};
inline const QColor kSwitchingNodeLabelColor{160, 70, 0};

/// A POI's arrow along its heading (radians, image frame counter-clockwise), without its name.
void drawPoiSymbol(QPainter& painter, const QPointF& at, double headingRad);
/// A switching node's tag square turned by its heading, without its label.
void drawSwitchingNodeSymbol(QPainter& painter, const QPointF& at, double headingRad);
/// Draws a POI as an arrow along its heading (radians, image frame counter-clockwise) with its name.
void drawPoiMarker(QPainter& painter, const QPointF& at, double headingRad, const QString& label);
/// Draws a switching node as a tag square turned by its heading, with "tag N" beside it.
void drawSwitchingNodeMarker(QPainter& painter, const QPointF& at, double headingRad, int tagId);

/// The grid of `map` with its annotations: the image `waymark export` writes.
QImage renderAnnotatedMap(const Project& project, const LocalMap& map, const MapImageOptions& options = {});

} // namespace waymark
