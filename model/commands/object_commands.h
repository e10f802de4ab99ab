#pragma once

#include "../document.h"

#include <QUndoCommand>

#include <memory>
#include <optional>

namespace waymark {

/// Adds one object; undo removes it again by id.
template <class T> class AddObjectCommand : public QUndoCommand {
public:
    AddObjectCommand(Document* document, T object, int index, QUndoCommand* parent = nullptr)
        : QUndoCommand(parent)
        , m_document(document)
        , m_object(std::move(object))
        , m_index(index) {
        setText(QStringLiteral("Add %1").arg(toString(ObjectTraits<T>::kind)));
    }

    void redo() override { m_document->insertObject<T>(m_index, m_object); }
    void undo() override { m_document->takeObject<T>(m_object.id); }

private:
    Document* m_document;
    T m_object;
    int m_index;
};

/// Removes one object, owning it until undo puts it back at its old place.
template <class T> class RemoveObjectCommand : public QUndoCommand {
public:
    RemoveObjectCommand(Document* document, QString id, QUndoCommand* parent = nullptr)
        : QUndoCommand(parent)
        , m_document(document)
        , m_id(std::move(id)) {
        setText(QStringLiteral("Remove %1").arg(toString(ObjectTraits<T>::kind)));
    }

    void redo() override {
        if (auto taken = m_document->takeObject<T>(m_id)) {
            m_index = taken->first;
            m_object = std::move(taken->second);
        }
    }
    void undo() override {
        if (m_object) {
            m_document->insertObject<T>(m_index, *m_object);
            m_object.reset();
        }
    }

private:
    Document* m_document;
    QString m_id;
    int m_index = 0;
    std::optional<T> m_object;
};

/// The command that removes an object together with what depends on it (see Document::remove), or
/// null when there is no such object.
std::unique_ptr<QUndoCommand> makeRemoveCommand(Document* document, ObjectKind kind, const QString& id,
                                                QUndoCommand* parent = nullptr);

} // namespace waymark
