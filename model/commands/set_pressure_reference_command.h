#pragma once

#include "../document.h"

#include <QUndoCommand>

#include <optional>

namespace waymark {

/// Sets, replaces or clears the project's pressure reference.
class SetPressureReferenceCommand : public QUndoCommand {
public:
    SetPressureReferenceCommand(Document* document, std::optional<PressureReference> oldReference,
                                std::optional<PressureReference> newReference,
                                QUndoCommand* parent = nullptr);

    void redo() override;
    void undo() override;

private:
    Document* m_document;
    std::optional<PressureReference> m_old;
    std::optional<PressureReference> m_new;
};

} // namespace waymark
