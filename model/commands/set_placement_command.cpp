#include "set_placement_command.h"

namespace waymark {

SetPlacementCommand::SetPlacementCommand(Document* document, QString nodeId, QString mapId,
                                         std::optional<Pose2D> oldPose, std::optional<Pose2D> newPose,
                                         QUndoCommand* parent)
    : QUndoCommand(parent)
    , m_document(document)
    , m_nodeId(std::move(nodeId))
    , m_mapId(std::move(mapId))
    , m_oldPose(oldPose)
    , m_newPose(newPose) {
    const SwitchingNode* node = document->project().find<SwitchingNode>(m_nodeId);
    const QString label = node ? QStringLiteral("tag %1").arg(node->tagId) : m_nodeId;
    if (!oldPose)
        setText(QStringLiteral("Place switching node %1 on map %2").arg(label, m_mapId));
    else if (!newPose)
        setText(QStringLiteral("Remove switching node %1 from map %2").arg(label, m_mapId));
    else
        setText(QStringLiteral("Move switching node %1 on map %2").arg(label, m_mapId));
}

void SetPlacementCommand::redo() {
    m_document->applyPlacement(m_nodeId, m_mapId, m_newPose);
}

void SetPlacementCommand::undo() {
    m_document->applyPlacement(m_nodeId, m_mapId, m_oldPose);
}

} // namespace waymark
