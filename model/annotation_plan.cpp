#include "annotation_plan.h"

#include <QSet>

#include <cmath>

namespace waymark {

namespace {

bool isFreeCell(const OccupancyGrid& grid, int col, int row) {
    if (!grid.contains(col, row))
        return false;
    const int v = grid.at(col, row);
    return v >= 0 && v < 65; // nav2's default occupied_thresh, as the traversability rules use
}

/// Free space within `clearance` of p.
bool isFreeAround(const OccupancyGrid& grid, const Point2D& p, double clearance) {
    const auto centre = grid.cellAt(p);
    if (!centre)
        return false;
    const int r = int(std::ceil(clearance / grid.resolution()));
    for (int dr = -r; dr <= r; ++dr)
        for (int dc = -r; dc <= r; ++dc) {
            if (std::hypot(dc, dr) * grid.resolution() > clearance + 1e-9)
                continue;
            if (!isFreeCell(grid, centre->col + dc, centre->row + dr))
                return false;
        }
    return true;
}

/// The POI pose for a plate: in front of it, pushed out along its face (up to 1 m more) or, failing
/// that, aside to the nearest free spot within 1 m, when the grid says the nominal spot is not free.
Pose2D placeOnFreeSpace(const OccupancyGrid* grid, const FusedCode& code, const AnnotationOptions& options,
                        QString& note) {
    Pose2D pose = poseInFrontOf(code, options.standoffM);
    if (!grid || isFreeAround(*grid, {pose.x, pose.y}, options.clearanceM))
        return pose;
    for (double extra = 0.05; extra <= 1.0 + 1e-9; extra += 0.05) {
        const Pose2D p = poseInFrontOf(code, options.standoffM + extra);
        if (isFreeAround(*grid, {p.x, p.y}, options.clearanceM)) {
            note = QStringLiteral("placed %1 m further out: the spot %2 m in front of the plate is not free")
                       .arg(extra, 0, 'f', 2)
                       .arg(options.standoffM, 0, 'f', 2);
            return p;
        }
    }
    const double step = grid->resolution();
    for (double radius = step; radius <= 1.0 + 1e-9; radius += step)
        for (int k = 0; k < 32; ++k) {
            const double a = 2 * std::numbers::pi * k / 32;
            const Point2D p{pose.x + radius * std::cos(a), pose.y + radius * std::sin(a)};
            if (isFreeAround(*grid, p, options.clearanceM)) {
                note = QStringLiteral("moved %1 m aside onto free space").arg(radius, 0, 'f', 2);
                return Pose2D{p.x, p.y, pose.theta};
            }
        }
    note = QStringLiteral("no free space within 1 m of the spot in front of the plate; placed there anyway");
    return pose;
}

bool samePose(const Pose2D& a, const Pose2D& b, const AnnotationOptions& options) {
    return std::hypot(a.x - b.x, a.y - b.y) <= options.samePositionM &&
           std::abs(normalizeAngle(a.theta - b.theta)) <= options.sameAngleRad;
}

} // namespace

QString toString(AnnotationAction action) {
    switch (action) {
    case AnnotationAction::Created:
        return QStringLiteral("created");
    case AnnotationAction::Moved:
        return QStringLiteral("moved");
    case AnnotationAction::Unchanged:
        return QStringLiteral("unchanged");
    case AnnotationAction::Skipped:
        return QStringLiteral("skipped");
    }
    return {};
}

Pose2D poseInFrontOf(const FusedCode& code, double standoff) {
    return Pose2D{code.position.x() + standoff * std::cos(code.yaw),
                  code.position.y() + standoff * std::sin(code.yaw),
                  normalizeAngle(code.yaw + std::numbers::pi)};
}

std::vector<PlannedAnnotation> planAnnotation(const Project& project, const QString& mapId,
                                              const std::vector<CodeFinding>& findings,
                                              const AnnotationOptions& options) {
    const LocalMap* map = project.find<LocalMap>(mapId);
    const OccupancyGrid* grid = map && map->grid ? map->grid.get() : nullptr;
    std::vector<PlannedAnnotation> plans;
    QSet<QString> newIds, newNames;
    auto freshId = [&](const QString& prefix) {
        for (int n = 1;; ++n) {
            const QString id = prefix + QLatin1Char('-') + QString::number(n);
            if (!project.idInUse(id) && !newIds.contains(id))
                return id;
        }
    };
    for (const CodeFinding& f : findings) {
        PlannedAnnotation plan;
        plan.finding = f;
        if (f.kind == CodeFinding::Kind::Marker) {
            plan.objectKind = ObjectKind::SwitchingNode;
            const Pose2D placement{f.fused.position.x(), f.fused.position.y(), f.fused.yaw};
            plan.pose = placement;
            const SwitchingNode* node = nullptr;
            for (const SwitchingNode& n : project.switchingNodes)
                if (n.tagId == f.tagId)
                    node = &n;
            if (!node) {
                plan.action = AnnotationAction::Created;
                plan.objectId = freshId(QStringLiteral("sn"));
                newIds.insert(plan.objectId);
                plan.name = QStringLiteral("Tag %1").arg(f.tagId);
                plan.note = QStringLiteral("no switching node has tag %1: a new one").arg(f.tagId);
            } else {
                plan.objectId = node->id;
                plan.name = node->name;
                const auto it = node->placements.find(mapId);
                plan.action = it == node->placements.end()        ? AnnotationAction::Created
                              : samePose(*it, placement, options) ? AnnotationAction::Unchanged
                                                                  : AnnotationAction::Moved;
            }
            plans.push_back(std::move(plan));
            continue;
        }

        plan.objectKind = ObjectKind::Poi;
        const Poi* poi = f.poiId.isEmpty() ? nullptr : project.find<Poi>(f.poiId);
        if (!poi && !f.name.isEmpty())
            if (const Poi* byName = project.poiByName(f.name); byName && byName->mapId == mapId)
                poi = byName;
        if (poi && poi->mapId != mapId) {
            plan.action = AnnotationAction::Skipped;
            plan.objectId = poi->id;
            plan.name = poi->name;
            plan.note = QStringLiteral("its POI “%1” is on map %2, not on %3; left where it is")
                            .arg(poi->name, poi->mapId, mapId);
            plans.push_back(std::move(plan));
            continue;
        }
        plan.pose = placeOnFreeSpace(grid, f.fused, options, plan.note);
        if (poi) {
            plan.objectId = poi->id;
            plan.name = poi->name;
            plan.action = samePose(poi->pose, plan.pose, options) ? AnnotationAction::Unchanged
                                                                  : AnnotationAction::Moved;
        } else if (f.name.isEmpty()) {
            plan.action = AnnotationAction::Skipped;
            plan.note = QStringLiteral("the code is no doorplate (no vCard with a name)");
        } else if (project.poiByName(f.name) || newNames.contains(f.name)) {
            plan.action = AnnotationAction::Skipped;
            plan.name = f.name;
            plan.note =
                QStringLiteral("a POI named “%1” exists on another map; names must be unique").arg(f.name);
        } else {
            plan.action = AnnotationAction::Created;
            const bool idFree = !f.poiId.isEmpty() && !project.idInUse(f.poiId) && !newIds.contains(f.poiId);
            plan.objectId = idFree ? f.poiId : freshId(QStringLiteral("poi"));
            plan.name = f.name;
            newIds.insert(plan.objectId);
            newNames.insert(f.name);
        }
        plans.push_back(std::move(plan));
    }
    return plans;
}

int applyAnnotation(Document& document, const QString& mapId, const std::vector<PlannedAnnotation>& plans) {
    std::vector<const PlannedAnnotation*> changes;
    for (const PlannedAnnotation& p : plans)
        if (p.accepted && (p.action == AnnotationAction::Created || p.action == AnnotationAction::Moved ||
                           (p.action == AnnotationAction::Unchanged && p.objectKind == ObjectKind::Poi)))
            changes.push_back(&p);
    if (changes.empty())
        return 0;
    const Project& project = document.project();
    const QString mapName = project.find<LocalMap>(mapId) ? project.find<LocalMap>(mapId)->name : mapId;
    QUndoStack* stack = document.undoStack();
    stack->beginMacro(QStringLiteral("Annotate %1 from an exploration run").arg(mapName));
    int changed = 0;
    for (const PlannedAnnotation* p : changes) {
        const FusedCode& fused = p->finding.fused;
        if (p->objectKind == ObjectKind::SwitchingNode) {
            if (!project.find<SwitchingNode>(p->objectId)) {
                SwitchingNode node;
                node.id = p->objectId;
                node.name = p->name;
                node.tagId = p->finding.tagId;
                document.addSwitchingNode(node);
            }
            if (p->action != AnnotationAction::Unchanged)
                changed += document.setPlacement(p->objectId, mapId, p->pose) ? 1 : 0;
            continue;
        }
        const PlatePose plate{fused.position.x(), fused.position.y(), fused.position.z(), fused.yaw};
        if (p->action == AnnotationAction::Created) {
            Poi poi;
            poi.id = p->objectId;
            poi.name = p->name;
            poi.mapId = mapId;
            poi.pose = p->pose;
            poi.department = p->finding.department;
            poi.room = p->finding.room;
            poi.plate = plate;
            document.addPoi(poi);
            ++changed;
            continue;
        }
        // Moved, or in place with its plate measured (again).
        if (p->action == AnnotationAction::Moved &&
            document.setProperty(ObjectKind::Poi, p->objectId, Property::Pose, QVariant::fromValue(p->pose)))
            ++changed;
        const Poi* poi = project.find<Poi>(p->objectId);
        if (poi && poi->plate != plate)
            document.setProperty(ObjectKind::Poi, p->objectId, Property::Plate, QVariant::fromValue(plate));
    }
    stack->endMacro();
    return changed;
}

} // namespace waymark
