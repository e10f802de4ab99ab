#pragma once

#include "camera_model.h"
#include "code_sighting.h"

#include <Eigen/Core>

#include <limits>
#include <optional>
#include <vector>

namespace waymark {

struct FusionOptions {
    double maxViewAngleRad = 1.2217;    ///< 70°: a code seen more obliquely is not trusted
    double minSidePx = 18.0;            ///< a code smaller in the image is not trusted
    double mountingToleranceRad = 0.35; ///< a pose further from the mounting (20°) is the wrong solution
    double outlierPx = 3.0;     ///< a sighting whose corners miss by more (RMS) after the fit is dropped
    double cornerNoisePx = 1.0; ///< the corners' own noise (one standard deviation)
    /// How uncertain a frame's time stamp is against the path (clocks, exposure; one standard deviation).
    /// With the corners' image velocity it gives each sighting an error that moves its four corners
    /// together, which the fit does not hold against the code (a robot driving towards a ceiling marker
    /// with a late stamp sees it lower, not the marker lower).
    double timeUncertaintyS = 0.05;
};

/// Why a sighting did not count.
enum class SightingVerdict { Used, TooSmall, TooOblique, WrongMounting, Outlier };

/// A code's pose on the map from all its sightings.
struct FusedCode {
    CodeMounting mounting = CodeMounting::Wall;
    Eigen::Vector3d position = Eigen::Vector3d::Zero(); ///< the code's centre
    double yaw = 0.0;         ///< wall: the direction its face looks; ceiling: where its printed top points
    double stdXyM = 0.0;      ///< standard deviation of the position in the plane
    double stdThetaRad = 0.0; ///< standard deviation of the yaw
    int used = 0;             ///< the sightings the pose rests on
    double rmsReprojectionPx = 0.0;
    std::vector<SightingVerdict> verdicts; ///< one per sighting given
    /// Each used sighting's own single-view estimate (position, yaw), for display and error analysis.
    std::vector<std::pair<Eigen::Vector3d, double>> singleViews;
    /// Every sighting's own estimate: the IPPE solution nearest the fused yaw, its distance and viewing
    /// angle (NaN position when it had no solution).
    struct SightingEstimate {
        Eigen::Vector3d position = Eigen::Vector3d::Constant(std::numeric_limits<double>::quiet_NaN());
        double yaw = 0.0;
        double distanceM = 0.0;
        double viewAngleRad = 0.0;
    };
    std::vector<SightingEstimate> estimates; ///< one per sighting given

    Eigen::Isometry3d pose() const;
};

/// Fuses the sightings of one code of printed side `widthM`: each sighting's two IPPE solutions are
/// tested against the mounting (the wrong one tilts the code off its wall or ceiling), sightings too small,
/// too oblique or matching neither solution are set aside; the remaining ones give a robust first
/// estimate (median position, yaw by the largest consensus on the circle, which also settles sightings
/// whose two solutions both fit the mounting), which a least-squares fit of all their corners refines
/// (four parameters x, y, z, yaw; robot poses fixed; Huber-weighted; outliers dropped and refitted).
/// nullopt when no sighting is usable.
std::optional<FusedCode> fuseCodeSightings(const std::vector<CodeSighting>& sightings, CodeMounting mounting,
                                           double widthM, const CameraModel& camera,
                                           const FusionOptions& options = {});

/// The angle between a code's face normal and the direction from the code to the camera (0 = head-on).
double viewingAngle(const Eigen::Isometry3d& cameraFromCode);

} // namespace waymark
