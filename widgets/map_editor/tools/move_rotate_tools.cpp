#include "move_rotate_tools.h"

#include "annotation_editing.h"
#include "tool_icons.h"

#include "../annotation_item.h"
#include "../map_scene.h"
#include "../map_view.h"

#include <QKeyEvent>
#include <QMouseEvent>

namespace waymark {

MoveTool::MoveTool(QObject* parent)
    : AbstractTool(QStringLiteral("Move"), QKeySequence(Qt::Key_M), parent) {}

QIcon MoveTool::icon() const {
    return toolIcon(ToolIcon::Move);
}

QString MoveTool::statusTip() const {
    return QStringLiteral("Move: drag an annotation; arrow keys nudge the selection by a cell (shift: ten)");
}

void MoveTool::deactivate(MapView*) {
    m_drag.cancel();
}

void MoveTool::mousePressed(MapView* view, QMouseEvent* event) {
    if (event->button() != Qt::LeftButton)
        return;
    AnnotationItem* item = annotationAt(view, event->position().toPoint());
    if (!item)
        return;
    MapScene* scene = view->mapScene();
    SelectionModel* selection = scene->selection();
    if (!selection->isSelected(item->ref()))
        selection->setSelection({item->ref()});
    m_drag.begin(scene, view->mapToScene(event->position().toPoint()), selection->selected());
}

void MoveTool::mouseMoved(MapView* view, QMouseEvent* event) {
    m_drag.update(view->mapToScene(event->position().toPoint()));
}

void MoveTool::mouseReleased(MapView* view, QMouseEvent* event) {
    if (event->button() == Qt::LeftButton)
        m_drag.finish(view->mapToScene(event->position().toPoint()));
}

bool MoveTool::keyPressed(MapView* view, QKeyEvent* event) {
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
    default:
        return false;
    }
}

RotateTool::RotateTool(QObject* parent)
    : AbstractTool(QStringLiteral("Rotate"), QKeySequence(Qt::Key_R), parent) {}

QIcon RotateTool::icon() const {
    return toolIcon(ToolIcon::Rotate);
}

QString RotateTool::statusTip() const {
    return QStringLiteral(
        "Rotate: press on an annotation and drag towards the new heading; shift snaps to 15°");
}

void RotateTool::deactivate(MapView*) {
    m_drag.cancel();
}

void RotateTool::mousePressed(MapView* view, QMouseEvent* event) {
    if (event->button() != Qt::LeftButton)
        return;
    if (AnnotationItem* item = annotationAt(view, event->position().toPoint())) {
        view->mapScene()->selection()->setSelection({item->ref()});
        m_drag.begin(view->mapScene(), item->ref());
    }
}

void RotateTool::mouseMoved(MapView* view, QMouseEvent* event) {
    m_drag.update(view->mapToScene(event->position().toPoint()), event->modifiers() & Qt::ShiftModifier);
}

void RotateTool::mouseReleased(MapView* view, QMouseEvent* event) {
    if (event->button() == Qt::LeftButton)
        m_drag.finish(view->mapToScene(event->position().toPoint()), event->modifiers() & Qt::ShiftModifier);
}

} // namespace waymark
