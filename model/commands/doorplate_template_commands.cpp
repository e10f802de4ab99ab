#include "doorplate_template_commands.h"

#include "command_ids.h"

namespace waymark {

AddDoorplateTemplateCommand::AddDoorplateTemplateCommand(Document* document, DoorplateTemplate t, int index,
                                                         QUndoCommand* parent)
    : QUndoCommand(parent)
    , m_document(document)
    , m_template(std::move(t))
    , m_index(index) {
    setText(QStringLiteral("Add doorplate template “%1”").arg(m_template.name));
}

void AddDoorplateTemplateCommand::redo() {
    m_document->applyDoorplateTemplate(m_template.id, m_template, m_index);
}

void AddDoorplateTemplateCommand::undo() {
    m_document->applyDoorplateTemplate(m_template.id, std::nullopt);
}

RemoveDoorplateTemplateCommand::RemoveDoorplateTemplateCommand(Document* document, QString id,
                                                               QUndoCommand* parent)
    : QUndoCommand(parent)
    , m_document(document)
    , m_id(std::move(id)) {
    const DoorplateTemplate* t = findDoorplateTemplate(document->project().doorplateTemplates, m_id);
    setText(QStringLiteral("Remove doorplate template “%1”").arg(t ? t->name : m_id));
}

void RemoveDoorplateTemplateCommand::redo() {
    const auto& list = m_document->project().doorplateTemplates;
    for (std::size_t i = 0; i < list.size(); ++i)
        if (list[i].id == m_id) {
            m_removed = list[i];
            m_index = m_document->applyDoorplateTemplate(m_id, std::nullopt);
            return;
        }
}

void RemoveDoorplateTemplateCommand::undo() {
    if (m_removed) {
        m_document->applyDoorplateTemplate(m_id, *m_removed, m_index);
        m_removed.reset();
    }
}

EditDoorplateTemplateCommand::EditDoorplateTemplateCommand(Document* document, DoorplateTemplate before,
                                                           DoorplateTemplate after, QString what,
                                                           QUndoCommand* parent)
    : QUndoCommand(parent)
    , m_document(document)
    , m_before(std::move(before))
    , m_after(std::move(after))
    , m_what(std::move(what)) {
    setText(m_what.isEmpty()
                ? QStringLiteral("Edit doorplate template “%1”").arg(m_before.name)
                : QStringLiteral("Change %1 of doorplate template “%2”").arg(m_what, m_before.name));
}

void EditDoorplateTemplateCommand::redo() {
    m_document->applyDoorplateTemplate(m_after.id, m_after);
}

void EditDoorplateTemplateCommand::undo() {
    m_document->applyDoorplateTemplate(m_before.id, m_before);
}

int EditDoorplateTemplateCommand::id() const {
    return m_what.isEmpty() ? -1 : EditDoorplateTemplateCommandId;
}

bool EditDoorplateTemplateCommand::mergeWith(const QUndoCommand* other) {
    const auto* next = static_cast<const EditDoorplateTemplateCommand*>(other);
    if (next->m_after.id != m_after.id || next->m_what != m_what)
        return false;
    m_after = next->m_after;
    setObsolete(m_after == m_before);
    return true;
}

bool isDoorplateTemplateStep(const QUndoCommand* command) {
    if (!command)
        return false;
    if (dynamic_cast<const AddDoorplateTemplateCommand*>(command) ||
        dynamic_cast<const RemoveDoorplateTemplateCommand*>(command) ||
        dynamic_cast<const EditDoorplateTemplateCommand*>(command))
        return true;
    if (command->childCount() == 0)
        return false;
    for (int i = 0; i < command->childCount(); ++i)
        if (!isDoorplateTemplateStep(command->child(i)))
            return false;
    return true;
}

} // namespace waymark
