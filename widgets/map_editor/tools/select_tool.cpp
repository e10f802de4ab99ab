#include "select_tool.h"

#include "annotation_editing.h"
#include "tool_icons.h"

#include "../annotation_item.h"
#include "../map_scene.h"
#include "../map_view.h"

#include <QGraphicsRectItem>
#include <QKeyEvent>
#include <QMouseEvent>

namespace waymark {

SelectTool::SelectTool(QObject* parent)
    : AbstractTool(QStringLiteral("Select"), QKeySequence(Qt::Key_S), parent) {}

QIcon SelectTool::icon() const {
    return toolIcon(ToolIcon::Select);
}

QString SelectTool::statusTip() const {
    return QStringLiteral(
        "Select: click, shift-click or drag a rectangle; drag to move, drag the handle to turn "
        "(shift snaps to 15°); arrow keys nudge");
}

void SelectTool::deactivate(MapView*) {
    m_move.cancel();
    m_rotate.cancel();
    delete m_rubberBand;
    m_rubberBand = nullptr;
    m_pressed = false;
}

void SelectTool::mousePressed(MapView* view, QMouseEvent* event) {
    if (event->button() != Qt::LeftButton)
        return;
    MapScene* scene = view->mapScene();
    const QPoint pos = event->position().toPoint();
    const bool shift = event->modifiers() & Qt::ShiftModifier;
    m_pressScene = view->mapToScene(pos);
    m_pressed = true;

    if (AnnotationItem* handle = handleAt(view, pos)) {
        m_rotate.begin(scene, handle->ref());
        return;
    }
    if (AnnotationItem* item = annotationAt(view, pos)) {
        SelectionModel* selection = scene->selection();
        if (shift) {
            selection->toggle(item->ref());
            return;
        }
        if (!selection->isSelected(item->ref()))
            selection->setSelection({item->ref()});
        m_move.begin(scene, m_pressScene, selection->selected());
        return;
    }
    if (!shift)
        scene->selection()->clear();
    m_rubberBand = scene->addRect(QRectF(m_pressScene, m_pressScene));
    QPen pen(QColor(0, 120, 215), 1, Qt::DashLine);
    pen.setCosmetic(true);
    m_rubberBand->setPen(pen);
    m_rubberBand->setBrush(QColor(0, 120, 215, 40));
    m_rubberBand->setZValue(100);
}

void SelectTool::mouseMoved(MapView* view, QMouseEvent* event) {
    if (!m_pressed)
        return;
    const QPointF scenePos = view->mapToScene(event->position().toPoint());
    if (m_rotate.active())
        m_rotate.update(scenePos, event->modifiers() & Qt::ShiftModifier);
    else if (m_move.active())
        m_move.update(scenePos);
    else if (m_rubberBand)
        m_rubberBand->setRect(QRectF(m_pressScene, scenePos).normalized());
}

void SelectTool::mouseReleased(MapView* view, QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !m_pressed)
        return;
    m_pressed = false;
    const QPointF scenePos = view->mapToScene(event->position().toPoint());
    if (m_rotate.active())
        m_rotate.finish(scenePos, event->modifiers() & Qt::ShiftModifier);
    else if (m_move.active())
        m_move.finish(scenePos);
    else if (m_rubberBand)
        finishRubberBand(view, event->modifiers() & Qt::ShiftModifier);
}

void SelectTool::finishRubberBand(MapView* view, bool additive) {
    const QRectF rect = m_rubberBand->rect();
    delete m_rubberBand;
    m_rubberBand = nullptr;
    MapScene* scene = view->mapScene();
    QList<ObjectRef> refs = additive ? scene->selection()->selected() : QList<ObjectRef>();
    for (AnnotationItem* item : scene->annotationItems())
        if (rect.contains(item->pos()) && !refs.contains(item->ref()))
            refs << item->ref();
    scene->selection()->setSelection(refs);
}

bool SelectTool::keyPressed(MapView* view, QKeyEvent* event) {
    const int step = event->modifiers() & Qt::ShiftModifier ? 10 : 1;
    switch (event->key()) {
    case Qt::Key_Left:
        return nudgeSelection(view->mapScene(), -step, 0);
    case Qt::Key_Right:
        return nudgeSelection(view->mapScene(), step, 0);
    case Qt::Key_Up:
        return nudgeSelection(view->mapScene(), 0, step);
    case Qt::Key_Down:
        return nudgeSelection(view->mapScene(), 0, -step);
    case Qt::Key_Escape:
        m_move.cancel();
        m_rotate.cancel();
        view->mapScene()->selection()->clear();
        return true;
    default:
        return false;
    }
}

} // namespace waymark
