#pragma once

#include "../document.h"

#include <QUndoCommand>

#include <optional>

namespace waymark {

/// Adds, replaces or removes one edge-cost schedule. Successive edits of the same schedule and the same
/// `what` merge, so that stepping a multiplier from 1.5 to 3 is one undo step.
class SetScheduleCommand : public QUndoCommand {
public:
    SetScheduleCommand(Document* document, QString id, std::optional<EdgeCostSchedule> before,
                       std::optional<EdgeCostSchedule> after, int index, QString what,
                       QUndoCommand* parent = nullptr);

    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    Document* m_document;
    QString m_id;
    std::optional<EdgeCostSchedule> m_before;
    std::optional<EdgeCostSchedule> m_after;
    int m_index;
    QString m_what;
};

} // namespace waymark
