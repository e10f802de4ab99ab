#include "selection_model.h"

namespace waymark {

SelectionModel::SelectionModel(QObject* parent)
    : QObject(parent) {}

void SelectionModel::setDocument(Document* document) {
    if (m_document)
        disconnect(m_document, nullptr, this, nullptr);
    m_document = document;
    m_selected.clear();
    m_current.reset();
    if (m_document)
        connect(m_document, &Document::changed, this, [this](const Change& change) {
            if (change.type == Change::Type::Removed)
                forget({change.kind, change.id});
        });
    Q_EMIT selectionChanged();
    Q_EMIT shownChanged();
}

void SelectionModel::setSelection(const QList<ObjectRef>& refs) {
    if (refs == m_selected)
        return;
    const auto before = shown();
    m_selected = refs;
    Q_EMIT selectionChanged();
    if (shown() != before)
        Q_EMIT shownChanged();
}

void SelectionModel::add(const ObjectRef& ref) {
    if (isSelected(ref))
        return;
    QList<ObjectRef> refs = m_selected;
    refs << ref;
    setSelection(refs);
}

void SelectionModel::toggle(const ObjectRef& ref) {
    QList<ObjectRef> refs = m_selected;
    if (!refs.removeOne(ref))
        refs << ref;
    setSelection(refs);
}

void SelectionModel::clear() {
    setSelection({});
}

void SelectionModel::setCurrent(const std::optional<ObjectRef>& ref) {
    if (ref == m_current)
        return;
    const auto before = shown();
    m_current = ref;
    if (shown() != before)
        Q_EMIT shownChanged();
}

std::optional<ObjectRef> SelectionModel::shown() const {
    if (!m_selected.isEmpty())
        return m_selected.last();
    return m_current;
}

void SelectionModel::forget(const ObjectRef& ref) {
    if (m_current == ref)
        setCurrent(std::nullopt);
    if (isSelected(ref)) {
        QList<ObjectRef> refs = m_selected;
        refs.removeAll(ref);
        setSelection(refs);
    }
}

} // namespace waymark
