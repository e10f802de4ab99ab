#include "elevator_plan.h"

#include "floor_import.h"
#include "occupancy_grid.h"

#include <QUndoStack>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace waymark {

namespace {

Error planError(const QString& message) {
    return Error{{}, {}, message, {}};
}

/// The project's floors by order.
std::vector<const Floor*> floorsByOrder(const Project& project) {
    std::vector<const Floor*> floors;
    for (const Floor& f : project.floors)
        floors.push_back(&f);
    std::stable_sort(floors.begin(), floors.end(),
                     [](const Floor* a, const Floor* b) { return a->order < b->order; });
    return floors;
}

/// The project floor a detected floor is: by elevation relative to the map's floor, or, when the
/// project's floors carry no elevations, by rank of order.
const Floor* matchFloor(const std::vector<const Floor*>& floors, const Floor& base, double relativeM,
                        int relativeRank) {
    const bool elevations = std::any_of(floors.begin(), floors.end(),
                                        [&](const Floor* f) { return f->elevationM != base.elevationM; });
    if (!elevations) {
        const auto at = std::find(floors.begin(), floors.end(), &base) - floors.begin();
        const auto rank = at + relativeRank;
        return rank >= 0 && rank < std::ptrdiff_t(floors.size()) ? floors[std::size_t(rank)] : nullptr;
    }
    const Floor* best = nullptr;
    double bestDistance = kSameElevationM;
    for (const Floor* f : floors) {
        const double d = std::abs(f->elevationM - (base.elevationM + relativeM));
        if (d < bestDistance) {
            bestDistance = d;
            best = f;
        }
    }
    return best;
}

/// The switching node nearest to `p` on map `mapId` within kSameElevatorM.
const SwitchingNode* nodeNear(const Project& project, const QString& mapId, const Point2D& p) {
    const SwitchingNode* best = nullptr;
    double bestDistance = kSameElevatorM;
    for (const SwitchingNode* node : project.switchingNodesOnMap(mapId)) {
        const Pose2D at = node->placements.value(mapId);
        const double d = distance({at.x, at.y}, p);
        if (d < bestDistance) {
            bestDistance = d;
            best = node;
        }
    }
    return best;
}

const Connector* elevatorWith(const Project& project, const QString& nodeId) {
    for (const Connector& c : project.connectors)
        if (c.kind == ConnectorKind::Elevator && c.nodeIds.contains(nodeId))
            return &c;
    return nullptr;
}

/// The floor a switching node serves: the floor of its first placed map that has one.
QString floorOfNode(const Project& project, const SwitchingNode& node) {
    for (auto it = node.placements.begin(); it != node.placements.end(); ++it)
        if (const LocalMap* m = project.find<LocalMap>(it.key()); m && !m->floorId.isEmpty())
            return m->floorId;
    return {};
}

/// Where a point of the floor's frame lies on the maps of `floorId`: the map whose grid holds it (a free
/// cell before an unknown or occupied one), and its position in that map's frame.
std::optional<std::pair<const LocalMap*, Point2D>> mapAt(const Project& project, const QString& floorId,
                                                         const Point2D& inFloor) {
    std::optional<std::pair<const LocalMap*, Point2D>> found;
    for (const LocalMap& m : project.maps) {
        if (m.floorId != floorId || !m.grid)
            continue;
        const Point2D local = transformPoint(inverse(m.floorPlacement.value_or(Pose2D{})), inFloor);
        const auto cell = m.grid->cellAt(local);
        if (!cell)
            continue;
        if (m.grid->at(cell->col, cell->row) == OccupancyGrid::Free)
            return std::pair{&m, local};
        if (!found)
            found = std::pair{&m, local};
    }
    return found;
}

} // namespace

bool ElevatorPlan::changesProject() const {
    return newConnector || std::any_of(stops.begin(), stops.end(),
                                       [](const ElevatorStop& s) { return s.newNode || s.newPlacement; });
}

