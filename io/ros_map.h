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

/// The cell value of every channel sum 0..maxval * channels (0 black) under the YAML's mode, negate and
/// thresholds, as nav2's map_io.cpp computes it: shade = sum / channels / maxval, p = 1 - shade (shade
/// when negated); trinary and scale: occupied_thresh < p -> 100, p < free_thresh -> 0 (both strict), in
/// between -1 (trinary) or rint((p - free) / (occupied - free) * 100) (scale); raw: round(shade * 255),
/// values outside 0..100 -> -1. `channels` is 1 for grey, 3 for RGB, 4 for RGBA averaged (trinary).
std::vector<std::int8_t> cellLookupTable(const MapMetadata& metadata, int maxval, int channels = 1);

/// Loads a ROS map_server map: YAML, then its PGM (P2/P5, 8/16-bit), PNG or other image, decoded
/// straight into cells (rows flipped: image row 0 is the top). Errors name the file and what was wrong.
Result<RosMap> loadRosMap(const QString& yamlPath);

/// The thresholds a trinary map is saved with (nav2's map_saver parameters `occupied_thresh`,
/// `free_thresh`). The default free threshold is ROS 1's 0.196, not nav2's 0.25, under which the unknown
/// grey 205 would read back as free.
struct MapSaveThresholds {
    double occupied = 0.65;
    double free = 0.196;
};

/// Writes `grid` as `<yamlPath>` plus an image beside it (`imageFileName`, .pgm or .png) the way
/// nav2's map_saver does: trinary writes unknown as 205, a value <= rint(free * 100) as 254, one >=
/// rint(occupied * 100) as 0 and the rest as 205, and the YAML carries the thresholds (refused unless
/// 254, 0 and 205 read back as free, occupied and unknown); scale writes (100 - value) % grey with
/// unknown transparent and thresholds 1 and 0, so every value reads back; raw writes the values
/// themselves (unknown as 255). Both files are written atomically.
Status saveRosMap(const QString& yamlPath, const OccupancyGrid& grid, MapMode mode,
                  const QString& imageFileName, const MapSaveThresholds& thresholds = {});

} // namespace waymark
