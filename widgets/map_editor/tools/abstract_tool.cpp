#include "abstract_tool.h"

#include "../annotation_item.h"
#include "../map_scene.h"
#include "../map_view.h"

#include <QLineF>

namespace waymark {

AbstractTool::AbstractTool(const QString& name, const QKeySequence& shortcut, QObject* parent)
    : QObject(parent)
    , m_name(name)
    , m_shortcut(shortcut) {}

void AbstractTool::activate(MapView* view) {
    if (view)
        view->viewport()->setCursor(cursor());
}

void AbstractTool::deactivate(MapView*) {}
void AbstractTool::mousePressed(MapView*, QMouseEvent*) {}
void AbstractTool::mouseMoved(MapView*, QMouseEvent*) {}
void AbstractTool::mouseReleased(MapView*, QMouseEvent*) {}
bool AbstractTool::keyPressed(MapView*, QKeyEvent*) {
    return false;
}

AnnotationItem* AbstractTool::annotationAt(MapView* view, const QPoint& viewPos) {
    for (QGraphicsItem* item : view->items(viewPos))
        if (auto* annotation = dynamic_cast<AnnotationItem*>(item))
            return annotation;
    return nullptr;
}

AnnotationItem* AbstractTool::handleAt(MapView* view, const QPoint& viewPos) {
    const MapScene* scene = view->mapScene();
    for (AnnotationItem* item : scene->annotationItems()) {
        if (!item->isHighlighted())
            continue;
        const QPointF handle = QPointF(view->mapFromScene(item->pos())) + item->handleOffset();
        if (QLineF(handle, QPointF(viewPos)).length() <= AnnotationItem::kHandleRadiusPx + 4)
            return item;
    }
    return nullptr;
}

} // namespace waymark
