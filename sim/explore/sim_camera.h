#pragma once

#include <Eigen/Geometry>

#include <QString>

#include <optional>
#include <vector>

namespace waymark::explore {

/// A pinhole camera with plumb_bob (Brown–Conrady) distortion, as ROS camera_info and OpenCV define it:
/// x' = x(1 + k1 r² + k2 r⁴ + k3 r⁶) + 2 p1 x y + p2 (r² + 2x²), y' likewise with p1/p2 swapped;
/// u = fx x' + cx, v = fy y' + cy. Pixel centres are at integer coordinates (OpenCV's convention).
struct SimCamera {
    int width = 640;
    int height = 480;
    double fx = 525.0;
    double fy = 525.0;
    double cx = 319.5;
    double cy = 239.5;
    double k1 = 0.0, k2 = 0.0, p1 = 0.0, p2 = 0.0, k3 = 0.0;

    /// The default camera of a resolution: 640x480 (fx = fy = 525) or 1280x800 (fx = fy = 900), with a
    /// mild barrel distortion as a real wide-ish lens has. Nullopt for another resolution.
    static std::optional<SimCamera> forResolution(int width, int height);

    /// Normalised (undistorted) image coordinates to distorted pixel coordinates.
    Eigen::Vector2d distort(const Eigen::Vector2d& normalized) const;
    /// The inverse of distort (Newton's method on the forward model, to 1e-12).
    Eigen::Vector2d undistort(const Eigen::Vector2d& pixel) const;
    /// A point in the camera's optical frame (x right, y down, z forward) to pixel coordinates; nullopt
    /// behind the camera or so far outside the field of view that the distortion polynomial no longer
    /// maps it monotonically.
    std::optional<Eigen::Vector2d> project(const Eigen::Vector3d& pointInCamera) const;
    bool insideImage(const Eigen::Vector2d& pixel) const {
        return pixel.x() > -0.5 && pixel.y() > -0.5 && pixel.x() < width - 0.5 && pixel.y() < height - 0.5;
    }
    std::vector<double> distortion() const { return {k1, k2, p1, p2, k3}; }

    /// The largest |x| and |y| of normalised coordinates that project into the image (with a margin).
    double maxNormalizedX() const;
    double maxNormalizedY() const;
};

/// Where the camera sits on the robot: T_base←camera. The base frame is REP 103 (x forward, y left,
/// z up), the camera's optical frame x right, y down, z forward.
struct CameraRig {
    Eigen::Isometry3d cameraInBase = Eigen::Isometry3d::Identity();
    double timeOffsetS = 0.0;

    /// The simulator's rig: 0.2 m forward, 1.0 m up, looking forward and pitched up by `pitchUpDeg`.
    static CameraRig forwardLooking(double pitchUpDeg = 15.0);
};

/// The camera's pose in the map (T_map←camera) for a base pose (x, y, yaw) on the floor.
Eigen::Isometry3d cameraInMap(const CameraRig& rig, double x, double y, double yaw);

} // namespace waymark::explore
