#pragma once

#include <opencv2/core.hpp>

#include <cstdint>

namespace waymark::explore {

/// What the camera does to the scene's radiance: uneven light and auto-exposure, the tone curve, optical
/// and motion blur, sensor noise and 8-bit quantisation. The tone curve comes before the blur (as if the
/// blur were in display space), so that a blurred edge stays where the geometry puts it.
struct SensorOptions {
    double blurSigmaPx = 0.8; ///< Gaussian optical blur (σ, pixels); 0 for none
    double noiseSigma = 2.0;  ///< grey levels (σ)
    double exposureS = 0.01;  ///< motion blur integrates the motion over this
    double gamma = 2.2;
    bool unevenLight = true; ///< a smooth gradient across the image, vignetting, exposure drift
    bool motionBlur = true;
};

/// The light of one frame: a smooth function of time (so consecutive frames change slowly).
struct FrameLight {
    double gain = 1.0;      ///< auto-exposure
    double gradientX = 0.0; ///< relative change from the image centre to its right edge
    double gradientY = 0.0;
    double vignetting = 0.0; ///< relative darkening at the corners
    static FrameLight at(double t, std::uint64_t seed);
};

/// The 8-bit grey image: `motionPx` is how far the image centre moves during the exposure (a line
/// kernel along it, centred on the frame's time). `noiseSeed` makes the noise reproducible.
cv::Mat applySensor(const cv::Mat& radiance, const SensorOptions& options, const FrameLight& light,
                    const cv::Vec2d& motionPx, std::uint64_t noiseSeed);

} // namespace waymark::explore
