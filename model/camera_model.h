#pragma once

#include <Eigen/Core>

#include <QString>

#include <vector>

namespace waymark {

/// The lens distortion models a calibration names (ROS camera_info's `distortion_model`).
enum class DistortionModel {
    PlumbBob,           ///< k1 k2 p1 p2 [k3]: OpenCV's five-parameter radial-tangential model
    RationalPolynomial, ///< k1 k2 p1 p2 k3 k4 k5 k6: OpenCV's eight-parameter model
};
QString toString(DistortionModel model);

/// A calibrated camera: the pinhole intrinsics and the distortion of the raw images it takes.
struct CameraModel {
    int width = 0;
    int height = 0;
    double fx = 0.0;
    double fy = 0.0;
    double cx = 0.0;
    double cy = 0.0;
    DistortionModel distortionModel = DistortionModel::PlumbBob;
    std::vector<double> distortion; ///< in OpenCV's order; empty or all zero for an ideal lens

    /// The ideal (undistorted) pixel where a point in the camera's optical frame (x right, y down,
    /// z forward) is seen; valid only for z > 0.
    Eigen::Vector2d project(const Eigen::Vector3d& pointInCamera) const {
        return {fx * pointInCamera.x() / pointInCamera.z() + cx,
                fy * pointInCamera.y() / pointInCamera.z() + cy};
    }
    /// The unit viewing ray through an ideal pixel.
    Eigen::Vector3d ray(const Eigen::Vector2d& idealPixel) const {
        return Eigen::Vector3d((idealPixel.x() - cx) / fx, (idealPixel.y() - cy) / fy, 1.0).normalized();
    }
    bool hasDistortion() const {
        for (double d : distortion)
            if (d != 0.0)
                return true;
        return false;
    }
};

} // namespace waymark
