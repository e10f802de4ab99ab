#pragma once

#include "model/geometry.h"
#include "model/result.h"

#include <QString>

#include <optional>

namespace waymark {

enum class MapMode { Trinary, Scale, Raw };

QString toString(MapMode mode);
std::optional<MapMode> mapModeFromString(const QString& text);

/// The fields of a ROS map_server map YAML (nav2_map_server semantics).
struct MapMetadata {
    QString image; ///< as written in the YAML: relative to the YAML's folder, or absolute
    double resolution = 0.05;
    Pose2D origin; ///< pose of the lower-left pixel
    double occupiedThresh = 0.65;
    double freeThresh = 0.196;
    bool negate = false;
    MapMode mode = MapMode::Trinary;

    friend bool operator==(const MapMetadata&, const MapMetadata&) = default;
};

/// Reads and checks a map YAML. `image`, `resolution`, `origin`, `occupied_thresh` and `free_thresh` are
/// required (as in nav2); `negate` (0/1 or bool) and `mode` are optional. Errors name the file, the field
/// and its line.
Result<MapMetadata> readMapYaml(const QString& yamlPath);

/// Writes a map YAML atomically.
Status writeMapYaml(const QString& yamlPath, const MapMetadata& metadata);

} // namespace waymark
