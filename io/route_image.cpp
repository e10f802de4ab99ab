#include "route_image.h"

#include <QPainterPath>

namespace waymark {

QColor routeColor() {
    return QColor(0, 160, 60);
}

QImage renderRouteLeg(const Project& project, const LocalMap& map, const RouteLeg& leg,
                      const MapImageOptions& options) {
    QImage image = renderAnnotatedMap(project, map, options);
    if (image.isNull() || leg.path.empty())
        return image;
    // The renderer scales the grid uniformly, so the scale is the image's width per cell.
    const QTransform toImage = mapToImageTransform(*map.grid, double(image.width()) / map.grid->width());
    QPainterPath line;
    line.moveTo(toImage.map(QPointF(leg.path.front().x, leg.path.front().y)));
    for (std::size_t i = 1; i < leg.path.size(); ++i)
        line.lineTo(toImage.map(QPointF(leg.path[i].x, leg.path[i].y)));
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setBrush(Qt::NoBrush);
    painter.setPen(QPen(Qt::white, 8, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter.drawPath(line);
    painter.setPen(QPen(routeColor(), 5, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    painter.drawPath(line);
    const QPointF start = line.elementAt(0), end = line.currentPosition();
    painter.setBrush(Qt::white);
    painter.drawEllipse(start, 7, 7);
    painter.setBrush(routeColor());
    painter.drawEllipse(end, 7, 7);
    return image;
}

} // namespace waymark
