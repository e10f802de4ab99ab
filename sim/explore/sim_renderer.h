#pragma once

#include "sim_camera.h"
#include "sim_scene.h"

#include <opencv2/core.hpp>

#include <vector>

namespace waymark::explore {

/// Renders what the camera sees, as scene radiance (albedo under uniform light, linear, CV_32F; ceiling
/// lights above 1). Geometrically exact: each pixel's ray comes from the distorted camera model
/// (undistorted once per camera with SimCamera::undistort), and a code's pixels are area-sampled: a pixel
/// whose footprint on the code plane lies inside one colour is that colour, a pixel on an edge or corner
/// of modules larger than itself is supersampled 16 × 16 (8 × 8 where modules are smaller than a pixel),
/// so an edge falls where it truly is to a few hundredths of a pixel.
class FrameRenderer {
public:
    FrameRenderer(const SimCamera& camera, const CameraRig& rig);

    /// The scene from a robot base pose on the floor: walls, floor and ceiling, then the codes.
    void render(const Scene& scene, const Pose2D& base, cv::Mat& radiance);
    /// Codes only, from any camera pose (T_map←camera), over `radiance` (filled with `background` first
    /// when `clear`): for stills.
    void renderCodes(const std::vector<const SimCode*>& codes, const Eigen::Isometry3d& cameraInMap,
                     cv::Mat& radiance, bool clear, float background = 0.3f);

    const SimCamera& camera() const { return m_camera; }

private:
    void renderBackground(const Scene& scene, const Pose2D& base, cv::Mat& radiance);
    void renderCode(const SimCode& code, const Eigen::Isometry3d& cameraInMap, cv::Mat& radiance);

    SimCamera m_camera;
    CameraRig m_rig;
    int m_w = 0, m_h = 0;
    // Normalised undistorted coordinates of every pixel corner ((w + 1) × (h + 1), corner (i, j) at pixel
    // (i - 0.5, j - 0.5)) and centre.
    std::vector<float> m_cornerX, m_cornerY;
    // Per pixel, the ray in the yawed base frame: horizontal angle bin, cos/sin of the angle, horizontal
    // length, vertical component, horizontal distance to the floor or ceiling, footprint per unit depth.
    std::vector<int> m_bin;
    std::vector<float> m_cos, m_sin, m_h2, m_dz, m_rhoPlane, m_footprint;
    int m_bins = 0;
    double m_binMin = 0.0, m_binStep = 0.0;
    // Per frame.
    std::vector<float> m_depth; // ray parameter (camera z depth) of the background, per pixel
    std::vector<double> m_binDistance;
    std::vector<Point2D> m_binPoint, m_binNormal;
    std::vector<float> m_a, m_b, m_t; // code-plane coordinates of the corners of a code's bounding box
};

} // namespace waymark::explore
