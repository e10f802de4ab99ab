#include "robot_item.h"

#include <QFont>
#include <QPainter>

#include <cmath>

namespace waymark {

QColor robotColor(RobotLook look) {
    switch (look) {
    case RobotLook::Normal:
        return QColor(20, 140, 70);
    case RobotLook::Stale:
        return QColor(150, 150, 150);
    case RobotLook::Lost:
    case RobotLook::Offline:
        return QColor(110, 110, 110);
    case RobotLook::Fatal:
        return QColor(220, 30, 30);
    }
    return Qt::black;
}

RobotItem::RobotItem(QString id, QGraphicsItem* parent)
    : QGraphicsItem(parent)
    , m_id(std::move(id)) {
    setFlag(ItemIgnoresTransformations);
    setZValue(30);
}

void RobotItem::setMarker(const RobotMarker& marker, double sceneHeading) {
    if (marker.label != m_label)
        prepareGeometryChange();
    m_label = marker.label;
    m_heading = sceneHeading;
    m_look = marker.look;
    update();
}

QRectF RobotItem::boundingRect() const {
    return QRectF(-22, -22, 44 + 10 + 8.0 * m_label.size(), 44);
}

void RobotItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    painter->setRenderHint(QPainter::Antialiasing);
    const QColor colour = robotColor(m_look);
    painter->save();
    painter->rotate(-m_heading * 180.0 / std::numbers::pi);
    // A round body with a pointed nose: the shape of a small logistics AMR from above.
    QPainterPath body;
    body.addEllipse(QPointF(0, 0), 12, 12);
    QPainterPath nose;
    nose.moveTo(19, 0);
    nose.lineTo(8, -7);
    nose.lineTo(8, 7);
    nose.closeSubpath();
    painter->setPen(QPen(Qt::white, 2));
    painter->setBrush(colour);
    painter->drawPath(body.united(nose));
    painter->setPen(QPen(Qt::white, 1.5));
    painter->drawLine(QPointF(-4, 0), QPointF(6, 0));
    painter->restore();
    if (m_look == RobotLook::Stale || m_look == RobotLook::Lost || m_look == RobotLook::Offline) {
        painter->setPen(QPen(colour, 1.5, Qt::DashLine));
        painter->setBrush(Qt::NoBrush);
        painter->drawEllipse(QPointF(0, 0), 17, 17);
    }
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPixelSize(11);
    font.setBold(true);
    painter->setFont(font);
    const QRectF text =
        painter->fontMetrics().boundingRect(m_label).translated(20, 18).adjusted(-3, -1, 3, 1);
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(255, 255, 255, 215));
    painter->drawRoundedRect(text, 3, 3);
    painter->setPen(colour.darker(130));
    painter->drawText(QPointF(20, 18), m_label);
}

} // namespace waymark
