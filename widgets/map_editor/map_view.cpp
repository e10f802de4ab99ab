#include "map_view.h"

#include "annotation_item.h"
#include "grid_layer_item.h"
#include "label_placement.h"
#include "map_scene.h"
#include "robot_layer_item.h"
#include "scale_bar.h"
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
    m_labelLayout.setSingleShot(true);
    m_labelLayout.setInterval(0);
    connect(&m_labelLayout, &QTimer::timeout, this, &MapView::layoutLabels);
}

void MapView::updateAnnotationDetail() {
    MapScene* s = mapScene();
    if (!s)
        return;
    const QRectF visible = mapToScene(viewport()->rect()).boundingRect();
    int inView = 0;
    for (QGraphicsItem* item : s->items(visible, Qt::IntersectsItemBoundingRect, Qt::AscendingOrder))
        inView += item->flags().testFlag(QGraphicsItem::ItemIgnoresTransformations);
    m_compactAnnotations = inView > kMaxLabelledAnnotations;
    s->setCompactAnnotations(m_compactAnnotations);
    layoutLabels();
}

void MapView::layoutLabels() {
    m_labelLayout.stop();
    MapScene* s = mapScene();
    if (!s)
        return;
    // Markers a little outside the view take part too: their labels may reach into it.
    const QRectF near = QRectF(viewport()->rect()).adjusted(-300, -300, 300, 300);
    const QTransform toView = viewportTransform();
    std::vector<LabelRequest> requests;
    std::vector<AnnotationItem*> items;
    const auto alwaysShown = [&](const AnnotationItem* a) {
        return a->isHighlighted() || m_hoveredAnnotation == a->ref();
    };
    if (m_compactAnnotations) {
        // A crowd draws no labels but the selection's and the hovered marker's: only those take part.
        QList<ObjectRef> refs = s->selection()->selected();
        if (m_hoveredAnnotation)
            refs << *m_hoveredAnnotation;
        for (const ObjectRef& ref : std::as_const(refs))
            if (AnnotationItem* a = s->item(ref);
                a && !a->labelSize().isEmpty() && std::find(items.begin(), items.end(), a) == items.end())
                items.push_back(a);
    } else {
        // The markers near the view (a scene index query, not every marker of the map).
        for (QGraphicsItem* item : s->items(mapToScene(near.toAlignedRect()).boundingRect(),
                                            Qt::IntersectsItemBoundingRect, Qt::DescendingOrder, toView))
            if (auto* a = dynamic_cast<AnnotationItem*>(item); a && !a->labelSize().isEmpty())
                items.push_back(a);
    }
    // The same order every time, so that equal ranks do not swap places between two layouts.
    std::sort(items.begin(), items.end(), [](const AnnotationItem* a, const AnnotationItem* b) {
        return std::pair(int(a->ref().kind), a->ref().id) < std::pair(int(b->ref().kind), b->ref().id);
    });
    for (AnnotationItem* item : items) {
        const auto side = item->labelSide();
        requests.push_back({toView.map(item->pos()), item->labelSize(), item->labelClearance(),
                            item->ref().kind == ObjectKind::Poi ? 2 : 3, alwaysShown(item),
                            item->preferredLabelSide(), side ? int(*side) : -1});
    }
    RobotLayerItem* layer = s->robotLayer();
    std::vector<QString> robots;
    for (const RobotMarker& r : layer->robots()) {
        const QPointF anchor = toView.map(s->toScene({r.pose.x, r.pose.y}));
        if (r.label.isEmpty() || !near.contains(anchor))
            continue;
        const auto side = layer->labelSide(r.id);
        requests.push_back({anchor, layer->labelSize(r), RobotLayerItem::kLabelClearance, 1,
                            r.id == m_hoveredRobot, RobotLayerItem::kPreferredLabelSide,
                            side ? int(*side) : -1});
        robots.push_back(r.id);
    }
    const std::vector<int> sides = placeLabels(requests);
    const auto sideOf = [](int side) { return side < 0 ? std::nullopt : std::optional(LabelSide(side)); };
    for (std::size_t i = 0; i < items.size(); ++i)
        items[i]->setLabelSide(sideOf(sides[i]));
    QHash<QString, std::optional<LabelSide>> robotSides;
    for (std::size_t i = 0; i < robots.size(); ++i)
        robotSides.insert(robots[i], sideOf(sides[items.size() + i]));
    layer->setLabelSides(std::move(robotSides));
}

void MapView::setMapScene(MapScene* scene) {
    if (mapScene())
        disconnect(mapScene(), &MapScene::labelsChanged, &m_labelLayout, nullptr);
    m_hoveredAnnotation.reset();
    m_hoveredRobot.clear();
    setScene(scene);
    if (scene) {
        connect(scene, &MapScene::labelsChanged, &m_labelLayout, qOverload<>(&QTimer::start));
        fitMap();
    }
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
    updateHover(pos);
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
    if (m_hoveredAnnotation || !m_hoveredRobot.isEmpty()) {
        m_hoveredAnnotation.reset();
        m_hoveredRobot.clear();
        layoutLabels();
    }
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

const RobotMarker* MapView::robotAt(const QPoint& viewPos) const {
    const MapScene* s = mapScene();
    const RobotMarker* nearest = nullptr;
    double best = kRobotHitRadius;
    if (s)
        for (const RobotMarker& r : s->robots()) {
            const QPointF at = viewportTransform().map(s->toScene({r.pose.x, r.pose.y}));
            if (const double d = std::hypot(at.x() - viewPos.x(), at.y() - viewPos.y()); d <= best) {
                best = d;
                nearest = &r;
            }
        }
    return nearest;
}

void MapView::updateHover(const QPoint& viewPos) {
    std::optional<ObjectRef> annotation;
    QString robot;
    if (const RobotMarker* r = robotAt(viewPos))
        robot = r->id;
    else
        for (QGraphicsItem* item : items(viewPos))
            if (const auto* a = dynamic_cast<const AnnotationItem*>(item)) {
                annotation = a->ref();
                break;
            }
    if (annotation == m_hoveredAnnotation && robot == m_hoveredRobot)
        return;
    m_hoveredAnnotation = annotation;
    m_hoveredRobot = robot;
    layoutLabels();
}

void MapView::contextMenuEvent(QContextMenuEvent* event) {
    const RobotMarker* nearest = robotAt(event->pos());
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

ScaleBar MapView::scaleBar() const {
    const MapScene* s = mapScene();
    const double metresPerPixel = (s ? s->resolution() : 1.0) / pixelsPerCell();
    return layoutScaleBar(metresPerPixel, viewport()->width(), viewport()->height(), font());
}

void MapView::drawForeground(QPainter* painter, const QRectF&) {
    const MapScene* s = mapScene();
    if (!s || !s->gridLayer())
        return;
    painter->save();
    painter->resetTransform();
    paintScaleBar(*painter, scaleBar());
    painter->restore();
}

} // namespace waymark
