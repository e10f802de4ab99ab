#pragma once

#include "code_sighting.h"
#include "geometry.h"

#include <Eigen/Geometry>

#include <optional>
#include <vector>

namespace waymark {

/// Where a robot is, from one sighting of a code whose pose on a map is known.
struct CodeFix {
    Pose2D pose;                 ///< the robot's base on the map
    double heightM = 0.0;        ///< the base's height the sighting implies (≈ 0 for a good fix)
    double tiltRad = 0.0;        ///< how far the base would lean (≈ 0 for a good fix)
    double reprojectionPx = 0.0; ///< of the IPPE solution used
    /// Both IPPE solutions give an upright robot on the floor: the fix may be the mirror image of the
    /// true one (a code seen level and from the side); another sighting settles it.
    bool ambiguous = false;
};

/// The robot's pose from a code sighting: map←base = map←code · (camera←code)⁻¹ · (base←camera)⁻¹, for
/// the IPPE solution that leaves the robot upright (and, when the code's height is known, on the floor).
/// nullopt when neither solution does (a wrong code pose or a bad detection).
std::optional<CodeFix> localizeFromCode(const std::vector<SquarePoseCandidate>& candidates,
                                        const Eigen::Isometry3d& codeInMap,
                                        const Eigen::Isometry3d& cameraInBase, bool codeHeightKnown);

} // namespace waymark
