#include "floor_import.h"

#include "document.h"

#include <algorithm>
#include <cmath>
#include <set>
#include <tuple>

namespace waymark {

namespace {

/// Which project floor each detected floor is (by index into `segmentation.floors`; null for a new one):
/// the nearest by elevation within kSameElevationM, each project floor taken once, nearest pairs first.
/// When the project's floors carry no elevations (all equal, as floors added by hand are) and there are
/// as many as were detected, they are taken in order instead.
std::vector<const Floor*> matchFloors(const std::vector<const Floor*>& existing,
                                      const Segmentation& segmentation) {
    std::vector<const Floor*> match(segmentation.floors.size(), nullptr);
    const bool elevationsKnown = std::any_of(existing.begin(), existing.end(), [&](const Floor* f) {
        return f->elevationM != existing.front()->elevationM;
    });
    if (!elevationsKnown) {
        if (existing.size() == segmentation.floors.size())
            for (const DetectedFloor& d : segmentation.floors)
                match[std::size_t(&d - segmentation.floors.data())] = existing[std::size_t(d.order)];
        else if (existing.size() == 1 && !segmentation.floors.empty() &&
                 std::abs(existing.front()->elevationM - segmentation.floors.front().elevationM) <=
                     kSameElevationM)
            match.front() = existing.front(); // a single floor at the lowest elevation (a new project's)
        return match;
    }
    std::vector<std::tuple<double, std::size_t, const Floor*>> pairs;
    for (std::size_t i = 0; i < segmentation.floors.size(); ++i)
        for (const Floor* f : existing)
            if (const double d = std::abs(f->elevationM - segmentation.floors[i].elevationM);
                d <= kSameElevationM)
                pairs.emplace_back(d, i, f);
    std::sort(pairs.begin(), pairs.end(),
              [](const auto& a, const auto& b) { return std::get<0>(a) < std::get<0>(b); });
    std::set<const Floor*> taken;
    for (const auto& [distance, i, f] : pairs)
        if (!match[i] && taken.insert(f).second)
            match[i] = f;
    return match;
}

} // namespace

FloorImport planFloorImport(const Project& project, const Segmentation& segmentation,
                            std::optional<PressureReference> reference) {
    FloorImport plan;
    plan.reference = std::move(reference);
    const std::vector<const Floor*> match = matchFloors(project.floorsByOrder(), segmentation);
    int nextOrder = 0;
    for (const Floor& f : project.floors)
        nextOrder = std::max(nextOrder, f.order + 1);
    for (std::size_t i = 0; i < segmentation.floors.size(); ++i) {
        const DetectedFloor& d = segmentation.floors[i];
        FloorImportEntry e;
        e.meanHpa = d.meanHpa;
        e.elevationM = d.elevationM;
        if (const Floor* f = match[i]) {
            e.existingFloorId = f->id;
            e.name = f->name;
            e.order = f->order;
        } else {
            e.order = nextOrder++; // new floors numbered on from the project's, without gaps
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
