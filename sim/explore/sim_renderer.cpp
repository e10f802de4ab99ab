#include "sim_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace waymark::explore {

namespace {

constexpr int kSupersample = 16;
constexpr double kMaxWallDistanceM = 40.0;

float hash01(std::int64_t a, std::int64_t b) {
    std::uint64_t h = std::uint64_t(a) * 0x9e3779b97f4a7c15ULL ^ (std::uint64_t(b) + 0x632be59bd9b4e019ULL);
    h ^= h >> 31;
    h *= 0xbf58476d1ce4e5b9ULL;
    h ^= h >> 29;
    return float(h >> 40) / float(1 << 24);
}

/// The fraction of [x - f/2, x + f/2] covered by stripes [k·period, k·period + width): a box-filtered
/// grid line, so that tile joints neither alias nor vanish at a distance.
float stripeCoverage(double x, double period, double width, double footprint) {
    auto integral = [&](double v) {
        const double k = std::floor(v / period);
        return k * width + std::min(v - k * period, width);
    };
    if (footprint < 1e-6) {
        const double r = x - std::floor(x / period) * period;
        return r < width ? 1.0f : 0.0f;
    }
    return float(
        std::clamp((integral(x + footprint / 2) - integral(x - footprint / 2)) / footprint, 0.0, 1.0));
}

float floorTexture(double x, double y, double f) {
    const double tile = 0.5;
    const float base =
        0.40f +
        0.06f * (hash01(std::int64_t(std::floor(x / tile)), std::int64_t(std::floor(y / tile))) - 0.5f);
    const float cx = stripeCoverage(x, tile, 0.006, f), cy = stripeCoverage(y, tile, 0.006, f);
    const float c = cx + cy - cx * cy;
    return base * (1 - c) + 0.22f * c;
}

float ceilingTexture(double x, double y, double f) {
    const double panel = 0.6;
    const std::int64_t ix = std::int64_t(std::floor(x / panel)), iy = std::int64_t(std::floor(y / panel));
    if (((ix % 6) + 6) % 6 == 2 && ((iy % 4) + 4) % 4 == 1)
        return 1.6f; // a light fitting
    const float base = 0.76f + 0.03f * (hash01(ix + 7919, iy) - 0.5f);
    const float cx = stripeCoverage(x, panel, 0.02, f), cy = stripeCoverage(y, panel, 0.02, f);
    const float c = cx + cy - cx * cy;
    return base * (1 - c) + 0.55f * c;
}

float wallTexture(double s, double z, double f) {
    if (z < 0.12)
        return 0.2f; // skirting
    if (z > 0.88 && z < 0.94)
        return 0.34f; // a hand rail
    const double panel = 1.2;
    const float base = 0.5f + 0.05f * (hash01(std::int64_t(std::floor(s / panel)), 17) - 0.5f);
    const float c = stripeCoverage(s, panel, 0.004, f);
    return base * (1 - c) + 0.45f * c;
}

float sampleBilinear(const cv::Mat& m, double x, double y) {
    x = std::clamp(x, 0.0, double(m.cols - 1));
    y = std::clamp(y, 0.0, double(m.rows - 1));
    const int x0 = std::max(0, std::min(int(x), m.cols - 2)), y0 = std::max(0, std::min(int(y), m.rows - 2));
    const int x1 = std::min(x0 + 1, m.cols - 1), y1 = std::min(y0 + 1, m.rows - 1);
    const float fx = float(x - x0), fy = float(y - y0);
    const float* r0 = m.ptr<float>(y0);
    const float* r1 = m.ptr<float>(y1);
    return (1 - fy) * ((1 - fx) * r0[x0] + fx * r0[x1]) + fy * ((1 - fx) * r1[x0] + fx * r1[x1]);
}

/// What one point of a code's plate looks like (code-frame metres).
class PlateLookup {
public:
    PlateLookup(const SimCode& code)
        : m_code(code)
        , m_w(code.widthM)
        , m_h(code.heightM())
        , m_m(code.moduleM())
        , m_q(code.quietZoneModules) {}

