#pragma once

#include "sim_camera.h"

#include "io/code_symbol.h"
#include "model/result.h"

#include <Eigen/Geometry>
#include <opencv2/core.hpp>

#include <QJsonObject>
#include <QString>

#include <array>
#include <cstdint>

namespace waymark::explore {

/// How one photo of a printed Data Matrix is taken: what it is printed on and how the light and the
/// camera treat it.
struct PhotoSetup {
    QString text;
    double widthM = 0.05;
    double curvatureRadiusM = 0.0; ///< 0: flat; else printed around a cylinder about the code's vertical axis
    double viewAngleDeg = 0.0;     ///< off the code's normal
    double inkAlbedo = 0.05;
    double paperAlbedo = 0.85;
    int glareSpots = 0;
    double glareStrength = 0.0; ///< added radiance at a spot's centre
    double blurSigmaPx = 0.8;
    double noiseSigma = 2.0;
    double lightGradient = 0.0; ///< relative change across the image
    int jpegQuality = 90;
};

struct Photo {
    cv::Mat image;                          ///< 8-bit grey, as written
    std::array<Eigen::Vector2d, 4> corners; ///< TL, TR, BR, BL of the symbol as printed
    PhotoSetup setup;
};

/// A random photo (from the seed): a code of random text and size, flat or curved, seen from a random
/// angle and roll, with glare, low contrast, uneven light, blur, noise.
Photo simulatePhoto(const SimCamera& camera, std::uint64_t seed, int index);

/// `count` photos into `dir` (photo-000.jpg …) and truth.json: {"photos": [{"image", "text", "corners",
/// and the setup: "width_mm", "curvature_radius_m", "view_angle_deg", "contrast", "glare_spots",
/// "blur_px", "noise", "jpeg_quality"}]}.
Status writePhotoSet(const QString& dir, int count, std::uint64_t seed);

} // namespace waymark::explore
