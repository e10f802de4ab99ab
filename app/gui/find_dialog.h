#pragma once

#include "model/project_search.h"
#include "widgets/map_editor/selection_model.h"

#include <QDialog>

#include <vector>

class QLineEdit;
class QListWidget;
class QListWidgetItem;
class QTabWidget;
class QTreeWidget;
class QTreeWidgetItem;

namespace waymark {

class LiveSession;

/// "Find anything" (Ctrl+K): POIs, maps, floors, switching nodes, connectors and live robots by name,
/// room, department, tag or id as one types, Enter jumps to the best; and the building's directory —
/// floor, department, room — of every POI.
class FindDialog : public QDialog {
    Q_OBJECT

public:
    FindDialog(Document* document, LiveSession* live, QWidget* parent = nullptr);

    /// Re-reads the project and the robots, empties the query and focuses it (each time it is opened).
    void reset();
    QLineEdit* query() const { return m_query; }
    QListWidget* results() const { return m_results; }
    QTreeWidget* directory() const { return m_directory; }

Q_SIGNALS:
    void objectChosen(const waymark::ObjectRef& ref);
    void robotChosen(const QString& robotId);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    void refresh();
    void fillDirectory();
    void choose(QListWidgetItem* item);
    void chooseInDirectory(QTreeWidgetItem* item);

    Document* m_document;
    LiveSession* m_live;
    std::vector<SearchEntry> m_entries;
    QLineEdit* m_query;
    QTabWidget* m_tabs;
    QListWidget* m_results;
    QTreeWidget* m_directory;
};

} // namespace waymark
