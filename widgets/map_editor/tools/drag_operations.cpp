#include "drag_operations.h"

#include "annotation_editing.h"

#include "../annotation_item.h"
#include "../map_scene.h"

#include <cmath>

namespace waymark {

void MoveDrag::begin(MapScene* scene, const QPointF& pressScenePos, const QList<ObjectRef>& refs) {
    m_scene = scene;
    m_press = pressScenePos;
    m_start.clear();
    for (const ObjectRef& ref : refs)
        if (AnnotationItem* item = scene->item(ref))
            m_start.emplace_back(ref, item->pos());
}

void MoveDrag::update(const QPointF& scenePos) {
    if (!m_scene)
        return;
    const QPointF delta = scenePos - m_press;
    for (const auto& [ref, start] : m_start)
        if (AnnotationItem* item = m_scene->item(ref))
            item->setPos(start + delta);
}

void MoveDrag::finish(const QPointF& scenePos) {
    if (!m_scene)
        return;
    MapScene* scene = m_scene;
    m_scene = nullptr;
    const QPointF delta = scenePos - m_press;
    if (delta.isNull())
        return;
    std::vector<std::pair<ObjectRef, Pose2D>> poses;
    for (const auto& [ref, start] : m_start) {
        const auto pose = scene->poseOf(ref);
        if (!pose)
            continue;
        const Point2D p = scene->toMap(start + delta);
        poses.emplace_back(ref, Pose2D{p.x, p.y, pose->theta});
    }
    if (!commitPoses(scene->document(), scene->mapId(), poses,
                     stepText(scene->document(), QStringLiteral("Move"), poses)))
        for (const auto& [ref, start] : m_start)
            scene->resync(ref); // refused: show the document's pose again
}

void MoveDrag::cancel() {
    if (!m_scene)
        return;
    for (const auto& [ref, start] : m_start)
        m_scene->resync(ref);
    m_scene = nullptr;
}

void RotateDrag::begin(MapScene* scene, const ObjectRef& ref) {
    m_scene = scene;
    m_ref = ref;
}

std::optional<double> RotateDrag::headingTowards(const QPointF& scenePos, bool snap) const {
    const auto pose = m_scene->poseOf(m_ref);
    if (!pose)
        return std::nullopt;
    const Point2D target = m_scene->toMap(scenePos);
    const double dx = target.x - pose->x, dy = target.y - pose->y;
    if (std::hypot(dx, dy) < 1e-9)
        return std::nullopt;
    const double theta = std::atan2(dy, dx);
    return snap ? snapAngle(theta, kSnapStep) : theta;
}

void RotateDrag::update(const QPointF& scenePos, bool snap) {
    if (!m_scene)
        return;
    if (const auto theta = headingTowards(scenePos, snap))
        if (AnnotationItem* item = m_scene->item(m_ref))
            item->setHeading(m_scene->toSceneHeading(*theta));
}

void RotateDrag::finish(const QPointF& scenePos, bool snap) {
    if (!m_scene)
        return;
    MapScene* scene = m_scene;
    const auto theta = headingTowards(scenePos, snap);
    const auto pose = scene->poseOf(m_ref);
    m_scene = nullptr;
    if (theta && pose)
        commitPoses(scene->document(), scene->mapId(), {{m_ref, Pose2D{pose->x, pose->y, *theta}}},
                    QStringLiteral("Turn annotation"));
}

void RotateDrag::cancel() {
    if (!m_scene)
        return;
    m_scene->resync(m_ref);
    m_scene = nullptr;
}

} // namespace waymark
