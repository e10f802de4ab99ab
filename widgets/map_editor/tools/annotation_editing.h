#pragma once

#include "../selection_model.h"

#include <QList>
#include <QString>

#include <utility>
#include <vector>

namespace waymark {

class MapScene;

/// Writes new poses of annotations on one map as one undo step (a move of several is one step).
/// Returns false if the document refused a pose.
bool commitPoses(Document* document, const QString& mapId,
                 const std::vector<std::pair<ObjectRef, Pose2D>>& poses, const QString& text);

/// The undo history's text for one step on annotations: "Move “Waiting Room”" for one, "Move 3
/// annotations" for several.
QString stepText(const Document* document, const QString& verb,
                 const std::vector<std::pair<ObjectRef, Pose2D>>& poses);

/// Removes annotations from a map as one undo step: POIs are removed; switching nodes lose their
/// placement on this map, and go entirely when it was their last.
void removeAnnotations(Document* document, const QString& mapId, const QList<ObjectRef>& refs);

/// Moves the selected annotations of the scene's map by a number of cells (arrow-key nudges).
bool nudgeSelection(MapScene* scene, int cellsRight, int cellsUp);

/// Rounds an angle (radians) to a multiple of `step`.
double snapAngle(double radians, double step);

} // namespace waymark
