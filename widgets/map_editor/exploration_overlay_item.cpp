#include "exploration_overlay_item.h"

#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <cmath>

namespace waymark {

ExplorationOverlayItem::ExplorationOverlayItem(QGraphicsItem* parent)
    : QGraphicsObject(parent) {
    setZValue(6); // above the topology, below the annotations
}

void ExplorationOverlayItem::setOverlay(ExplorationOverlay overlay) {
    prepareGeometryChange();
    m_overlay = std::move(overlay);
    QRectF bounds = m_overlay.path.boundingRect();
    for (const QLineF& ray : m_overlay.rays)
        bounds = bounds.united(QRectF(ray.p1(), ray.p2()).normalized());
    for (const auto& c : m_overlay.codes)
        bounds =
            bounds.united(QRectF(c.position, c.position).adjusted(-c.radius, -c.radius, c.radius, c.radius));
    // Labels and markers are drawn in screen pixels around their points: a generous margin.
    m_bounds = bounds.adjusted(-40, -40, 40, 40);
    update();
}

void ExplorationOverlayItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) {
    painter->setRenderHint(QPainter::Antialiasing);
    const double pixel = 1.0 / std::max(1e-9, option->levelOfDetailFromTransform(painter->worldTransform()));

    QPen path(QColor(40, 110, 220, 200), 2.0);
    path.setCosmetic(true);
    painter->setPen(path);
    painter->drawPolyline(m_overlay.path);

    QPen ray(QColor(240, 150, 20, 90), 1.0);
    ray.setCosmetic(true);
    painter->setPen(ray);
    for (const QLineF& r : m_overlay.rays)
        painter->drawLine(r);

    QFont font = painter->font();
    font.setPixelSize(12);
    for (const auto& c : m_overlay.codes) {
        const QColor colour = !c.accepted ? QColor(130, 130, 130)
                              : c.marker  ? QColor(150, 60, 200)
                                          : QColor(220, 60, 30);
        QPen pen(colour, 2.0);
        pen.setCosmetic(true);
        painter->setPen(pen);
        QColor fill = colour;
        fill.setAlpha(50);
        painter->setBrush(fill);
        // The uncertainty: two standard deviations, never drawn smaller than 4 screen pixels.
        const double r = std::max(c.radius, 4 * pixel);
        painter->drawEllipse(c.position, r, r);
        painter->setBrush(Qt::NoBrush);
        const QPointF tip =
            c.position + QPointF(std::cos(c.sceneHeading), -std::sin(c.sceneHeading)) * 14 * pixel;
        painter->drawLine(c.position, tip);
        if (c.hasPoi) {
            QPen link(colour, 1.0, Qt::DashLine);
            link.setCosmetic(true);
            painter->setPen(link);
            painter->drawLine(c.position, c.poi);
        }
        painter->save();
        painter->translate(c.position);
        painter->scale(pixel, pixel);
        painter->setFont(font);
        painter->setPen(colour.darker(130));
        painter->drawText(QPointF(8, -8), c.label);
        painter->restore();
    }
}

} // namespace waymark
