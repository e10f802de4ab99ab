#include "topology_overlay_item.h"

#include <QPainter>

namespace waymark {

TopologyOverlayItem::TopologyOverlayItem(QGraphicsItem* parent)
    : QGraphicsItem(parent) {
    setZValue(5);
}

void TopologyOverlayItem::setPaths(std::vector<QPolygonF> reachable, std::vector<QLineF> unreachable) {
    prepareGeometryChange();
    m_reachable = std::move(reachable);
    m_unreachable = std::move(unreachable);
    QRectF bounds;
    for (const QPolygonF& p : m_reachable)
        bounds = bounds.united(p.boundingRect());
    for (const QLineF& l : m_unreachable)
        bounds = bounds.united(QRectF(l.p1(), l.p2()).normalized());
    m_bounds = bounds.adjusted(-2, -2, 2, 2);
    update();
}

void TopologyOverlayItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    painter->setRenderHint(QPainter::Antialiasing);
    QPen reachable(QColor(0, 150, 80, 170), 2.0);
    reachable.setCosmetic(true);
    painter->setPen(reachable);
    for (const QPolygonF& p : m_reachable)
        painter->drawPolyline(p);
    QPen unreachable(QColor(210, 30, 30, 200), 2.0, Qt::DashLine);
    unreachable.setCosmetic(true);
    painter->setPen(unreachable);
    for (const QLineF& l : m_unreachable)
        painter->drawLine(l);
}

} // namespace waymark
