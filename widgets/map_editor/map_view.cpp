#include "map_view.h"

#include "grid_layer_item.h"
#include "map_scene.h"
#include "robot_layer_item.h"
#include "tools/abstract_tool.h"
#include "tools/annotation_editing.h"
#include "tools/tool_manager.h"

#include <QContextMenuEvent>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QPainter>
#include <QScrollBar>
#include <QWheelEvent>

#include <cmath>

namespace waymark {

MapView::MapView(QWidget* parent)
    : QGraphicsView(parent) {
    setRenderHint(QPainter::Antialiasing);
    setViewportUpdateMode(QGraphicsView::SmartViewportUpdate);
    setTransformationAnchor(QGraphicsView::NoAnchor);
    setResizeAnchor(QGraphicsView::AnchorViewCenter);
    setDragMode(QGraphicsView::NoDrag);
    setMouseTracking(true);
    setBackgroundBrush(QColor(70, 74, 80));
    setFocusPolicy(Qt::StrongFocus);
    // The grid layer caches its own tiles; caching the whole background would copy the map per frame.
    setCacheMode(QGraphicsView::CacheNone);
    setOptimizationFlag(QGraphicsView::DontSavePainterState);
    connect(horizontalScrollBar(), &QScrollBar::valueChanged, this, &MapView::updateAnnotationDetail);
    connect(verticalScrollBar(), &QScrollBar::valueChanged, this, &MapView::updateAnnotationDetail);
    connect(this, &MapView::zoomChanged, this, &MapView::updateAnnotationDetail);
}

void MapView::updateAnnotationDetail() {
    MapScene* s = mapScene();
    if (!s)
        return;
    const QRectF visible = mapToScene(viewport()->rect()).boundingRect();
    int inView = 0;
    for (QGraphicsItem* item : s->items(visible, Qt::IntersectsItemBoundingRect, Qt::AscendingOrder))
        inView += item->flags().testFlag(QGraphicsItem::ItemIgnoresTransformations);
    s->setCompactAnnotations(inView > kMaxLabelledAnnotations);
}

void MapView::setMapScene(MapScene* scene) {
    setScene(scene);
    if (scene)
        fitMap();
    updateAnnotationDetail();
    viewport()->update();
}

MapScene* MapView::mapScene() const {
    return static_cast<MapScene*>(scene());
}

void MapView::setToolManager(ToolManager* tools) {
    m_tools = tools;
}

double MapView::pixelsPerCell() const {
    return transform().m11();
}

double MapView::minPixelsPerCell() const {
    const MapScene* s = mapScene();
    if (!s || !s->gridLayer())
        return 0.01;
    const QRectF map = s->gridLayer()->boundingRect();
    return 0.5 * std::min(viewport()->width() / map.width(), viewport()->height() / map.height());
}

void MapView::zoomBy(double factor, const QPoint& viewPos) {
    const double current = pixelsPerCell();
    const double target = std::clamp(current * factor, minPixelsPerCell(), kMaxPixelsPerCell);
    if (target == current || current <= 0)
        return;
    m_keepFitted = false;
    const QPointF anchor = mapToScene(viewPos);
    const double f = target / current;
    scale(f, f);
    // Keep the anchor under the cursor.
    const QPointF moved = mapFromScene(anchor);
    horizontalScrollBar()->setValue(horizontalScrollBar()->value() +
                                    int(std::lround(moved.x() - viewPos.x())));
    verticalScrollBar()->setValue(verticalScrollBar()->value() + int(std::lround(moved.y() - viewPos.y())));
    Q_EMIT zoomChanged(pixelsPerCell());
}

void MapView::zoomIn() {
    zoomBy(1.25, viewport()->rect().center());
}

void MapView::zoomOut() {
    zoomBy(0.8, viewport()->rect().center());
}

void MapView::fitMap() {
    const MapScene* s = mapScene();
    if (!s)
        return;
    const QRectF target = s->gridLayer() ? s->gridLayer()->boundingRect() : s->sceneRect();
    fitInView(target.adjusted(-8, -8, 8, 8), Qt::KeepAspectRatio);
    m_keepFitted = true;
    Q_EMIT zoomChanged(pixelsPerCell());
}

void MapView::resizeEvent(QResizeEvent* event) {
    QGraphicsView::resizeEvent(event);
    if (m_keepFitted)
        fitMap();
}

void MapView::centerOnMapPoint(const Point2D& p) {
    if (const MapScene* s = mapScene()) {
        m_keepFitted = false;
        centerOn(s->toScene(p));
    }
}

void MapView::wheelEvent(QWheelEvent* event) {
    const double notches = event->angleDelta().y() / 120.0;
    if (notches != 0)
        zoomBy(std::pow(1.2, notches), event->position().toPoint());
    event->accept();
}

void MapView::mousePressEvent(QMouseEvent* event) {
    if (event->button() == Qt::MiddleButton || (m_spaceHeld && event->button() == Qt::LeftButton)) {
        m_panFrom = event->position().toPoint();
        viewport()->setCursor(Qt::ClosedHandCursor);
        event->accept();
        return;
    }
    if (m_tools && m_tools->activeTool() && mapScene())
        m_tools->activeTool()->mousePressed(this, event);
}

void MapView::mouseMoveEvent(QMouseEvent* event) {
    const QPoint pos = event->position().toPoint();
    if (m_panFrom) {
        const QPoint delta = pos - *m_panFrom;
        m_panFrom = pos;
        m_keepFitted = false;
        horizontalScrollBar()->setValue(horizontalScrollBar()->value() - delta.x());
        verticalScrollBar()->setValue(verticalScrollBar()->value() - delta.y());
        event->accept();
        return;
    }
    reportCursor(pos);
    if (m_tools && m_tools->activeTool() && mapScene())
        m_tools->activeTool()->mouseMoved(this, event);
}

void MapView::mouseReleaseEvent(QMouseEvent* event) {
    if (m_panFrom) {
        m_panFrom.reset();
        viewport()->setCursor(m_spaceHeld ? Qt::OpenHandCursor : Qt::ArrowCursor);
        event->accept();
        return;
    }
    if (m_tools && m_tools->activeTool() && mapScene())
        m_tools->activeTool()->mouseReleased(this, event);
}

void MapView::keyPressEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
        m_spaceHeld = true;
        viewport()->setCursor(Qt::OpenHandCursor);
        event->accept();
        return;
    }
    if (m_tools && m_tools->activeTool() && mapScene() && m_tools->activeTool()->keyPressed(this, event))
        return;
    // Reached when no shortcut took the key first (the window's Delete action normally does).
    if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) && mapScene() &&
        !mapScene()->selection()->selected().isEmpty()) {
        removeAnnotations(mapScene()->document(), mapScene()->mapId(), mapScene()->selection()->selected());
        event->accept();
        return;
    }
    QGraphicsView::keyPressEvent(event);
}

