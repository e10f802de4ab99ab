#pragma once

#include "geometry.h"
#include "occupancy_grid.h"

#include <QString>

#include <memory>
#include <optional>

namespace waymark {

/// One occupancy grid of one region, in its own metric frame. The grid is shared and immutable: copies
/// of a LocalMap (in undo commands, say) do not copy cells.
struct LocalMap {
    QString id; ///< stable; also the VDA 5050 mapId robots report
    QString name;
    QString floorId;                           ///< empty when not yet assigned
    QString sourcePath;                        ///< the map's ROS YAML, relative to the project file's folder
    std::shared_ptr<const OccupancyGrid> grid; ///< null when the source could not be loaded
    /// Pose of this map's frame in its floor's frame, when known (from shared-tag alignment or by hand).
    std::optional<Pose2D> floorPlacement;
    // The braces keep brace-initialised LocalMaps that stop before this member free of warnings.
    QString scheduleId{}; ///< edge-cost schedule of its local edges; empty = none

    friend bool operator==(const LocalMap& a, const LocalMap& b) {
        const bool sameGrid = a.grid == b.grid || (a.grid && b.grid && *a.grid == *b.grid);
        return a.id == b.id && a.name == b.name && a.floorId == b.floorId && a.sourcePath == b.sourcePath &&
               sameGrid && a.floorPlacement == b.floorPlacement && a.scheduleId == b.scheduleId;
    }
};

} // namespace waymark
