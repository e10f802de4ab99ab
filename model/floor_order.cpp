#include "floor_order.h"

#include <algorithm>

namespace waymark {

namespace {

/// The floors whose order is not their place in `bottomUp`.
FloorOrders renumbered(const std::vector<const Floor*>& bottomUp) {
    FloorOrders changes;
    for (std::size_t i = 0; i < bottomUp.size(); ++i)
        if (bottomUp[i]->order != int(i))
            changes.emplace_back(bottomUp[i]->id, int(i));
    return changes;
}

} // namespace

FloorOrders floorOrdersWithout(const Project& project, const QString& removedId) {
    std::vector<const Floor*> floors = project.floorsByOrder();
    floors.erase(
        std::remove_if(floors.begin(), floors.end(), [&](const Floor* f) { return f->id == removedId; }),
        floors.end());
    return renumbered(floors);
}

FloorOrders floorOrdersMoving(const Project& project, const QString& floorId, int order) {
    std::vector<const Floor*> floors = project.floorsByOrder();
    const auto it =
        std::find_if(floors.begin(), floors.end(), [&](const Floor* f) { return f->id == floorId; });
    if (it == floors.end())
        return {};
    const Floor* moved = *it;
    floors.erase(it);
    floors.insert(floors.begin() + std::clamp(order, 0, int(floors.size())), moved);
    return renumbered(floors);
}

void makeFloorOrdersContiguous(Project& project) {
    for (const auto& [id, order] : renumbered(project.floorsByOrder()))
        project.find<Floor>(id)->order = order;
}

} // namespace waymark
