#include "pressure_map_image.h"

#include <QFont>
#include <QFontMetricsF>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <array>
#include <cmath>

namespace waymark {

QRgb viridis(double u) {
    // Nine stops of matplotlib's viridis, linearly interpolated.
    static constexpr std::array<std::array<int, 3>, 9> stops{{{68, 1, 84},
                                                              {71, 44, 122},
                                                              {59, 81, 139},
                                                              {44, 113, 142},
                                                              {33, 144, 141},
                                                              {39, 173, 129},
                                                              {92, 200, 99},
                                                              {170, 220, 50},
                                                              {253, 231, 37}}};
    u = std::clamp(std::isfinite(u) ? u : 0.0, 0.0, 1.0) * double(stops.size() - 1);
    const auto i = std::min(std::size_t(u), stops.size() - 2);
    const double f = u - double(i);
    auto mix = [&](int c) { return int(std::lround(stops[i][c] + f * (stops[i + 1][c] - stops[i][c]))); };
    return qRgb(mix(0), mix(1), mix(2));
}

QImage renderQuantityLayer(const QuantityGrid& grid, double opacity) {
    QImage image(grid.width, grid.height, QImage::Format_ARGB32);
    image.fill(Qt::transparent);
    const double span = grid.max > grid.min ? grid.max - grid.min : 1.0;
    const int alpha = std::clamp(int(std::lround(opacity * 255)), 0, 255);
    for (int row = 0; row < grid.height; ++row) {
        auto* line = reinterpret_cast<QRgb*>(image.scanLine(grid.height - 1 - row));
        for (int column = 0; column < grid.width; ++column) {
            const float v = grid.at(column, row);
            if (std::isnan(v))
                continue;
            const QRgb c = viridis((double(v) - grid.min) / span);
            line[column] = qRgba(qRed(c), qGreen(c), qBlue(c), alpha);
        }
    }
    return image;
}

QTransform layerToMapTransform(const QuantityGrid& grid) {
    return QTransform(grid.cellM, 0, 0, -grid.cellM, grid.originX, grid.originY + grid.height * grid.cellM);
}

namespace {

void drawColourLegend(QPainter& painter, const QuantityGrid& grid, MapQuantity quantity, const QSize& size) {
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPixelSize(13);
    painter.setFont(font);
    const bool pressure = quantity == MapQuantity::Pressure;
    const QString title = pressure ? QStringLiteral("pressure, hPa") : QStringLiteral("temperature, °C");
    const int decimals = pressure ? 3 : 2;
    const double barH = std::min(220.0, size.height() * 0.5);
    const QRectF box(size.width() - 150, 8, 142, barH + 50);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(255, 255, 255, 230));
    painter.drawRoundedRect(box, 4, 4);
    painter.setPen(Qt::black);
    painter.drawText(QPointF(box.left() + 8, box.top() + 18), title);
    const QRectF bar(box.left() + 10, box.top() + 28, 18, barH);
    for (int y = 0; y < int(barH); ++y) {
        painter.setPen(QColor(viridis(1.0 - y / barH)));
        painter.drawLine(QPointF(bar.left(), bar.top() + y), QPointF(bar.right(), bar.top() + y));
    }
    painter.setPen(Qt::black);
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(bar);
    for (int k = 0; k <= 4; ++k) {
        const double u = k / 4.0;
        const double y = bar.bottom() - u * barH;
        painter.drawLine(QPointF(bar.right(), y), QPointF(bar.right() + 4, y));
        painter.drawText(QPointF(bar.right() + 8, y + 4),
                         QString::number(grid.min + u * (grid.max - grid.min), 'f', decimals));
    }
}

} // namespace

QImage renderPressureMap(const Project& project, const LocalMap& map, const PressureMap& layer,
                         const Trajectory& path, MapQuantity quantity,
                         const PressureMapImageOptions& options) {
    QImage image = renderAnnotatedMap(project, map, options.map);
    if (image.isNull())
        return image;
    const OccupancyGrid& grid = *map.grid;
    const QTransform toImage =
        mapToImageTransform(grid, mapImagePixelsPerCell(grid, options.map.longestSidePx));
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.save();
    painter.setTransform(layerToMapTransform(layer.grid) * toImage);
    painter.setRenderHint(QPainter::SmoothPixmapTransform, false);
    painter.drawImage(QPointF(0, 0), renderQuantityLayer(layer.grid, options.opacity));
    painter.restore();
    if (options.path) {
        QPainterPath line;
        const std::vector<StampedPose>& poses = path.samples();
        for (std::size_t i = 0; i < poses.size(); ++i) {
            const QPointF p = toImage.map(QPointF(poses[i].position.x(), poses[i].position.y()));
            if (i == 0)
                line.moveTo(p);
            else
                line.lineTo(p);
        }
        painter.setPen(QPen(QColor(255, 255, 255, 200), 1.2));
        painter.setBrush(Qt::NoBrush);
        painter.drawPath(line);
    }
    if (options.candidates) {
        QFont font(QStringLiteral("DejaVu Sans"));
        font.setPixelSize(13);
        font.setBold(true);
        painter.setFont(font);
        for (std::size_t k = 0; k < layer.candidates.size(); ++k) {
            const ElevatorCandidate& c = layer.candidates[k];
            const QPointF at = toImage.map(QPointF(c.x, c.y));
            painter.setPen(QPen(QColor(230, 0, 160), 3));
            painter.setBrush(Qt::NoBrush);
            painter.drawEllipse(at, 11, 11);
            painter.drawText(at + QPointF(14, -8),
                             QStringLiteral("elevator? %1 (%2 ride%3)")
                                 .arg(k + 1)
                                 .arg(c.rides.size())
                                 .arg(c.rides.size() == 1 ? QString() : QStringLiteral("s")));
        }
    }
    if (layer.grid.cellsWithValue > 0)
        drawColourLegend(painter, layer.grid, quantity, image.size());
    painter.end();
    return image;
}

} // namespace waymark