    bool onPlate(double a, double b) const {
        return a >= m_code.plateLeft && a < m_code.plateRight && b >= m_code.plateBottom &&
               b < m_code.plateTop;
    }
    int col(double a) const { return int(std::floor((a + m_w / 2) / m_m)); }
    int row(double b) const { return int(std::floor((m_h / 2 - b) / m_m)); }
    bool inQuietSquare(int c, int r) const {
        return c >= -m_q && r >= -m_q && c < m_code.symbol.cols + m_q && r < m_code.symbol.rows + m_q;
    }
    float cell(int c, int r) const {
        if (c >= 0 && r >= 0 && c < m_code.symbol.cols && r < m_code.symbol.rows)
            return m_code.symbol.dark(r, c) ? float(kInkAlbedo) : float(kPaperAlbedo);
        return float(kPaperAlbedo);
    }
    float texture(double a, double b, int level) const {
        if (m_code.plateTexture.empty())
            return float(kPaperAlbedo);
        const cv::Mat& t = m_code.plateTexture[std::size_t(level)];
        const double scale = m_code.texelsPerMetre / double(1 << level);
        return sampleBilinear(t, (a - m_code.plateLeft) * scale - 0.5, (m_code.plateTop - b) * scale - 0.5);
    }
    int level(double footprintM) const {
        if (m_code.plateTexture.empty())
            return 0;
        const double texels = footprintM * m_code.texelsPerMetre;
        int l = texels > 1 ? int(std::floor(std::log2(texels))) : 0;
        return std::clamp(l, 0, int(m_code.plateTexture.size()) - 1);
    }
    /// Any point: the background outside the plate.
    float at(double a, double b, float background, int level) const {
        if (!onPlate(a, b))
            return background;
        const int c = col(a), r = row(b);
        if (inQuietSquare(c, r))
            return cell(c, r);
        return texture(a, b, level);
    }

private:
    const SimCode& m_code;
    double m_w, m_h, m_m;
    int m_q;
};

} // namespace

FrameRenderer::FrameRenderer(const SimCamera& camera, const CameraRig& rig)
    : m_camera(camera)
    , m_rig(rig)
    , m_w(camera.width)
    , m_h(camera.height) {
    const std::size_t corners = std::size_t(m_w + 1) * std::size_t(m_h + 1);
    m_cornerX.resize(corners);
    m_cornerY.resize(corners);
    for (int j = 0; j <= m_h; ++j)
        for (int i = 0; i <= m_w; ++i) {
            const Eigen::Vector2d n = camera.undistort({i - 0.5, j - 0.5});
            m_cornerX[std::size_t(j) * std::size_t(m_w + 1) + std::size_t(i)] = float(n.x());
            m_cornerY[std::size_t(j) * std::size_t(m_w + 1) + std::size_t(i)] = float(n.y());
        }
    const std::size_t pixels = std::size_t(m_w) * std::size_t(m_h);
    m_bin.resize(pixels);
    m_cos.resize(pixels);
    m_sin.resize(pixels);
    m_h2.resize(pixels);
    m_dz.resize(pixels);
    m_rhoPlane.resize(pixels);
    m_footprint.resize(pixels);
    m_depth.resize(pixels);
    const Eigen::Matrix3d r = rig.cameraInBase.linear();
    const double cz = rig.cameraInBase.translation().z();
    std::vector<double> angles(pixels);
    double lo = 1e9, hi = -1e9;
    for (int v = 0; v < m_h; ++v)
        for (int u = 0; u < m_w; ++u) {
            const std::size_t i = std::size_t(v) * std::size_t(m_w) + std::size_t(u);
            const Eigen::Vector2d n = camera.undistort({double(u), double(v)});
            const Eigen::Vector3d d = r * Eigen::Vector3d(n.x(), n.y(), 1.0);
            const double h = std::hypot(d.x(), d.y());
            angles[i] = std::atan2(d.y(), d.x());
            lo = std::min(lo, angles[i]);
            hi = std::max(hi, angles[i]);
            m_cos[i] = float(d.x() / h);
            m_sin[i] = float(d.y() / h);
            m_h2[i] = float(h);
            m_dz[i] = float(d.z());
            const double rho = d.z() < -1e-9  ? h * cz / -d.z()
                               : d.z() > 1e-9 ? h * (kCeilingHeightM - cz) / d.z()
                                              : 1e9;
            m_rhoPlane[i] = float(std::min(rho, 1e9));
            const double len = d.norm();
            m_footprint[i] = float(len / camera.fx / std::max(std::abs(d.z()) / len, 0.2));
        }
    m_bins = 4 * m_w;
    m_binMin = lo;
    m_binStep = std::max(hi - lo, 1e-9) / m_bins;
    for (std::size_t i = 0; i < pixels; ++i)
        m_bin[i] = std::clamp(int((angles[i] - lo) / m_binStep), 0, m_bins - 1);
    m_binDistance.resize(std::size_t(m_bins));
    m_binPoint.resize(std::size_t(m_bins));
    m_binNormal.resize(std::size_t(m_bins));
}

