#include "plate_picker.h"

#include <QSignalBlocker>

#include <functional>

namespace waymark {

namespace {
constexpr int kIdRole = Qt::UserRole;
constexpr int kFloorRole = Qt::UserRole + 1;

void forEachLeaf(QTreeWidgetItem* item, const std::function<void(QTreeWidgetItem*)>& f) {
    if (item->childCount() == 0 && !item->data(0, kIdRole).toString().isEmpty())
        f(item);
    for (int i = 0; i < item->childCount(); ++i)
        forEachLeaf(item->child(i), f);
}
} // namespace

PlatePicker::PlatePicker(QWidget* parent)
    : QTreeWidget(parent) {
    setHeaderHidden(true);
    connect(this, &QTreeWidget::itemChanged, this,
            [this](QTreeWidgetItem*, int) { Q_EMIT checkedChanged(); });
    connect(this, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem* item, int) {
        const QString id = item->data(0, kIdRole).toString();
        if (!id.isEmpty())
            Q_EMIT itemActivated(id);
    });
}

QTreeWidgetItem* PlatePicker::addLeaf(QTreeWidgetItem* parent, const QString& id, const QString& label) {
    auto* leaf = new QTreeWidgetItem(parent, {label});
    leaf->setData(0, kIdRole, id);
    leaf->setFlags(leaf->flags() | Qt::ItemIsUserCheckable);
    leaf->setCheckState(0, Qt::Unchecked);
    m_order << id;
    return leaf;
}

void PlatePicker::setProject(const Project& project, Items items) {
    const QStringList wasChecked = checkedIds();
    const QStringList known = m_items == items ? m_order : QStringList();
    {
        const QSignalBlocker blocker(this);
        rebuild(project, items);
        // What was ticked stays ticked; what is new is ticked.
        for (int i = 0; i < topLevelItemCount(); ++i)
            forEachLeaf(topLevelItem(i), [&](QTreeWidgetItem* leaf) {
                const QString id = leaf->data(0, kIdRole).toString();
                leaf->setCheckState(0, wasChecked.contains(id) || !known.contains(id) ? Qt::Checked
                                                                                      : Qt::Unchecked);
            });
    }
    Q_EMIT checkedChanged();
}

void PlatePicker::rebuild(const Project& project, Items items) {
    clear();
    m_order.clear();
    m_items = items;

    auto floorItem = [&](const QString& floorId, const QString& name) {
        auto* item = new QTreeWidgetItem(this, {name});
        item->setData(0, kFloorRole, floorId);
        item->setFlags(item->flags() | Qt::ItemIsUserCheckable | Qt::ItemIsAutoTristate);
        return item;
    };
    std::vector<std::pair<QString, QString>> floors;
    for (const Floor* f : project.floorsByOrder())
        floors.emplace_back(f->id, f->name.isEmpty() ? f->id : f->name);
    floors.emplace_back(QString(), tr("No floor"));
    for (const auto& [floorId, floorName] : floors) {
        QTreeWidgetItem* floor = nullptr;
        for (const LocalMap& map : project.maps) {
            if (map.floorId != floorId)
                continue;
            QTreeWidgetItem* mapItem = nullptr;
            auto parentFor = [&] {
                if (!floor)
                    floor = floorItem(floorId, floorName);
                if (!mapItem) {
                    mapItem = new QTreeWidgetItem(floor, {map.name.isEmpty() ? map.id : map.name});
                    mapItem->setFlags(mapItem->flags() | Qt::ItemIsUserCheckable | Qt::ItemIsAutoTristate);
                }
                return mapItem;
            };
            if (items == Items::Pois) {
                for (const Poi* poi : project.poisOnMap(map.id))
                    addLeaf(parentFor(), poi->id,
                            poi->room.isEmpty() ? poi->name : poi->room + QStringLiteral("  ") + poi->name);
            } else {
                // A switching node is on several maps; it is listed under the first one that covers it.
                for (const SwitchingNode* node : project.switchingNodesOnMap(map.id))
                    if (node->placements.firstKey() == map.id)
                        addLeaf(parentFor(), node->id, tr("tag %1  %2").arg(node->tagId).arg(node->name));
            }
        }
    }
    QTreeWidgetItem* unplaced = nullptr;
    if (items == Items::SwitchingNodes)
        for (const SwitchingNode& node : project.switchingNodes)
            if (node.placements.isEmpty()) {
                if (!unplaced)
                    unplaced = floorItem(QString(), tr("Not placed"));
                addLeaf(unplaced, node.id, tr("tag %1  %2").arg(node.tagId).arg(node.name));
            }
    expandAll();
}

QStringList PlatePicker::checkedIds() const {
    QStringList checked;
    for (int i = 0; i < topLevelItemCount(); ++i)
        forEachLeaf(topLevelItem(i), [&](QTreeWidgetItem* leaf) {
            if (leaf->checkState(0) == Qt::Checked)
                checked << leaf->data(0, kIdRole).toString();
        });
    QStringList ordered;
    for (const QString& id : m_order)
        if (checked.contains(id))
            ordered << id;
    return ordered;
}

void PlatePicker::setChecked(const QStringList& ids) {
    {
        const QSignalBlocker blocker(this);
        for (int i = 0; i < topLevelItemCount(); ++i)
            forEachLeaf(topLevelItem(i), [&](QTreeWidgetItem* leaf) {
                leaf->setCheckState(0, ids.contains(leaf->data(0, kIdRole).toString()) ? Qt::Checked
                                                                                       : Qt::Unchecked);
            });
    }
    Q_EMIT checkedChanged();
}

void PlatePicker::checkAll(bool checked) {
    setChecked(checked ? m_order : QStringList());
}

void PlatePicker::checkFloor(const QString& floorId) {
    QStringList ids;
    for (int i = 0; i < topLevelItemCount(); ++i)
        if (topLevelItem(i)->data(0, kFloorRole).toString() == floorId)
            forEachLeaf(topLevelItem(i),
                        [&](QTreeWidgetItem* leaf) { ids << leaf->data(0, kIdRole).toString(); });
    setChecked(ids);
}

} // namespace waymark
