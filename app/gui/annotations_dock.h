#pragma once

#include "widgets/map_editor/selection_model.h"

#include <QDockWidget>
#include <QPointer>

class QComboBox;
class QLineEdit;
class QListWidget;
class QTableView;
class QTimer;

namespace waymark {

class AnnotationsFilter;
class LiveTopology;
class AnnotationsModel;

/// All POIs and switching nodes of the project in a filterable, sortable table, and the project's
/// problems below it. Double-clicking a row or a problem jumps to the object on its map.
class AnnotationsDock : public QDockWidget {
    Q_OBJECT

public:
    explicit AnnotationsDock(SelectionModel* selection, QWidget* parent = nullptr);

    void setDocument(Document* document);
    /// Adds the topology's problems (unreachable pairs, nodes a robot cannot stand on) to the list.
    void setTopology(LiveTopology* topology);
    QTableView* table() const { return m_table; }
    QLineEdit* filterEdit() const { return m_filter; }
    QListWidget* problems() const { return m_problems; }
    /// Re-checks the project now rather than after the usual short delay.
    void checkNow();

Q_SIGNALS:
    /// The user asked to see an object: on `mapId` when it is known.
    void activated(const waymark::ObjectRef& ref, const QString& mapId);

private:
    void tableSelectionChanged();
    void selectionModelChanged();

    Document* m_document = nullptr;
    QPointer<LiveTopology> m_topology;
    SelectionModel* m_selection;
    AnnotationsModel* m_model;
    AnnotationsFilter* m_proxy;
    QLineEdit* m_filter;
    QComboBox* m_kind;
    QTableView* m_table;
    QListWidget* m_problems;
    QTimer* m_checkTimer;
    bool m_syncing = false;
};

} // namespace waymark
