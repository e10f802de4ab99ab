#include "map_image_renderer.h"

#include <QFont>
#include <QFontMetricsF>
#include <QPainterPath>

#include <algorithm>
#include <cmath>

namespace waymark {

namespace {

// Marker sizes in pixels, whatever the map's scale, so labels stay legible on large and small maps.
constexpr double kPoiLengthPx = 22.0;
constexpr double kTagSidePx = 18.0;

/// Draws a label with its baseline starting at `anchor`, as exported images have always placed them.
void drawLabel(QPainter& painter, const QPointF& anchor, const QString& text, const QColor& color) {
    const QRectF box = markerLabelBox(text);
    drawMarkerLabel(painter, box.translated(anchor - markerLabelBaseline(text)), text, color);
}

double niceScaleBarLength(double metresPerPixel, double maxPixels) {
    const double maxMetres = metresPerPixel * maxPixels;
    double best = 1.0;
    for (double m : {0.5, 1.0, 2.0, 5.0, 10.0, 20.0, 50.0, 100.0, 200.0, 500.0})
        if (m <= maxMetres)
            best = m;
    return best;
}

void drawLegend(QPainter& painter, const LocalMap& map, const OccupancyGrid& grid, double pixelsPerCell) {
    const double metresPerPixel = grid.resolution() / pixelsPerCell;
    const double barMetres = niceScaleBarLength(metresPerPixel, 160);
    const double barPx = barMetres / metresPerPixel;

    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPixelSize(14);
    painter.setFont(font);
    const QString title = QStringLiteral("%1 (%2) — %3 × %4 cells, %5 m/cell")
                              .arg(map.name, map.id)
                              .arg(grid.width())
                              .arg(grid.height())
                              .arg(grid.resolution());
    const QFontMetricsF metrics(font);
    const double w = std::max(metrics.horizontalAdvance(title), barPx + 60) + 16;
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(255, 255, 255, 225));
    painter.drawRoundedRect(QRectF(8, 8, w, 52), 4, 4);
    painter.setPen(Qt::black);
    painter.drawText(QPointF(16, 27), title);
    painter.setPen(QPen(Qt::black, 3));
    painter.drawLine(QPointF(16, 44), QPointF(16 + barPx, 44));
    painter.setPen(QPen(Qt::black, 1.5));
    painter.drawLine(QPointF(16, 38), QPointF(16, 50));
    painter.drawLine(QPointF(16 + barPx, 38), QPointF(16 + barPx, 50));
    painter.drawText(QPointF(24 + barPx, 49), QStringLiteral("%1 m").arg(barMetres));
}

} // namespace

QFont markerLabelFont() {
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPixelSize(13);
    font.setBold(true);
    return font;
}

QRectF markerLabelBox(const QString& text) {
    const QRectF ink = QFontMetricsF(markerLabelFont()).boundingRect(text);
    return QRectF(0, 0, ink.width() + 6, ink.height() + 2);
}

QPointF markerLabelBaseline(const QString& text) {
    const QRectF ink = QFontMetricsF(markerLabelFont()).boundingRect(text);
    return QPointF(3, 1) - ink.topLeft();
}

void drawMarkerLabel(QPainter& painter, const QRectF& box, const QString& text, const QColor& color) {
    painter.setFont(markerLabelFont());
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(255, 255, 255, 215));
    painter.drawRoundedRect(box, 3, 3);
    painter.setPen(color);
    painter.drawText(box.topLeft() + markerLabelBaseline(text), text);
}

double mapImagePixelsPerCell(const OccupancyGrid& grid, int longestSidePx) {
    const int longest = std::max(grid.width(), grid.height());
    if (longest < longestSidePx)
        return std::max(1, longestSidePx / longest);
    if (longest > longestSidePx)
        return double(longestSidePx) / longest;
    return 1.0;
}

QTransform mapToImageTransform(const OccupancyGrid& grid, double pixelsPerCell) {
    // map frame -> grid cells (undo the origin pose, divide by resolution) -> image (flip y).
    const Pose2D& o = grid.origin();
    QTransform toGrid;
    toGrid.rotate(-o.theta * 180.0 / std::numbers::pi);
    toGrid.translate(-o.x, -o.y);
    QTransform cellsToImage(pixelsPerCell / grid.resolution(), 0, 0, -pixelsPerCell / grid.resolution(), 0,
                            grid.height() * pixelsPerCell);
    return toGrid * cellsToImage;
}