void FrameRenderer::render(const Scene& scene, const Pose2D& base, cv::Mat& radiance) {
    renderBackground(scene, base, radiance);
    const Eigen::Isometry3d camera = cameraInMap(m_rig, base.x, base.y, base.theta);
    for (const SimCode& code : scene.codes)
        renderCode(code, camera, radiance);
}

void FrameRenderer::renderCodes(const std::vector<const SimCode*>& codes,
                                const Eigen::Isometry3d& cameraInMap, cv::Mat& radiance, bool clear,
                                float background) {
    if (clear || radiance.rows != m_h || radiance.cols != m_w || radiance.type() != CV_32F) {
        radiance.create(m_h, m_w, CV_32F);
        radiance.setTo(background);
        std::fill(m_depth.begin(), m_depth.end(), std::numeric_limits<float>::infinity());
    }
    for (const SimCode* code : codes)
        renderCode(*code, cameraInMap, radiance);
}

void FrameRenderer::renderBackground(const Scene& scene, const Pose2D& base, cv::Mat& radiance) {
    radiance.create(m_h, m_w, CV_32F);
    const Eigen::Vector3d cam = cameraInMap(m_rig, base.x, base.y, base.theta).translation();
    const Point2D from{cam.x(), cam.y()};
    for (int b = 0; b < m_bins; ++b) {
        const WallCaster::Hit hit =
            scene.walls->cast(from, base.theta + m_binMin + (b + 0.5) * m_binStep, kMaxWallDistanceM);
        m_binDistance[std::size_t(b)] = hit.distance;
        m_binNormal[std::size_t(b)] = hit.normal;
    }
    const double cy = std::cos(base.theta), sy = std::sin(base.theta);
    const double cz = cam.z();
    for (int v = 0; v < m_h; ++v) {
        float* out = radiance.ptr<float>(v);
        for (int u = 0; u < m_w; ++u) {
            const std::size_t i = std::size_t(v) * std::size_t(m_w) + std::size_t(u);
            const double ca = m_cos[i] * cy - m_sin[i] * sy, sa = m_sin[i] * cy + m_cos[i] * sy;
            const double wall = m_binDistance[std::size_t(m_bin[i])];
            if (wall < m_rhoPlane[i]) {
                const double t = wall / m_h2[i];
                const double z = cz + t * m_dz[i];
                const Point2D n = m_binNormal[std::size_t(m_bin[i])];
                const double s = (from.x + wall * ca) * -n.y + (from.y + wall * sa) * n.x;
                out[u] = wallTexture(s, z, t * m_footprint[i] * 0.5);
                m_depth[i] = float(t);
            } else {
                const double rho = m_rhoPlane[i];
                const double t = rho / m_h2[i];
                const double x = from.x + rho * ca, y = from.y + rho * sa;
                out[u] = m_dz[i] < 0 ? floorTexture(x, y, t * m_footprint[i])
                                     : ceilingTexture(x, y, t * m_footprint[i]);
                m_depth[i] = float(t);
            }
        }
    }
}

