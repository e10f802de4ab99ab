#include "set_schedule_command.h"

#include "command_ids.h"

namespace waymark {

SetScheduleCommand::SetScheduleCommand(Document* document, QString id, std::optional<EdgeCostSchedule> before,
                                       std::optional<EdgeCostSchedule> after, int index, QString what,
                                       QUndoCommand* parent)
    : QUndoCommand(parent)
    , m_document(document)
    , m_id(std::move(id))
    , m_before(std::move(before))
    , m_after(std::move(after))
    , m_index(index)
    , m_what(std::move(what)) {
    const QString name = m_after ? m_after->name : m_before ? m_before->name : m_id;
    if (!m_before)
        setText(QStringLiteral("Add schedule “%1”").arg(name));
    else if (!m_after)
        setText(QStringLiteral("Remove schedule “%1”").arg(name));
    else
        setText(m_what.isEmpty() ? QStringLiteral("Edit schedule “%1”").arg(name)
                                 : QStringLiteral("Change %1 of schedule “%2”").arg(m_what, name));
}

void SetScheduleCommand::redo() {
    m_index = m_document->applySchedule(m_id, m_after, m_index);
}

void SetScheduleCommand::undo() {
    m_index = m_document->applySchedule(m_id, m_before, m_index);
}

int SetScheduleCommand::id() const {
    return SetScheduleCommandId;
}

bool SetScheduleCommand::mergeWith(const QUndoCommand* other) {
    const auto* next = static_cast<const SetScheduleCommand*>(other);
    if (next->m_id != m_id || next->m_what != m_what || m_what.isEmpty() || !m_before || !m_after ||
        !next->m_after)
        return false;
    m_after = next->m_after;
    return true;
}

} // namespace waymark
