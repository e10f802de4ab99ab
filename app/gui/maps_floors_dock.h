#pragma once

#include "widgets/map_editor/selection_model.h"

#include <QDockWidget>
#include <QTreeWidget>

namespace waymark {

/// The floors (top floor first) with their local maps; maps not on a floor sit under "Not assigned".
/// Dropping maps on a floor assigns them to it, through the undo stack.
class MapsFloorsTree : public QTreeWidget {
    Q_OBJECT

public:
    enum Role { KindRole = Qt::UserRole + 1, IdRole };

    explicit MapsFloorsTree(QWidget* parent = nullptr);

    QTreeWidgetItem* itemFor(ObjectKind kind, const QString& id) const;
    /// Asks for the selected maps to be assigned to a floor (what a drop does).
    void assignSelectedMaps(const QString& floorId);

Q_SIGNALS:
    void assignRequested(const QStringList& mapIds, const QString& floorId);

protected:
    void dropEvent(QDropEvent* event) override;
    void dragMoveEvent(QDragMoveEvent* event) override;

private:
    QTreeWidgetItem* floorItemAt(const QPoint& pos) const;
};

class MapsFloorsDock : public QDockWidget {
    Q_OBJECT

public:
    explicit MapsFloorsDock(SelectionModel* selection, QWidget* parent = nullptr);

    void setDocument(Document* document);
    /// Marks the map the view shows.
    void setOpenMap(const QString& mapId);
    MapsFloorsTree* tree() const { return m_tree; }

Q_SIGNALS:
    void mapActivated(const QString& mapId);
    void importMapRequested();

private:
    void rebuild();
    void addFloor();
    void removeSelected();

    Document* m_document = nullptr;
    SelectionModel* m_selection;
    MapsFloorsTree* m_tree;
    QString m_openMap;
};

} // namespace waymark
