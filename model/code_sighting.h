#pragma once

#include <Eigen/Geometry>

#include <QString>

#include <array>
#include <vector>

namespace waymark {

/// How a code hangs in the building, which fixes two of its three angles: a doorplate on a vertical
/// wall (its face looks horizontally into the room), a ceiling marker looking straight down.
enum class CodeMounting { Wall, Ceiling };

/// Four image points in the order top-left, top-right, bottom-right, bottom-left of the code as printed.
using CornerQuad = std::array<Eigen::Vector2d, 4>;

/// One of the two poses a planar square's four corners admit (IPPE), with its reprojection error.
struct SquarePoseCandidate {
    Eigen::Isometry3d cameraFromCode = Eigen::Isometry3d::Identity();
    double reprojectionPx = 0.0; ///< RMS over the four corners, ideal pixels
};

/// One sighting of one code in one frame, with everything the fusion needs.
struct CodeSighting {
    int frame = -1;      ///< index into the run's frames
    double time = 0.0;   ///< on the trajectory's clock
    CornerQuad corners;  ///< ideal (undistorted) pixels
    double sidePx = 0.0; ///< the code's side length in the image
    std::vector<SquarePoseCandidate> candidates;
    Eigen::Isometry3d mapFromCamera = Eigen::Isometry3d::Identity(); ///< the robot's pose times the rig's
    /// How fast the code's corners move in the image as the robot moves (pixels a second, x and y of the
    /// four corners): a time stamp off by δt puts all four off by δt times this, together. The fusion
    /// weighs each sighting's residuals with that correlated error (see FusionOptions::timeUncertaintyS).
    Eigen::Matrix<double, 8, 1> cornerVelocity = Eigen::Matrix<double, 8, 1>::Zero();
};

/// The code's own frame in the map for a mounting and a yaw: x to the right as printed, y up as printed,
/// z out of the face. A wall code's face looks along yaw (y is world up); a ceiling code's face looks
/// down and its printed top points along yaw.
Eigen::Matrix3d mountedCodeRotation(CodeMounting mounting, double yaw);

/// The yaw of a code frame under a mounting (inverse of mountedCodeRotation for its own rotations), and
/// how far (radians) the rotation is from that mounting.
double mountedYaw(CodeMounting mounting, const Eigen::Matrix3d& codeInMap);
double mountingError(CodeMounting mounting, const Eigen::Matrix3d& codeInMap);

/// The corners of a code of side `width` in its own frame, in CornerQuad order.
std::array<Eigen::Vector3d, 4> codeCornerPoints(double width);

} // namespace waymark