void FrameRenderer::renderCode(const SimCode& code, const Eigen::Isometry3d& cameraInMap, cv::Mat& radiance) {
    const Eigen::Isometry3d codeFromCamera = code.pose.inverse() * cameraInMap;
    const Eigen::Vector3d o = codeFromCamera.translation();
    if (o.z() <= 0.005 || o.norm() > 30.0)
        return; // behind the printed face, or too far to matter
    const Eigen::Matrix3d rot = codeFromCamera.linear();
    const Eigen::Isometry3d cameraFromCode = codeFromCamera.inverse();

    // The plate's bounding box in the image, from its outline (a partly unprojectable plate: the whole
    // image).
    int u0 = m_w, v0 = m_h, u1 = -1, v1 = -1;
    bool whole = false;
    constexpr int kEdgeSamples = 12;
    const double xs[2] = {code.plateLeft, code.plateRight}, ys[2] = {code.plateBottom, code.plateTop};
    for (int e = 0; e < 4 && !whole; ++e)
        for (int k = 0; k <= kEdgeSamples; ++k) {
            const double f = double(k) / kEdgeSamples;
            const double a = e < 2 ? xs[0] + f * (xs[1] - xs[0]) : xs[e - 2];
            const double b = e < 2 ? ys[e] : ys[0] + f * (ys[1] - ys[0]);
            const auto p = m_camera.project(cameraFromCode * Eigen::Vector3d(a, b, 0));
            if (!p) {
                whole = true;
                break;
            }
            u0 = std::min(u0, int(std::floor(p->x())) - 2);
            u1 = std::max(u1, int(std::ceil(p->x())) + 2);
            v0 = std::min(v0, int(std::floor(p->y())) - 2);
            v1 = std::max(v1, int(std::ceil(p->y())) + 2);
        }
    if (whole) {
        u0 = v0 = 0;
        u1 = m_w - 1;
        v1 = m_h - 1;
    }
    u0 = std::max(u0, 0);
    v0 = std::max(v0, 0);
    u1 = std::min(u1, m_w - 1);
    v1 = std::min(v1, m_h - 1);
    if (u0 > u1 || v0 > v1)
        return;

    // Code-plane coordinates and depths of the box's pixel corners.
    const int bw = u1 - u0 + 2, bh = v1 - v0 + 2;
    m_a.resize(std::size_t(bw) * std::size_t(bh));
    m_b.resize(m_a.size());
    m_t.resize(m_a.size());
    for (int j = 0; j < bh; ++j)
        for (int i = 0; i < bw; ++i) {
            const std::size_t c = std::size_t(v0 + j) * std::size_t(m_w + 1) + std::size_t(u0 + i);
            const Eigen::Vector3d r = rot * Eigen::Vector3d(m_cornerX[c], m_cornerY[c], 1.0);
            const std::size_t k = std::size_t(j) * std::size_t(bw) + std::size_t(i);
            if (r.z() >= -1e-12) {
                m_t[k] = -1.0f;
                continue;
            }
            const double t = -o.z() / r.z();
            m_t[k] = float(t);
            m_a[k] = float(o.x() + t * r.x());
            m_b[k] = float(o.y() + t * r.y());
        }

    const PlateLookup plate(code);
    const double m = code.moduleM();
    const double qw = code.widthM / 2 + code.quietZoneModules * m,
                 qh = code.heightM() / 2 + code.quietZoneModules * m;
    for (int v = v0; v <= v1; ++v) {
        float* out = radiance.ptr<float>(v);
        for (int u = u0; u <= u1; ++u) {
            const std::size_t k00 = std::size_t(v - v0) * std::size_t(bw) + std::size_t(u - u0);
            const std::size_t k10 = k00 + 1, k01 = k00 + std::size_t(bw), k11 = k01 + 1;
            if (m_t[k00] < 0 || m_t[k10] < 0 || m_t[k01] < 0 || m_t[k11] < 0)
                continue;
            const double a[4] = {m_a[k00], m_a[k10], m_a[k01], m_a[k11]};
            const double b[4] = {m_b[k00], m_b[k10], m_b[k01], m_b[k11]};
            const double amin = std::min({a[0], a[1], a[2], a[3]}), amax = std::max({a[0], a[1], a[2], a[3]});
            const double bmin = std::min({b[0], b[1], b[2], b[3]}), bmax = std::max({b[0], b[1], b[2], b[3]});
            if (amax < code.plateLeft || amin >= code.plateRight || bmax < code.plateBottom ||
                bmin >= code.plateTop)
                continue;
            const std::size_t pixel = std::size_t(v) * std::size_t(m_w) + std::size_t(u);
            const double depth = 0.25 * (m_t[k00] + m_t[k10] + m_t[k01] + m_t[k11]);
            if (depth > m_depth[pixel] + 1e-3)
                continue; // behind a wall
            const float background = out[u];
            const int level = plate.level(std::max(amax - amin, bmax - bmin));
            const bool insidePlate = plate.onPlate(amin, bmin) && plate.onPlate(amax, bmax);
            float value = 0.0f;
            bool done = false;
            // 16 × 16 samples where a pixel holds an edge or corner of modules bigger than itself (the
            // edges a detector measures); 8 × 8 where modules are smaller than a pixel (no edge to place).
            int samples = kSupersample;
            if (amin >= -qw && amax < qw && bmin >= -qh && bmax < qh) {
                // Inside the code and its quiet zone: one colour when every cell the footprint can touch is.
                const int c0 = plate.col(amin), c1 = plate.col(amax), r0 = plate.row(bmax),
                          r1 = plate.row(bmin);
                if (c1 - c0 > 1 || r1 - r0 > 1)
                    samples = kSupersample / 2;
                if ((c1 - c0 + 1) * (r1 - r0 + 1) <= 16) {
                    const float first = plate.cell(c0, r0);
                    bool uniform = true;
                    for (int r = r0; r <= r1 && uniform; ++r)
                        for (int c = c0; c <= c1 && uniform; ++c)
                            uniform = plate.cell(c, r) == first;
                    if (uniform) {
                        value = first;
                        done = true;
                    }
                }
            } else if (insidePlate && (amax < -qw || amin >= qw || bmax < -qh || bmin >= qh)) {
                value = plate.texture(0.25 * (a[0] + a[1] + a[2] + a[3]), 0.25 * (b[0] + b[1] + b[2] + b[3]),
                                      level);
                done = true;
            }
            if (!done) {
                // Area sampling over the pixel's footprint (bilinear in the corners' plane coordinates:
                // over one pixel the projective map is linear to far below a hundredth of a pixel).
                double sum = 0.0;
                for (int sy = 0; sy < samples; ++sy) {
                    const double fy = (sy + 0.5) / samples;
                    const double al = a[0] + fy * (a[2] - a[0]), ar = a[1] + fy * (a[3] - a[1]);
                    const double bl = b[0] + fy * (b[2] - b[0]), br = b[1] + fy * (b[3] - b[1]);
                    for (int sx = 0; sx < samples; ++sx) {
                        const double fx = (sx + 0.5) / samples;
                        sum += plate.at(al + fx * (ar - al), bl + fx * (br - bl), background, level);
                    }
                }
                value = float(sum / (samples * samples));
            }
            out[u] = value;
            if (insidePlate)
                m_depth[pixel] = float(depth);
        }
    }
}

} // namespace waymark::explore
