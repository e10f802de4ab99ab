#include "object_commands.h"

#include "../floor_order.h"

#include "set_placement_command.h"
#include "set_property_command.h"

namespace waymark {

namespace {

template <class T>
std::unique_ptr<QUndoCommand> removeWithDependents(Document* document, const QString& id,
                                                   QUndoCommand* parent) {
    const Project& project = document->project();
    const T* object = project.find<T>(id);
    if (!object)
        return nullptr;

    auto command = std::make_unique<QUndoCommand>(parent);
    const QString label = object->name.isEmpty() ? id : object->name;
    command->setText(QStringLiteral("Remove %1 “%2”").arg(toString(ObjectTraits<T>::kind), label));

    if constexpr (std::is_same_v<T, LocalMap>) {
        for (const Poi* poi : project.poisOnMap(id))
            new RemoveObjectCommand<Poi>(document, poi->id, command.get());
        for (const SwitchingNode* node : project.switchingNodesOnMap(id))
            new SetPlacementCommand(document, node->id, id, node->placements.value(id), std::nullopt,
                                    command.get());
    } else if constexpr (std::is_same_v<T, SwitchingNode>) {
        for (const Connector& c : project.connectors)
            if (c.nodeIds.contains(id)) {
                QStringList remaining = c.nodeIds;
                remaining.removeAll(id);
                new SetPropertyCommand(document, ObjectKind::Connector, c.id, Property::NodeIds, c.nodeIds,
                                       remaining, command.get());
            }
    } else if constexpr (std::is_same_v<T, Floor>) {
        for (const LocalMap* map : project.mapsOnFloor(id))
            new SetPropertyCommand(document, ObjectKind::Map, map->id, Property::FloorId, map->floorId,
                                   QString(), command.get());
    }
    new RemoveObjectCommand<T>(document, id, command.get());
    if constexpr (std::is_same_v<T, Floor>) {
        // The floors above close the gap, in the same step: orders stay 0..n-1.
        for (const auto& [floorId, order] : floorOrdersWithout(project, id))
            new SetPropertyCommand(document, ObjectKind::Floor, floorId, Property::Order,
                                   project.find<Floor>(floorId)->order, order, command.get());
    }
    return command;
}

} // namespace

std::unique_ptr<QUndoCommand> makeRemoveCommand(Document* document, ObjectKind kind, const QString& id,
                                                QUndoCommand* parent) {
    switch (kind) {
    case ObjectKind::Floor:
        return removeWithDependents<Floor>(document, id, parent);
    case ObjectKind::Map:
        return removeWithDependents<LocalMap>(document, id, parent);
    case ObjectKind::Poi:
        return removeWithDependents<Poi>(document, id, parent);
    case ObjectKind::SwitchingNode:
        return removeWithDependents<SwitchingNode>(document, id, parent);
    case ObjectKind::Connector:
        return removeWithDependents<Connector>(document, id, parent);
    }
    return nullptr;
}

} // namespace waymark
