#pragma once

#include "model/document.h"

#include <QList>
#include <QObject>

#include <optional>

namespace waymark {

/// A project object by kind and id: what a selection holds.
struct ObjectRef {
    ObjectKind kind = ObjectKind::Poi;
    QString id;
    friend bool operator==(const ObjectRef&, const ObjectRef&) = default;
};

/// What the user has selected: annotations on the open map (several at once), and the object the
/// Properties dock shows — the last selected annotation, else the map or floor last picked elsewhere.
/// Removed objects leave the selection by themselves.
class SelectionModel : public QObject {
    Q_OBJECT

public:
    explicit SelectionModel(QObject* parent = nullptr);

    void setDocument(Document* document);

    const QList<ObjectRef>& selected() const { return m_selected; }
    bool isSelected(const ObjectRef& ref) const { return m_selected.contains(ref); }
    void setSelection(const QList<ObjectRef>& refs);
    void add(const ObjectRef& ref);
    void toggle(const ObjectRef& ref);
    void clear();

    /// A map or floor chosen outside the map view (the tree), shown when no annotation is selected.
    void setCurrent(const std::optional<ObjectRef>& ref);
    /// What the Properties dock shows.
    std::optional<ObjectRef> shown() const;

Q_SIGNALS:
    void selectionChanged();
    void shownChanged();

private:
    void forget(const ObjectRef& ref);

    Document* m_document = nullptr;
    QList<ObjectRef> m_selected;
    std::optional<ObjectRef> m_current;
};

} // namespace waymark
