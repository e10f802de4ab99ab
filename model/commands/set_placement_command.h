#pragma once

#include "../document.h"

#include <QUndoCommand>

#include <optional>

namespace waymark {

/// Places, moves, turns or removes a switching node's placement on one local map.
class SetPlacementCommand : public QUndoCommand {
public:
    SetPlacementCommand(Document* document, QString nodeId, QString mapId, std::optional<Pose2D> oldPose,
                        std::optional<Pose2D> newPose, QUndoCommand* parent = nullptr);

    void redo() override;
    void undo() override;

private:
    Document* m_document;
    QString m_nodeId;
    QString m_mapId;
    std::optional<Pose2D> m_oldPose;
    std::optional<Pose2D> m_newPose;
};

} // namespace waymark
