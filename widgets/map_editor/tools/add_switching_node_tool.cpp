#include "add_switching_node_tool.h"

#include "tag_id_dialog.h"
#include "tool_icons.h"

#include "../map_scene.h"
#include "../map_view.h"

#include <QMouseEvent>

namespace waymark {

AddSwitchingNodeTool::AddSwitchingNodeTool(QObject* parent)
    : AbstractTool(QStringLiteral("Add switching node"), QKeySequence(Qt::Key_T), parent)
    , m_chooser(&TagIdDialog::choose) {}

QIcon AddSwitchingNodeTool::icon() const {
    return toolIcon(ToolIcon::AddSwitchingNode);
}

QString AddSwitchingNodeTool::statusTip() const {
    return QStringLiteral(
        "Add switching node: click where the ceiling tag is; choose a new tag id or one already "
        "placed on a neighbouring map");
}

void AddSwitchingNodeTool::mouseReleased(MapView* view, QMouseEvent* event) {
    if (event->button() != Qt::LeftButton)
        return;
    MapScene* scene = view->mapScene();
    const QPointF scenePos = view->mapToScene(event->position().toPoint());
    if (!scene->cellValueAt(scenePos)) {
        Q_EMIT statusMessage(QStringLiteral("Place switching nodes inside the map"));
        return;
    }
    Document* document = scene->document();
    const auto choice = m_chooser(view, document->project(), scene->mapId());
    if (!choice)
        return;
    const Point2D p = scene->toMap(scenePos);
    const Pose2D pose{p.x, p.y, scene->toMapHeading(0.0)};
    QString nodeId = choice->existingNodeId;
    if (nodeId.isEmpty()) {
        SwitchingNode node;
        node.id = document->newId(ObjectKind::SwitchingNode);
        node.tagId = choice->newTagId;
        node.placements.insert(scene->mapId(), pose);
        nodeId = node.id;
        document->addSwitchingNode(node);
    } else {
        document->setPlacement(nodeId, scene->mapId(), pose);
    }
    scene->selection()->setSelection({{ObjectKind::SwitchingNode, nodeId}});
}

} // namespace waymark
