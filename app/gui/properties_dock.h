#pragma once

#include "widgets/map_editor/selection_model.h"

#include <QDockWidget>
#include <QHash>

#include <optional>

class QFormLayout;
class QLabel;
class QVBoxLayout;

namespace waymark {

class PoseEditor;

/// Edits the fields of the selected object (or of the map or floor picked in the tree). Every change
/// goes through Document::setProperty / setPlacement, so it is undoable like any other edit.
class PropertiesDock : public QDockWidget {
    Q_OBJECT

public:
    explicit PropertiesDock(SelectionModel* selection, QWidget* parent = nullptr);

    void setDocument(Document* document);
    /// The editor of a property of the shown object, if there is one (tests drive it).
    QWidget* editor(Property property) const { return m_editors.value(int(property)); }
    PoseEditor* placementEditor(const QString& mapId) const { return m_placementEditors.value(mapId); }
    /// Drops what was typed and not yet committed: every field shows the project's value again.
    void revertFields();

Q_SIGNALS:
    /// Enter or Escape in a field: the keys go back to the map (single-key tools are not typed here).
    void editingDone();

protected:
    void keyPressEvent(QKeyEvent* event) override;

private:
    void rebuild();
    void refreshValues();
    void onDocumentChanged(const Change& change);
    QWidget* createEditor(Property property);
    void showValue(Property property, const QVariant& value);
    void commit(Property property, const QVariant& value);
    /// A red frame and the reason as the tooltip, or neither.
    void markProblem(QWidget* editor, const std::optional<QString>& problem);

    Document* m_document = nullptr;
    SelectionModel* m_selection;
    std::optional<ObjectRef> m_shown;
    QWidget* m_body = nullptr;
    QVBoxLayout* m_bodyLayout = nullptr;
    QLabel* m_title = nullptr;
    QLabel* m_message = nullptr;
    QHash<int, QWidget*> m_editors;
    QHash<QString, PoseEditor*> m_placementEditors;
};

} // namespace waymark
