#pragma once

#include "../document.h"

#include <QUndoCommand>

#include <optional>

namespace waymark {

/// Adds a doorplate template; undo removes it again.
class AddDoorplateTemplateCommand : public QUndoCommand {
public:
    AddDoorplateTemplateCommand(Document* document, DoorplateTemplate t, int index,
                                QUndoCommand* parent = nullptr);

    void redo() override;
    void undo() override;

private:
    Document* m_document;
    DoorplateTemplate m_template;
    int m_index;
};

/// Removes a doorplate template, owning it until undo puts it back at its old place.
class RemoveDoorplateTemplateCommand : public QUndoCommand {
public:
    RemoveDoorplateTemplateCommand(Document* document, QString id, QUndoCommand* parent = nullptr);

    void redo() override;
    void undo() override;

private:
    Document* m_document;
    QString m_id;
    int m_index = 0;
    std::optional<DoorplateTemplate> m_removed;
};

/// Replaces a template by an edited copy. Successive edits of the same template and the same `what`
/// merge, so that a spin box dragged from 30 to 45 mm is one undo step.
class EditDoorplateTemplateCommand : public QUndoCommand {
public:
    EditDoorplateTemplateCommand(Document* document, DoorplateTemplate before, DoorplateTemplate after,
                                 QString what, QUndoCommand* parent = nullptr);

    void redo() override;
    void undo() override;
    int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    Document* m_document;
    DoorplateTemplate m_before;
    DoorplateTemplate m_after;
    QString m_what;
};

/// Whether an undo step only changes doorplate templates (one of the commands above, or a macro of
/// them): what the doorplate designer's own undo may take back.
bool isDoorplateTemplateStep(const QUndoCommand* command);

} // namespace waymark
