#pragma once

#include "model/project.h"

#include <QStringList>
#include <QTreeWidget>

namespace waymark {

/// The POIs (or, for ceiling markers, the switching nodes) to print, by floor and map: ticking a floor
/// or a map ticks everything on it.
class PlatePicker : public QTreeWidget {
    Q_OBJECT

public:
    enum class Items { Pois, SwitchingNodes };

    explicit PlatePicker(QWidget* parent = nullptr);

    /// Rebuilds the tree from the project, keeping what was ticked (new items are ticked).
    void setProject(const Project& project, Items items);
    Items items() const { return m_items; }

    /// The ticked ids in the tree's order: floor by floor (lowest first), map by map.
    QStringList checkedIds() const;
    void setChecked(const QStringList& ids);
    void checkAll(bool checked);
    /// Ticks exactly what is on this floor (id).
    void checkFloor(const QString& floorId);

Q_SIGNALS:
    void checkedChanged();
    /// The user clicked an item: its id.
    void itemActivated(const QString& id);

private:
    void rebuild(const Project& project, Items items);
    QTreeWidgetItem* addLeaf(QTreeWidgetItem* parent, const QString& id, const QString& label);

    Items m_items = Items::Pois;
    QStringList m_order; ///< every leaf id in the tree's order
};

} // namespace waymark
