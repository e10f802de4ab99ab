#include "annotation_editing.h"

#include "../map_scene.h"

#include <cmath>

namespace waymark {

bool commitPoses(Document* document, const QString& mapId,
                 const std::vector<std::pair<ObjectRef, Pose2D>>& poses, const QString& text) {
    if (poses.empty())
        return true;
    const bool several = poses.size() > 1;
    if (several)
        document->undoStack()->beginMacro(text);
    bool ok = true;
    // A single step carries the text itself; several are named by their macro.
    const QString stepText = several ? QString() : text;
    for (const auto& [ref, pose] : poses) {
        if (ref.kind == ObjectKind::Poi)
            ok = document->setProperty(ObjectKind::Poi, ref.id, Property::Pose, QVariant::fromValue(pose),
                                       stepText) &&
                 ok;
        else if (ref.kind == ObjectKind::SwitchingNode)
            ok = document->setPlacement(ref.id, mapId, pose, stepText) && ok;
    }
    if (several)
        document->undoStack()->endMacro();
    return ok;
}

void removeAnnotations(Document* document, const QString& mapId, const QList<ObjectRef>& refs) {
    if (refs.isEmpty())
        return;
    document->undoStack()->beginMacro(refs.size() == 1
                                          ? QStringLiteral("Delete annotation")
                                          : QStringLiteral("Delete %1 annotations").arg(refs.size()));
    for (const ObjectRef& ref : refs) {
        if (ref.kind == ObjectKind::Poi) {
            document->remove(ObjectKind::Poi, ref.id);
        } else if (ref.kind == ObjectKind::SwitchingNode) {
            const SwitchingNode* node = document->project().find<SwitchingNode>(ref.id);
            if (!node)
                continue;
            if (node->placements.size() <= 1 && node->placements.contains(mapId))
                document->remove(ObjectKind::SwitchingNode, ref.id);
            else
                document->setPlacement(ref.id, mapId, std::nullopt);
        }
    }
    document->undoStack()->endMacro();
}

QString stepText(const Document* document, const QString& verb,
                 const std::vector<std::pair<ObjectRef, Pose2D>>& poses) {
    if (poses.size() == 1)
        if (const auto name = readProperty(document->project(), poses.front().first.kind,
                                           poses.front().first.id, Property::Name))
            return QStringLiteral("%1 “%2”").arg(verb, name->toString());
    return QStringLiteral("%1 %2 annotations").arg(verb).arg(poses.size());
}

bool nudgeSelection(MapScene* scene, int cellsRight, int cellsUp) {
    std::vector<std::pair<ObjectRef, Pose2D>> poses;
    for (const ObjectRef& ref : scene->selection()->selected()) {
        const auto pose = scene->poseOf(ref);
        if (!pose)
            continue;
        // Steps along the grid's axes, whatever the origin's yaw.
        const QPointF moved = scene->toScene({pose->x, pose->y}) + QPointF(cellsRight, -cellsUp);
        const Point2D p = scene->toMap(moved);
        poses.emplace_back(ref, Pose2D{p.x, p.y, pose->theta});
    }
    if (poses.empty())
        return false;
    return commitPoses(scene->document(), scene->mapId(), poses,
                       stepText(scene->document(), QStringLiteral("Nudge"), poses));
}

double snapAngle(double radians, double step) {
    return normalizeAngle(std::round(radians / step) * step);
}

} // namespace waymark
