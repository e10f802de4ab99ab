#include "floor_import.h"

#include "document.h"

#include <set>

namespace waymark {

FloorImport planFloorImport(const Project& project, const Segmentation& segmentation,
                            std::optional<PressureReference> reference) {
    FloorImport plan;
    plan.reference = std::move(reference);
    const auto existing = project.floorsByOrder();
    const bool update = existing.size() == segmentation.floors.size();
    int orderBase = 0;
    for (const Floor& f : project.floors)
        orderBase = std::max(orderBase, f.order + 1);
    for (const DetectedFloor& d : segmentation.floors) {
        FloorImportEntry e;
        e.meanHpa = d.meanHpa;
        e.elevationM = d.elevationM;
        if (update) {
            const Floor* f = existing[std::size_t(d.order)];
            e.existingFloorId = f->id;
            e.name = f->name;
            e.order = f->order;
        } else {
            e.order = orderBase + d.order;
            e.name = QStringLiteral("Level %1").arg(d.order);
        }
        plan.floors.push_back(e);
    }
    return plan;
}

bool applyFloorImport(Document& document, const FloorImport& plan) {
    const Project& project = document.project();
    std::set<QString> targets;
    for (const FloorImportEntry& e : plan.floors) {
        if (e.existingFloorId.isEmpty())
            continue;
        if (!project.find<Floor>(e.existingFloorId) || !targets.insert(e.existingFloorId).second)
            return false;
        if (!(e.meanHpa > 0))
            return false;
    }
    QUndoStack* stack = document.undoStack();
    stack->beginMacro(QStringLiteral("Floors from pressure log (%1 floor(s))").arg(plan.floors.size()));
    for (const FloorImportEntry& e : plan.floors) {
        if (e.existingFloorId.isEmpty()) {
            Floor f;
            f.id = document.newId(ObjectKind::Floor);
            f.name = e.name;
            f.order = e.order;
            f.elevationM = e.elevationM;
            f.meanPressureHpa = e.meanHpa;
            document.addFloor(std::move(f));
            continue;
        }
        const QString& id = e.existingFloorId;
        document.setProperty(ObjectKind::Floor, id, Property::Name, e.name);
        document.setProperty(ObjectKind::Floor, id, Property::Order, e.order);
        document.setProperty(ObjectKind::Floor, id, Property::ElevationM, e.elevationM);
        document.setProperty(ObjectKind::Floor, id, Property::MeanPressureHpa, e.meanHpa);
    }
    if (plan.reference)
        document.setPressureReference(plan.reference);
    stack->endMacro();
    return true;
}

} // namespace waymark
