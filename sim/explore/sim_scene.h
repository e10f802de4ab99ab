#pragma once

#include "wall_caster.h"

#include "io/code_symbol.h"
#include "model/project.h"
#include "model/result.h"

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <QString>

#include <array>
#include <memory>
#include <vector>

namespace waymark::explore {

constexpr double kCeilingHeightM = 2.6;
constexpr double kDoorplateHeightM = 1.45;
constexpr double kPaperAlbedo = 0.85; ///< white paper
constexpr double kInkAlbedo = 0.05;   ///< printed black

enum class CodeKind { Doorplate, Marker };

/// One printed code in the simulated building, with the plate it is printed on.
///
/// The code's own frame: x to the right as printed, y up as printed, z out of the printed face; its
/// outer corners (without quiet zone) are (∓w/2, ±w/2, 0): top-left (-w/2, +w/2), top-right (+w/2, +w/2),
/// bottom-right (+w/2, -w/2), bottom-left (-w/2, -w/2).
struct SimCode {
    CodeKind kind = CodeKind::Doorplate;
    QString text;    ///< the payload (doorplates)
    QString poiId;   ///< doorplates
    QString poiName; ///< doorplates
    int tagId = -1;  ///< markers
    QString dictionary;
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity(); ///< T_map←code
    double theta =
        0.0;        ///< the yaw the truth reports (doorplate: the direction the face looks; marker: node θ)
    Pose2D poiPose; ///< doorplates: where a robot stands to face it (0.6 m in front, facing it)
    double widthM = 0.15;
    SymbolMatrix symbol; ///< the modules (a marker's include its black border)
    int quietZoneModules = 2;
    /// The plate's extent in the code frame (metres): left, right, bottom, top. At least the quiet zone.
    double plateLeft = 0, plateRight = 0, plateBottom = 0, plateTop = 0;
    /// The plate's printed surface (albedo 0..1, CV_32F, row 0 at the plate's top) as a mip chain (each
    /// level half the last), drawn where the code and its quiet zone are not; empty for a plain plate.
    std::vector<cv::Mat> plateTexture;
    double texelsPerMetre = 0.0; ///< of level 0

    double moduleM() const { return widthM / symbol.cols; }
    double heightM() const { return moduleM() * symbol.rows; }
    /// The outer corners in the map frame: TL, TR, BR, BL as printed.
    std::array<Eigen::Vector3d, 4> corners() const;
    Eigen::Vector3d normal() const { return pose.linear().col(2); }
};

/// What the simulator builds a run from: one map's walls and its codes.
struct Scene {
    QString mapId;
    std::shared_ptr<const OccupancyGrid> grid;
    std::unique_ptr<WallCaster> walls;
    std::vector<SimCode> codes;
    QStringList warnings; ///< POIs whose wall was not found, and the like
};

struct SceneOptions {
    double codeWidthMm = 150.0;
    double markerWidthMm = 200.0;
    QString markerDictionary = QStringLiteral("4x4_50");
    bool platesWithText = true; ///< the doorplate template around the code (else the code alone)
    /// The payload with only the name and the X-WAYMARK fields (a symbol a robot's camera reads from
    /// farther off) instead of everything the POI has.
    bool compactPayload = false;
};

/// A wall doorplate's pose: z = n = (cos θ, sin θ, 0), y = world up, x = y × z; at height z.
Eigen::Isometry3d wallCodePose(double x, double y, double z, double theta);
/// A ceiling marker's pose: z = (0, 0, -1), y = (cos θ, sin θ, 0), x = y × z; at height z.
Eigen::Isometry3d ceilingCodePose(double x, double y, double z, double theta);

/// The codes of a map: for each POI its doorplate on the wall it faces (cast from the POI along its
/// heading to the first wall within 3 m, else the nearest wall in any direction; the face 1 cm in
/// front of the wall, at 1.45 m, looking back into the room along the wall's normal), for each switching
/// node placed on the map its ArUco marker on the ceiling. Errors: unknown map, map not loaded.
Result<Scene> buildScene(const Project& project, const QString& projectPath, const QString& mapId,
                         const SceneOptions& options);

/// A code on a plain white plate (its quiet zone plus `marginM`), for stills.
SimCode plainCode(const SymbolMatrix& symbol, double widthM, int quietZoneModules, double marginM,
                  const Eigen::Isometry3d& pose);

} // namespace waymark::explore
