#include "maps_floors_dock.h"

#include <QDropEvent>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QToolButton>
#include <QVBoxLayout>

namespace waymark {

MapsFloorsTree::MapsFloorsTree(QWidget* parent)
    : QTreeWidget(parent) {
    setHeaderLabels({QStringLiteral("Floor / map"), QStringLiteral("Size")});
    header()->setStretchLastSection(false);
    header()->setSectionResizeMode(0, QHeaderView::Stretch);
    header()->setSectionResizeMode(1, QHeaderView::ResizeToContents);
    setSelectionMode(QAbstractItemView::ExtendedSelection);
    setDragEnabled(true);
    setAcceptDrops(true);
    setDropIndicatorShown(true);
    setDragDropMode(QAbstractItemView::DragDrop);
    setDefaultDropAction(Qt::MoveAction);
}

QTreeWidgetItem* MapsFloorsTree::itemFor(ObjectKind kind, const QString& id) const {
    for (QTreeWidgetItemIterator it(const_cast<MapsFloorsTree*>(this)); *it; ++it)
        if (ObjectKind((*it)->data(0, KindRole).toInt()) == kind && (*it)->data(0, IdRole).toString() == id &&
            (*it)->data(0, KindRole).isValid())
            return *it;
    return nullptr;
}

QTreeWidgetItem* MapsFloorsTree::floorItemAt(const QPoint& pos) const {
    QTreeWidgetItem* item = itemAt(pos);
    if (item && item->parent())
        item = item->parent();
    return item;
}

void MapsFloorsTree::dragMoveEvent(QDragMoveEvent* event) {
    if (event->source() == this && floorItemAt(event->position().toPoint()))
        event->acceptProposedAction();
    else
        event->ignore();
}

void MapsFloorsTree::dropEvent(QDropEvent* event) {
    QTreeWidgetItem* floor = floorItemAt(event->position().toPoint());
    if (event->source() != this || !floor) {
        event->ignore();
        return;
    }
    // The document decides; the tree is rebuilt from its change signals.
    event->setDropAction(Qt::IgnoreAction);
    event->accept();
    assignSelectedMaps(floor->data(0, IdRole).toString());
}

void MapsFloorsTree::assignSelectedMaps(const QString& floorId) {
    QStringList maps;
    for (QTreeWidgetItem* item : selectedItems())
        if (item->data(0, KindRole).isValid() &&
            ObjectKind(item->data(0, KindRole).toInt()) == ObjectKind::Map)
            maps << item->data(0, IdRole).toString();
    if (!maps.isEmpty())
        Q_EMIT assignRequested(maps, floorId);
}

MapsFloorsDock::MapsFloorsDock(SelectionModel* selection, QWidget* parent)
    : QDockWidget(QStringLiteral("Maps & floors"), parent)
    , m_selection(selection)
    , m_tree(new MapsFloorsTree) {
    setObjectName(QStringLiteral("MapsFloorsDock"));
    auto* body = new QWidget;
    auto* layout = new QVBoxLayout(body);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* buttons = new QHBoxLayout;
    auto* addFloor = new QToolButton;
    addFloor->setText(QStringLiteral("Add floor"));
    auto* importMap = new QToolButton;
    importMap->setText(QStringLiteral("Import map…"));
    auto* remove = new QToolButton;
    remove->setText(QStringLiteral("Remove"));
    buttons->addWidget(addFloor);
    buttons->addWidget(importMap);
    buttons->addWidget(remove);
    buttons->addStretch();
    layout->addLayout(buttons);
    layout->addWidget(m_tree);
    setWidget(body);

    connect(addFloor, &QToolButton::clicked, this, &MapsFloorsDock::addFloor);
    connect(importMap, &QToolButton::clicked, this, &MapsFloorsDock::importMapRequested);
    connect(remove, &QToolButton::clicked, this, &MapsFloorsDock::removeSelected);
    connect(m_tree, &MapsFloorsTree::assignRequested, this,
            [this](const QStringList& maps, const QString& floorId) {
                if (!m_document)
                    return;
                m_document->undoStack()->beginMacro(
                    QStringLiteral("Assign %1 map(s) to a floor").arg(maps.size()));
                for (const QString& id : maps)
                    m_document->setProperty(ObjectKind::Map, id, Property::FloorId, floorId);
                m_document->undoStack()->endMacro();
            });
    connect(m_tree, &QTreeWidget::itemClicked, this, [this](QTreeWidgetItem* item) {
        if (!item->data(0, MapsFloorsTree::KindRole).isValid())
            return;
        const ObjectRef ref{ObjectKind(item->data(0, MapsFloorsTree::KindRole).toInt()),
                            item->data(0, MapsFloorsTree::IdRole).toString()};
        m_selection->clear();
        m_selection->setCurrent(ref);
        if (ref.kind == ObjectKind::Map)
            Q_EMIT mapActivated(ref.id);
    });
}

void MapsFloorsDock::setDocument(Document* document) {
    if (m_document)
        disconnect(m_document, nullptr, this, nullptr);
    m_document = document;
    if (m_document)
        connect(m_document, &Document::changed, this, [this](const Change& c) {
            if (c.kind == ObjectKind::Floor || c.kind == ObjectKind::Map)
                rebuild();
        });
    rebuild();
}

void MapsFloorsDock::setOpenMap(const QString& mapId) {
    m_openMap = mapId;
    rebuild();
}

void MapsFloorsDock::rebuild() {
    m_tree->clear();
    if (!m_document)
        return;
    const Project& project = m_document->project();
    auto addMaps = [&](QTreeWidgetItem* parent, const QString& floorId) {
        for (const LocalMap* m : project.mapsOnFloor(floorId)) {
            auto* item = new QTreeWidgetItem(parent, {m->name});
            item->setData(0, MapsFloorsTree::KindRole, int(ObjectKind::Map));
            item->setData(0, MapsFloorsTree::IdRole, m->id);
            item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsDragEnabled);
            item->setToolTip(0, QStringLiteral("%1 (%2)").arg(m->sourcePath, m->id));
            if (m->grid)
                item->setText(1, QStringLiteral("%1 × %2 m")
                                     .arg(m->grid->width() * m->grid->resolution(), 0, 'f', 0)
                                     .arg(m->grid->height() * m->grid->resolution(), 0, 'f', 0));
            else
                item->setText(1, QStringLiteral("not loaded"));
            if (m->id == m_openMap) {
                QFont f = item->font(0);
                f.setBold(true);
                item->setFont(0, f);
            }
        }
    };
    auto floors = project.floorsByOrder();
    std::reverse(floors.begin(), floors.end()); // the top floor first, as in a building section
    for (const Floor* f : floors) {
        auto* item = new QTreeWidgetItem(m_tree, {f->name});
        item->setData(0, MapsFloorsTree::KindRole, int(ObjectKind::Floor));
        item->setData(0, MapsFloorsTree::IdRole, f->id);
        item->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable | Qt::ItemIsDropEnabled);
        item->setText(1, QStringLiteral("%1 m").arg(f->elevationM, 0, 'f', 1));
        addMaps(item, f->id);
    }
    if (!project.mapsOnFloor(QString()).empty()) {
        auto* unassigned = new QTreeWidgetItem(m_tree, {QStringLiteral("Not assigned")});
        unassigned->setData(0, MapsFloorsTree::IdRole, QString());
        unassigned->setFlags(Qt::ItemIsEnabled | Qt::ItemIsDropEnabled);
        addMaps(unassigned, QString());
    }
    m_tree->expandAll();
}

void MapsFloorsDock::addFloor() {
    if (!m_document)
        return;
    const Project& project = m_document->project();
    int order = 0;
    for (const Floor& f : project.floors)
        order = std::max(order, f.order + 1);
    Floor floor;
    floor.id = m_document->newId(ObjectKind::Floor);
    floor.name = QStringLiteral("Floor %1").arg(order);
    floor.order = order;
    m_document->addFloor(floor);
    m_selection->clear();
    m_selection->setCurrent(ObjectRef{ObjectKind::Floor, floor.id});
}

void MapsFloorsDock::removeSelected() {
    if (!m_document)
        return;
    std::vector<std::pair<ObjectKind, QString>> objects;
    for (QTreeWidgetItem* item : m_tree->selectedItems())
        if (item->data(0, MapsFloorsTree::KindRole).isValid())
            objects.emplace_back(ObjectKind(item->data(0, MapsFloorsTree::KindRole).toInt()),
                                 item->data(0, MapsFloorsTree::IdRole).toString());
    if (!objects.empty())
        m_document->removeAll(objects);
}

} // namespace waymark