void MapView::keyReleaseEvent(QKeyEvent* event) {
    if (event->key() == Qt::Key_Space && !event->isAutoRepeat()) {
        m_spaceHeld = false;
        viewport()->setCursor(Qt::ArrowCursor);
    }
    QGraphicsView::keyReleaseEvent(event);
}

void MapView::leaveEvent(QEvent* event) {
    Q_EMIT cursorMoved(QString());
    QGraphicsView::leaveEvent(event);
}

void MapView::paintEvent(QPaintEvent* event) {
    if (scene()) {
        QGraphicsView::paintEvent(event);
        return;
    }
    // No map open (a new or empty project, or one that failed to open): say what to do, on the
    // background a map would have.
    QPainter painter(viewport());
    painter.fillRect(viewport()->rect(), backgroundBrush());
    QFont font = painter.font();
    font.setPixelSize(15);
    painter.setFont(font);
    painter.setPen(QColor(235, 238, 242));
    painter.drawText(viewport()->rect().adjusted(24, 24, -24, -24), Qt::AlignCenter | Qt::TextWordWrap,
                     tr("No map open.\n\nImport a ROS map with File → Import Map… (Ctrl+I), open a project "
                        "(Ctrl+O), or drop a map .yaml or a .waymark project here."));
}

void MapView::contextMenuEvent(QContextMenuEvent* event) {
    const MapScene* s = mapScene();
    const RobotMarker* nearest = nullptr;
    double best = kRobotHitRadius;
    if (s)
        for (const RobotMarker& r : s->robots()) {
            const QPointF at = mapFromScene(s->toScene({r.pose.x, r.pose.y}));
            if (const double d = std::hypot(at.x() - event->pos().x(), at.y() - event->pos().y());
                d <= best) {
                best = d;
                nearest = &r;
            }
        }
    if (!nearest) {
        QGraphicsView::contextMenuEvent(event);
        return;
    }
    event->accept();
    Q_EMIT robotMenuRequested(nearest->id, event->globalPos());
}