void drawPoiSymbol(QPainter& painter, const QPointF& at, double headingRad) {
    painter.save();
    painter.translate(at);
    painter.rotate(-headingRad * 180.0 / std::numbers::pi); // image y points down
    QPainterPath arrow;
    arrow.moveTo(kPoiLengthPx, 0);
    arrow.lineTo(kPoiLengthPx * 0.45, -kPoiLengthPx * 0.32);
    arrow.lineTo(kPoiLengthPx * 0.45, -kPoiLengthPx * 0.1);
    arrow.lineTo(0, -kPoiLengthPx * 0.1);
    arrow.lineTo(0, kPoiLengthPx * 0.1);
    arrow.lineTo(kPoiLengthPx * 0.45, kPoiLengthPx * 0.1);
    arrow.lineTo(kPoiLengthPx * 0.45, kPoiLengthPx * 0.32);
    arrow.closeSubpath();
    painter.setPen(QPen(Qt::white, 1.5));
    painter.setBrush(QColor(0, 122, 204));
    painter.drawPath(arrow);
    painter.setBrush(QColor(214, 39, 40));
    painter.drawEllipse(QPointF(0, 0), 5.5, 5.5);
    painter.restore();
}

void drawPoiMarker(QPainter& painter, const QPointF& at, double headingRad, const QString& label) {
    drawPoiSymbol(painter, at, headingRad);
    drawLabel(painter, at + QPointF(10, -10), label, kPoiLabelColor);
}

void drawSwitchingNodeSymbol(QPainter& painter, const QPointF& at, double headingRad) {
    painter.save();
    painter.translate(at);
    painter.rotate(-headingRad * 180.0 / std::numbers::pi);
    const double s = kTagSidePx;
    painter.setPen(QPen(QColor(230, 120, 0), 2));
    painter.setBrush(Qt::black);
    painter.drawRect(QRectF(-s / 2, -s / 2, s, s));
    painter.setPen(Qt::NoPen);
    painter.setBrush(Qt::white);
    painter.drawRect(QRectF(-s / 4, -s / 4, s / 4, s / 4));
    painter.drawRect(QRectF(0, 0, s / 4, s / 4));
    painter.setPen(QPen(QColor(230, 120, 0), 2));
    painter.drawLine(QPointF(0, 0), QPointF(s * 0.9, 0)); // heading tick
    painter.restore();
}

void drawSwitchingNodeMarker(QPainter& painter, const QPointF& at, double headingRad, int tagId) {
    drawSwitchingNodeSymbol(painter, at, headingRad);
    drawLabel(painter, at + QPointF(12, 18), QStringLiteral("tag %1").arg(tagId), kSwitchingNodeLabelColor);
}

QImage renderAnnotatedMap(const Project& project, const LocalMap& map, const MapImageOptions& options) {
    if (!map.grid || map.grid->isEmpty())
        return {};
    const OccupancyGrid& grid = *map.grid;
    const double pixelsPerCell = mapImagePixelsPerCell(grid, options.longestSidePx);

    const QImage cells =
        renderGridRegion(grid, QRect(0, 0, grid.width(), grid.height()), cellPalette(options.scheme));
    const QSize size(std::max(1, int(std::lround(grid.width() * pixelsPerCell))),
                     std::max(1, int(std::lround(grid.height() * pixelsPerCell))));
    QImage image = cells
                       .scaled(size, Qt::IgnoreAspectRatio,
                               pixelsPerCell < 1.0 ? Qt::SmoothTransformation : Qt::FastTransformation)
                       .convertToFormat(QImage::Format_ARGB32_Premultiplied);

    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    const QTransform toImage = mapToImageTransform(grid, pixelsPerCell);
    if (options.annotations) {
        // Headings rotate with the map origin's yaw as positions do.
        for (const SwitchingNode* node : project.switchingNodesOnMap(map.id)) {
            const Pose2D p = node->placements.value(map.id);
            drawSwitchingNodeMarker(painter, toImage.map(QPointF(p.x, p.y)), p.theta - grid.origin().theta,
                                    node->tagId);
        }
        for (const Poi* poi : project.poisOnMap(map.id))
            drawPoiMarker(painter, toImage.map(QPointF(poi->pose.x, poi->pose.y)),
                          poi->pose.theta - grid.origin().theta, poi->name);
    }
    if (options.legend)
        drawLegend(painter, map, grid, pixelsPerCell);
    painter.end();
    return image;
}

} // namespace waymark