Result<ElevatorPlan> planElevatorFromCandidate(const Project& project, const QString& mapId,
                                               const ElevatorCandidate& candidate,
                                               const Segmentation& segmentation, int layerFloor) {
    const LocalMap* map = project.find<LocalMap>(mapId);
    if (!map)
        return planError(QStringLiteral("no map “%1” in the project").arg(mapId));
    const Floor* base = project.find<Floor>(map->floorId);
    if (!base)
        return planError(QStringLiteral("map “%1” is on no floor: assign it one first").arg(map->name));
    if (layerFloor < 0 || layerFloor >= int(segmentation.floors.size()))
        return planError(QStringLiteral("the pressure log has no floor %1").arg(layerFloor));

    ElevatorPlan plan;
    const Point2D here{candidate.x, candidate.y};
    // The map's own stop: an existing node there, and its elevator, are reused.
    ElevatorStop first;
    first.floorId = base->id;
    first.mapId = mapId;
    first.placement = Pose2D{candidate.x, candidate.y, 0.0};
    const Connector* existing = nullptr;
    if (const SwitchingNode* node = nodeNear(project, mapId, here)) {
        first.nodeId = node->id;
        first.newNode = false;
        first.newPlacement = false;
        first.placement = node->placements.value(mapId);
        existing = elevatorWith(project, node->id);
    }
    if (existing) {
        plan.connectorId = existing->id;
        plan.newConnector = false;
        plan.name = existing->name;
    } else {
        plan.connectorId = project.uniqueId(QStringLiteral("connector"));
        plan.name =
            first.newNode
                ? QStringLiteral("Elevator (found by pressure)")
                : QStringLiteral("Elevator at %1").arg(project.find<SwitchingNode>(first.nodeId)->name);
    }
    plan.stops.push_back(first);

    // The other floors the rides joined.
    std::set<int> joined;
    for (const auto& [from, to] : candidate.floorsJoined) {
        joined.insert(from);
        joined.insert(to);
    }
    joined.erase(layerFloor);
    const std::vector<const Floor*> floors = floorsByOrder(project);
    const Point2D inFloor = transformPoint(map->floorPlacement.value_or(Pose2D{}), here);
    if (!map->floorPlacement)
        plan.notes << QStringLiteral(
                          "map “%1” has no placement on its floor: its frame is taken as the floor's")
                          .arg(map->name);
    const double baseElevation = segmentation.floors[std::size_t(layerFloor)].elevationM;
    for (int detected : joined) {
        if (detected < 0 || detected >= int(segmentation.floors.size()))
            continue;
        const double relative = segmentation.floors[std::size_t(detected)].elevationM - baseElevation;
        const Floor* floor = matchFloor(floors, *base, relative, detected - layerFloor);
        if (!floor || floor == base) {
            plan.notes
                << QStringLiteral(
                       "the floor %1 m %2 “%3” is not in the project: add it (Floors from Pressure Log…)")
                       .arg(std::abs(relative), 0, 'f', 1)
                       .arg(relative > 0 ? QStringLiteral("above") : QStringLiteral("below"))
                       .arg(base->name);
            continue;
        }
        // The elevator already stops there.
        if (existing) {
            const auto served =
                std::find_if(existing->nodeIds.begin(), existing->nodeIds.end(), [&](const QString& id) {
                    const SwitchingNode* n = project.find<SwitchingNode>(id);
                    return n && floorOfNode(project, *n) == floor->id;
                });
            if (served != existing->nodeIds.end()) {
                plan.notes << QStringLiteral("%1 already stops on %2").arg(existing->name, floor->name);
                continue;
            }
        }
        // Floors are stacked in one frame: the shaft is at the same place of the floor's frame.
        const auto at = mapAt(project, floor->id, inFloor);
        if (!at) {
            plan.notes << QStringLiteral("no map of %1 covers the elevator's place (%2, %3 m in the floor's "
                                         "frame): place its node there by hand")
                              .arg(floor->name)
                              .arg(inFloor.x, 0, 'f', 1)
                              .arg(inFloor.y, 0, 'f', 1);
            continue;
        }
        ElevatorStop stop;
        stop.floorId = floor->id;
        stop.mapId = at->first->id;
        stop.placement = Pose2D{at->second.x, at->second.y, 0.0};
        if (const SwitchingNode* node = nodeNear(project, stop.mapId, at->second)) {
            stop.nodeId = node->id;
            stop.newNode = false;
            stop.newPlacement = false;
            stop.placement = node->placements.value(stop.mapId);
        }
        plan.stops.push_back(stop);
    }
    // Ids and tags for the new nodes, none in use and none twice.
    std::set<QString> taken;
    int tag = 0;
    for (const SwitchingNode& n : project.switchingNodes)
        tag = std::max(tag, n.tagId);
    for (ElevatorStop& stop : plan.stops) {
        if (!stop.newNode)
            continue;
        for (int n = 1; stop.nodeId.isEmpty(); ++n) {
            const QString id = QStringLiteral("sn-%1").arg(n);
            if (!project.idInUse(id) && taken.insert(id).second)
                stop.nodeId = id;
        }
        stop.tagId = ++tag;
    }
    if (plan.stops.size() < 2 && plan.newConnector)
        return planError(plan.notes.isEmpty() ? QStringLiteral("the candidate joins no other floor")
                                              : plan.notes.join(QStringLiteral("; ")));
    return plan;
}

bool applyElevatorPlan(Document& document, const ElevatorPlan& plan) {
    if (!plan.changesProject())
        return false;
    QUndoStack* stack = document.undoStack();
    stack->beginMacro(QStringLiteral("Elevator from pressure: %1").arg(plan.name));
    QStringList nodeIds;
    for (const ElevatorStop& stop : plan.stops) {
        if (stop.newNode) {
            SwitchingNode node;
            node.id = stop.nodeId;
            const Floor* floor = document.project().find<Floor>(stop.floorId);
            node.name = QStringLiteral("%1, %2").arg(plan.name, floor ? floor->name : stop.floorId);
            node.tagId = stop.tagId;
            node.placements.insert(stop.mapId, stop.placement);
            document.addSwitchingNode(node);
        } else if (stop.newPlacement) {
            document.setPlacement(stop.nodeId, stop.mapId, stop.placement);
        }
        nodeIds << stop.nodeId;
    }
    if (plan.newConnector) {
        Connector c;
        c.id = plan.connectorId;
        c.name = plan.name;
        c.kind = ConnectorKind::Elevator;
        c.nodeIds = nodeIds;
        document.addConnector(c);
    } else if (const Connector* c = document.project().find<Connector>(plan.connectorId)) {
        QStringList all = c->nodeIds;
        for (const QString& id : nodeIds)
            if (!all.contains(id))
                all << id;
        document.setProperty(ObjectKind::Connector, plan.connectorId, Property::NodeIds, all);
    }
    stack->endMacro();
    return true;
}

} // namespace waymark
