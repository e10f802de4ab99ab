#include "sim_sensor.h"

#include <opencv2/imgproc.hpp>

#include <cmath>
#include <numbers>
#include <vector>

namespace waymark::explore {

FrameLight FrameLight::at(double t, std::uint64_t seed) {
    // Phases from the seed; periods of a few seconds to half a minute, as lights and auto-exposure wander.
    auto phase = [&](int k) {
        return double((seed * 2654435761ULL + std::uint64_t(k) * 40503ULL) % 6283) / 1000.0;
    };
    const double tau = 2.0 * std::numbers::pi;
    FrameLight l;
    // Exposed so that white paper comes out near 200 of 255 (ceiling lights saturate).
    l.gain =
        0.75 * (1.0 + 0.10 * std::sin(tau * t / 23.0 + phase(1)) + 0.05 * std::sin(tau * t / 7.3 + phase(2)));
    l.gradientX = 0.18 * std::sin(tau * t / 17.0 + phase(3));
    l.gradientY = 0.12 * std::sin(tau * t / 11.0 + phase(4));
    l.vignetting = 0.25;
    return l;
}

namespace {

const std::vector<float>& toneTable(double gamma) {
    static thread_local std::vector<float> table;
    static thread_local double tableGamma = 0.0;
    if (tableGamma != gamma) {
        table.resize(65537);
        for (int i = 0; i <= 65536; ++i)
            table[std::size_t(i)] = float(255.0 * std::pow(i / 65536.0, 1.0 / gamma));
        tableGamma = gamma;
    }
    return table;
}

cv::Mat lineKernel(const cv::Vec2d& m) {
    const double length = std::hypot(m[0], m[1]);
    const int half = int(std::ceil(length / 2)) + 1;
    cv::Mat k = cv::Mat::zeros(2 * half + 1, 2 * half + 1, CV_32F);
    const int steps = std::max(8, int(std::ceil(length * 8)));
    for (int i = 0; i <= steps; ++i) {
        const double f = double(i) / steps - 0.5;
        const double x = half + f * m[0], y = half + f * m[1];
        const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
        const double fx = x - x0, fy = y - y0;
        k.at<float>(y0, x0) += float((1 - fx) * (1 - fy));
        k.at<float>(y0, x0 + 1) += float(fx * (1 - fy));
        k.at<float>(y0 + 1, x0) += float((1 - fx) * fy);
        k.at<float>(y0 + 1, x0 + 1) += float(fx * fy);
    }
    return k / cv::sum(k)[0];
}

} // namespace

cv::Mat applySensor(const cv::Mat& radiance, const SensorOptions& options, const FrameLight& light,
                    const cv::Vec2d& motionPx, std::uint64_t noiseSeed) {
    const int w = radiance.cols, h = radiance.rows;
    const std::vector<float>& tone = toneTable(options.gamma);
    cv::Mat display(h, w, CV_32F);
    for (int v = 0; v < h; ++v) {
        const float* in = radiance.ptr<float>(v);
        float* out = display.ptr<float>(v);
        const double y = (2.0 * v / (h - 1) - 1.0);
        for (int u = 0; u < w; ++u) {
            double e = in[u];
            if (options.unevenLight) {
                const double x = (2.0 * u / (w - 1) - 1.0);
                e *= light.gain * (1.0 + light.gradientX * x + light.gradientY * y) *
                     (1.0 - light.vignetting * 0.5 * (x * x + y * y));
            }
            out[u] = tone[std::size_t(std::clamp(e, 0.0, 1.0) * 65536.0 + 0.5)];
        }
    }
    if (options.blurSigmaPx > 0)
        cv::GaussianBlur(display, display, cv::Size(0, 0), options.blurSigmaPx, options.blurSigmaPx,
                         cv::BORDER_REFLECT);
    if (options.motionBlur && std::hypot(motionPx[0], motionPx[1]) > 0.25)
        cv::filter2D(display, display, -1, lineKernel(motionPx), cv::Point(-1, -1), 0, cv::BORDER_REFLECT);
    if (options.noiseSigma > 0) {
        cv::Mat noise(h, w, CV_32F);
        cv::RNG rng(noiseSeed);
        rng.fill(noise, cv::RNG::NORMAL, 0.0, options.noiseSigma);
        display += noise;
    }
    cv::Mat grey;
    display.convertTo(grey, CV_8U); // rounds and saturates
    return grey;
}

} // namespace waymark::explore
