#include "tool_icons.h"

#include <QPainter>
#include <QPainterPath>
#include <QPixmap>

namespace waymark {

QIcon toolIcon(ToolIcon kind) {
    QPixmap pixmap(32, 32);
    pixmap.fill(Qt::transparent);
    QPainter p(&pixmap);
    p.setRenderHint(QPainter::Antialiasing);
    const QColor ink(40, 44, 52);
    p.setPen(QPen(ink, 2.2, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin));
    switch (kind) {
    case ToolIcon::Select: {
        QPainterPath arrow;
        arrow.moveTo(8, 4);
        arrow.lineTo(8, 26);
        arrow.lineTo(13, 21);
        arrow.lineTo(17, 29);
        arrow.lineTo(20, 27);
        arrow.lineTo(16, 19);
        arrow.lineTo(23, 19);
        arrow.closeSubpath();
        p.setBrush(Qt::white);
        p.drawPath(arrow);
        break;
    }
    case ToolIcon::Move:
        p.drawLine(16, 4, 16, 28);
        p.drawLine(4, 16, 28, 16);
        for (const QPolygonF& head : {QPolygonF{QPointF(16, 2), QPointF(12, 8), QPointF(20, 8)},
                                      QPolygonF{QPointF(16, 30), QPointF(12, 24), QPointF(20, 24)},
                                      QPolygonF{QPointF(2, 16), QPointF(8, 12), QPointF(8, 20)},
                                      QPolygonF{QPointF(30, 16), QPointF(24, 12), QPointF(24, 20)}}) {
            p.setBrush(ink);
            p.drawPolygon(head);
        }
        break;
    case ToolIcon::Rotate:
        p.setBrush(Qt::NoBrush);
        p.drawArc(QRectF(6, 6, 20, 20), 30 * 16, 280 * 16);
        p.setBrush(ink);
        p.drawPolygon(QPolygonF{QPointF(26, 4), QPointF(27, 13), QPointF(19, 10)});
        break;
    case ToolIcon::AddPoi:
        p.setBrush(QColor(0, 122, 204));
        p.drawPolygon(QPolygonF{QPointF(6, 20), QPointF(22, 20), QPointF(22, 25), QPointF(30, 16),
                                QPointF(22, 7), QPointF(22, 12), QPointF(6, 12)});
        p.setBrush(QColor(214, 39, 40));
        p.setPen(QPen(Qt::white, 1.5));
        p.drawEllipse(QPointF(8, 16), 5, 5);
        break;
    case ToolIcon::AddSwitchingNode:
        p.setPen(QPen(QColor(230, 120, 0), 2));
        p.setBrush(Qt::black);
        p.drawRect(QRectF(6, 6, 20, 20));
        p.setPen(Qt::NoPen);
        p.setBrush(Qt::white);
        p.drawRect(QRectF(11, 11, 5, 5));
        p.drawRect(QRectF(16, 16, 5, 5));
        break;
    case ToolIcon::Delete:
        p.setPen(QPen(QColor(200, 30, 30), 3.5, Qt::SolidLine, Qt::RoundCap));
        p.drawLine(8, 8, 24, 24);
        p.drawLine(24, 8, 8, 24);
        break;
    }
    return QIcon(pixmap);
}

} // namespace waymark
