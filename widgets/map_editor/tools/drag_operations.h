#pragma once

#include "../selection_model.h"

#include <QList>
#include <QPointF>

#include <optional>
#include <vector>

namespace waymark {

class MapScene;

/// Dragging annotations to a new place: items follow the cursor as a preview, one command on release.
class MoveDrag {
public:
    void begin(MapScene* scene, const QPointF& pressScenePos, const QList<ObjectRef>& refs);
    void update(const QPointF& scenePos);
    /// Commits the move (if the cursor moved) and ends the drag.
    void finish(const QPointF& scenePos);
    void cancel();
    bool active() const { return m_scene != nullptr; }

private:
    MapScene* m_scene = nullptr;
    QPointF m_press;
    std::vector<std::pair<ObjectRef, QPointF>> m_start; ///< scene positions at the press
};

/// Turning one annotation by dragging: the heading points from the annotation to the cursor; with snap,
/// to a multiple of 15 degrees in the map frame.
class RotateDrag {
public:
    static constexpr double kSnapStep = 15.0 * 3.14159265358979323846 / 180.0;

    void begin(MapScene* scene, const ObjectRef& ref);
    void update(const QPointF& scenePos, bool snap);
    void finish(const QPointF& scenePos, bool snap);
    void cancel();
    bool active() const { return m_scene != nullptr; }

private:
    std::optional<double> headingTowards(const QPointF& scenePos, bool snap) const;

    MapScene* m_scene = nullptr;
    ObjectRef m_ref;
};

} // namespace waymark
