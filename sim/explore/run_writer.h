#pragma once

#include "sim_camera.h"

#include "model/geometry.h"
#include "model/result.h"

#include <QJsonObject>
#include <QString>

#include <vector>

namespace waymark::explore {

/// The shortest text that reads back as the same double ("0.2", "525", "-0.12").
QString number(double value);

/// camera.yaml as ROS camera_info YAML (image_width, image_height, camera_name, camera_matrix,
/// distortion_model plumb_bob, distortion_coefficients [k1, k2, p1, p2, k3], rectification_matrix,
/// projection_matrix), or as OpenCV FileStorage YAML (%YAML:1.0, camera_matrix and
/// distortion_coefficients as !!opencv-matrix, written by cv::FileStorage itself).
QByteArray cameraInfoYaml(const SimCamera& camera, const QString& cameraName);
QByteArray openCvCalibrationYaml(const SimCamera& camera);
/// rig.yaml: camera_in_base {translation, quaternion [qx, qy, qz, qw]} and time_offset_s.
QByteArray rigYaml(const CameraRig& rig);

struct StampedPose {
    double t = 0.0; ///< seconds (absolute)
    Pose2D pose;
};
/// trajectory.txt in the TUM format: `timestamp tx ty tz qx qy qz qw`, a `#` header.
QByteArray tumTrajectory(const std::vector<StampedPose>& poses);

struct StampedImage {
    double t = 0.0;
    QString file; ///< relative to the run's folder
};
/// images.txt as TUM's rgb.txt: `timestamp filename`, `#` comments.
QByteArray imageList(const std::vector<StampedImage>& images);

/// Writes `content` atomically (QSaveFile).
Status writeFileAtomically(const QString& path, const QByteArray& content);

} // namespace waymark::explore
