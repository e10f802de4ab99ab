#pragma once

#include "model/camera_model.h"
#include "model/result.h"

#include <Eigen/Geometry>

#include <QString>

namespace waymark {

/// Reads a camera calibration in either of the two forms calibration tools write:
/// - ROS `camera_info` YAML (camera_calibration, kalibr exports): `image_width`, `image_height`,
///   `camera_matrix {rows: 3, cols: 3, data: [...]}`, `distortion_model` (plumb_bob or
///   rational_polynomial), `distortion_coefficients {rows, cols, data}`, `projection_matrix`;
/// - OpenCV `FileStorage` YAML (`%YAML:1.0`, `camera_matrix: !!opencv-matrix {rows, cols, dt, data}`,
///   `distortion_coefficients`, and `image_width`/`image_height` when present).
/// Errors name the file, the field and its line.
Result<CameraModel> readCameraCalibration(const QString& path);

/// Where the camera sits on the robot (`rig.yaml`): the camera's optical frame (x right, y down,
/// z forward) in the robot's base frame (REP 103: x forward, y left, z up), and the offset added to image
/// time stamps to put them on the trajectory's clock.
struct CameraRig {
    Eigen::Isometry3d cameraInBase = Eigen::Isometry3d::Identity();
    double timeOffsetS = 0.0;
};

/// Reads `rig.yaml`: `camera_in_base: {translation: [x, y, z], quaternion: [qx, qy, qz, qw]}` and an
/// optional `time_offset_s`.
Result<CameraRig> readCameraRig(const QString& path);

} // namespace waymark
