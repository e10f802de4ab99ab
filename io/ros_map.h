#pragma once

#include "ros_map_yaml.h"

#include "model/occupancy_grid.h"
#include "model/result.h"

#include <QString>

#include <cstdint>
#include <vector>

namespace waymark {

/// A map as loaded from its YAML: the fields, the resolved image path and the thresholded grid.
struct RosMap {
    MapMetadata metadata;
    QString imagePath; ///< absolute
    OccupancyGrid grid;
};

/// The cell value of every shade i / denominator (i = 0..denominator; 0 black, denominator white) under
/// the YAML's mode, negate and thresholds, exactly as DESIGN.md §3 states:
/// p = (255 - v) / 255 (v / 255 when negated); trinary and scale: p >= occupied -> 100, p <= free -> 0,
/// in between -1 (trinary) or round((p - free) / (occupied - free) * 100) (scale); raw: round(v) itself,
/// values outside 0..100 -> -1.
std::vector<std::int8_t> cellLookupTable(const MapMetadata& metadata, int denominator);

/// Loads a ROS map_server map: YAML, then its PGM (P2/P5, 8/16-bit), PNG or other image, decoded
/// straight into cells (rows flipped: image row 0 is the top). Errors name the file and what was wrong.
Result<RosMap> loadRosMap(const QString& yamlPath);

/// Writes `grid` as `<yamlPath>` plus an image beside it (`imageFileName`, .pgm or .png) the way
/// nav2's map_saver does: trinary writes 254 free, 0 occupied, 205 unknown; scale writes partial values
/// as grey levels; raw writes the values themselves (unknown as 255). The YAML's thresholds are the
/// ones under which the written image reads back to the same cells. Both files are written atomically.
Status saveRosMap(const QString& yamlPath, const OccupancyGrid& grid, MapMode mode,
                  const QString& imageFileName);

} // namespace waymark
