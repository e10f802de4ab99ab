#include "set_pressure_reference_command.h"

namespace waymark {

SetPressureReferenceCommand::SetPressureReferenceCommand(Document* document,
                                                         std::optional<PressureReference> oldReference,
                                                         std::optional<PressureReference> newReference,
                                                         QUndoCommand* parent)
    : QUndoCommand(parent)
    , m_document(document)
    , m_old(std::move(oldReference))
    , m_new(std::move(newReference)) {
    setText(m_new ? QStringLiteral("Set pressure reference") : QStringLiteral("Clear pressure reference"));
}

void SetPressureReferenceCommand::redo() {
    m_document->applyPressureReference(m_new);
}

void SetPressureReferenceCommand::undo() {
    m_document->applyPressureReference(m_old);
}

} // namespace waymark
