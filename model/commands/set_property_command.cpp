#include "set_property_command.h"

namespace waymark {

namespace {
QString objectLabel(const Project& project, ObjectKind kind, const QString& id) {
    const auto name = readProperty(project, kind, id, Property::Name);
    const QString text = name ? name->toString() : QString();
    return text.isEmpty() ? id : text;
}
} // namespace

SetPropertyCommand::SetPropertyCommand(Document* document, ObjectKind kind, QString id, Property property,
                                       QVariant oldValue, QVariant newValue, QUndoCommand* parent)
    : QUndoCommand(parent)
    , m_document(document)
    , m_kind(kind)
    , m_id(std::move(id))
    , m_property(property)
    , m_oldValue(std::move(oldValue))
    , m_newValue(std::move(newValue)) {
    const QString label = objectLabel(document->project(), kind, m_id);
    switch (property) {
    case Property::Name:
        setText(QStringLiteral("Rename %1 “%2” to “%3”").arg(toString(kind), label, m_newValue.toString()));
        break;
    case Property::Pose:
        setText(QStringLiteral("Move %1 “%2”").arg(toString(kind), label));
        break;
    case Property::FloorId:
        setText(QStringLiteral("Assign %1 “%2” to a floor").arg(toString(kind), label));
        break;
    default:
        setText(QStringLiteral("Change %1 of %2 “%3”")
                    .arg(displayName(property).toLower(), toString(kind), label));
    }
}

void SetPropertyCommand::redo() {
    m_document->applyProperty(m_kind, m_id, m_property, m_newValue);
}

void SetPropertyCommand::undo() {
    m_document->applyProperty(m_kind, m_id, m_property, m_oldValue);
}

} // namespace waymark
