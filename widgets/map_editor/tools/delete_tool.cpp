#include "delete_tool.h"

#include "annotation_editing.h"
#include "tool_icons.h"

#include "../annotation_item.h"
#include "../map_scene.h"
#include "../map_view.h"

#include <QMouseEvent>

namespace waymark {

DeleteTool::DeleteTool(QObject* parent)
    : AbstractTool(QStringLiteral("Delete"), QKeySequence(Qt::Key_D), parent) {}

QIcon DeleteTool::icon() const {
    return toolIcon(ToolIcon::Delete);
}

QString DeleteTool::statusTip() const {
    return QStringLiteral("Delete: click a POI or switching node to remove it");
}

void DeleteTool::mouseReleased(MapView* view, QMouseEvent* event) {
    if (event->button() != Qt::LeftButton)
        return;
    if (AnnotationItem* item = annotationAt(view, event->position().toPoint())) {
        const ObjectRef ref = item->ref();
        removeAnnotations(view->mapScene()->document(), view->mapScene()->mapId(), {ref});
    }
}

} // namespace waymark
