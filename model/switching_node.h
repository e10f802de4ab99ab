#pragma once

#include "geometry.h"

#include <QMap>
#include <QString>

namespace waymark {

/// A place where local maps overlap, marked by a visual tag. It is placed once on each local map that
/// covers it; the shared tag id is what links those maps.
struct SwitchingNode {
    QString id;
    QString name;
    int tagId = 0;
    QMap<QString, Pose2D> placements; ///< local map id -> pose of the tag in that map's frame

    friend bool operator==(const SwitchingNode&, const SwitchingNode&) = default;
};

} // namespace waymark
