#pragma once

#include "../document.h"

#include <QUndoCommand>
#include <QVariant>

namespace waymark {

/// Changes one property of one object: rename, move, rotate, assign to a floor, edit any field.
class SetPropertyCommand : public QUndoCommand {
public:
    SetPropertyCommand(Document* document, ObjectKind kind, QString id, Property property, QVariant oldValue,
                       QVariant newValue, QUndoCommand* parent = nullptr);

    void redo() override;
    void undo() override;

private:
    Document* m_document;
    ObjectKind m_kind;
    QString m_id;
    Property m_property;
    QVariant m_oldValue;
    QVariant m_newValue;
};

} // namespace waymark
