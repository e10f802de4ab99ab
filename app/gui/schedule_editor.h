#pragma once

#include "model/document.h"

#include <QDialog>

class QDoubleSpinBox;
class QLineEdit;
class QListWidget;
class QTableWidget;
class QTreeWidget;
class QTreeWidgetItem;
class QLabel;

namespace waymark {

/// The project's edge-cost schedules, edited instead of the project file: per schedule its time windows
/// (weekdays, from, to, multiplier) and the maps and connectors it applies to. Every change is one undo
/// step through the document (Document::setSchedule, the Schedule property), and the dialog follows undo.
class ScheduleEditor : public QDialog {
    Q_OBJECT

public:
    enum Column { FirstDay = 0, From = 7, To, Multiplier, ColumnCount };

    explicit ScheduleEditor(Document* document, QWidget* parent = nullptr);

    QListWidget* schedules() const { return m_list; }
    QTableWidget* windows() const { return m_windows; }
    /// The maps and connectors, checkable: checked ones use the current schedule.
    QTreeWidget* assignments() const { return m_assigned; }
    QLineEdit* nameField() const { return m_name; }
    QString currentId() const;
    void selectSchedule(const QString& id);
    /// Adds a schedule (one window, weekdays 9–10 h, ×2) and selects it; returns its id.
    QString addSchedule();
    void removeCurrent();
    void addWindow();
    void removeWindow(int row);

private:
    void rebuildList();
    void showCurrent();
    /// The current schedule as the table shows it.
    EdgeCostSchedule fromTable() const;
    void commit(const QString& what);

    Document* m_document;
    QListWidget* m_list;
    QLineEdit* m_name;
    QTableWidget* m_windows;
    QTreeWidget* m_assigned;
    QLabel* m_problem;
    bool m_filling = false;
    bool m_rebuildQueued = false;
};

} // namespace waymark