void MapView::reportCursor(const QPoint& viewPos) {
    const MapScene* s = mapScene();
    if (!s || !s->map() || !s->map()->grid)
        return;
    const QPointF scenePos = mapToScene(viewPos);
    const Point2D p = s->toMap(scenePos);
    const auto cell = s->map()->grid->cellAt(p);
    QString text = QStringLiteral("x %1 m, y %2 m").arg(p.x, 0, 'f', 2).arg(p.y, 0, 'f', 2);
    if (cell) {
        const int v = s->map()->grid->at(cell->col, cell->row);
        const QString value = v == OccupancyGrid::Free       ? QStringLiteral("free")
                              : v == OccupancyGrid::Occupied ? QStringLiteral("occupied")
                              : v < 0 || v > 100             ? QStringLiteral("unknown")
                                                             : QStringLiteral("%1 %").arg(v);
        text += QStringLiteral("   cell %1, %2 (%3)").arg(cell->col).arg(cell->row).arg(value);
    }
    Q_EMIT cursorMoved(text);
}

void MapView::drawForeground(QPainter* painter, const QRectF&) {
    const MapScene* s = mapScene();
    if (!s || !s->gridLayer())
        return;
    // A scale bar of a round length, about a fifth of the view wide, in the lower left corner.
    const double metresPerPixel = s->resolution() / pixelsPerCell();
    const double wanted = metresPerPixel * viewport()->width() / 5.0;
    const double magnitude = std::pow(10.0, std::floor(std::log10(wanted)));
    double metres = magnitude;
    for (double step : {1.0, 2.0, 5.0, 10.0})
        if (step * magnitude <= wanted)
            metres = step * magnitude;
    const double px = metres / metresPerPixel;

    painter->save();
    painter->resetTransform();
    painter->setRenderHint(QPainter::Antialiasing);
    const QPointF origin(16, viewport()->height() - 18);
    painter->setPen(Qt::NoPen);
    painter->setBrush(QColor(255, 255, 255, 210));
    QFont font(QStringLiteral("DejaVu Sans"));
    font.setPixelSize(12);
    painter->setFont(font);
    const QString label =
        metres >= 1.0 ? QStringLiteral("%1 m").arg(metres) : QStringLiteral("%1 cm").arg(metres * 100);
    const double labelWidth = painter->fontMetrics().horizontalAdvance(label);
    painter->drawRoundedRect(QRectF(origin.x() - 8, origin.y() - 16, px + labelWidth + 26, 28), 4, 4);
    painter->setPen(QPen(Qt::black, 3));
    painter->drawLine(origin, origin + QPointF(px, 0));
    painter->setPen(QPen(Qt::black, 1.5));
    painter->drawLine(origin + QPointF(0, -6), origin + QPointF(0, 6));
    painter->drawLine(origin + QPointF(px, -6), origin + QPointF(px, 6));
    painter->drawText(origin + QPointF(px + 8, 4), label);
    painter->restore();
}

} // namespace waymark
