#include "code_detector.h"

#include "aruco_marker.h"
#include "bounded_file.h"

#include <ZXing/ReadBarcode.h>

#include <Eigen/Eigenvalues>

#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>

namespace waymark {

namespace {

// --- Candidate regions -----------------------------------------------------------------------------
// The frame is reduced 4× and cut into 4 × 4 blocks (16 × 16 pixels of the frame). A block whose grey
// range is large is textured; a code is a compact patch of textured blocks, at least 2 × 2 and mostly
// filled, where walls, floors and door frames are smooth or give thin lines.
constexpr int kReduce = 4;
constexpr int kBlock = 4;

struct BlockGrid {
    int cols = 0;
    int rows = 0;
    std::vector<std::uint8_t> textured;
};

BlockGrid texturedBlocks(const cv::Mat& grey) {
    cv::Mat small;
    cv::resize(grey, small, cv::Size(grey.cols / kReduce, grey.rows / kReduce), 0, 0, cv::INTER_AREA);
    BlockGrid grid;
    grid.cols = small.cols / kBlock;
    grid.rows = small.rows / kBlock;
    grid.textured.assign(std::size_t(grid.cols) * std::size_t(grid.rows), 0);
    std::vector<std::uint8_t> lo(grid.textured.size(), 255), hi(grid.textured.size(), 0);
    for (int y = 0; y < grid.rows * kBlock; ++y) {
        const std::uint8_t* row = small.ptr<std::uint8_t>(y);
        const std::size_t base = std::size_t(y / kBlock) * std::size_t(grid.cols);
        for (int x = 0; x < grid.cols * kBlock; ++x) {
            const std::size_t b = base + std::size_t(x / kBlock);
            lo[b] = std::min(lo[b], row[x]);
            hi[b] = std::max(hi[b], row[x]);
        }
    }
    // A textured block has a grey range of at least a fifth of the frame's (low-contrast prints in dim
    // light count), and never below 12 grey levels (sensor noise).
    int frameLo = 255, frameHi = 0;
    for (std::size_t i = 0; i < lo.size(); ++i) {
        frameLo = std::min(frameLo, int(lo[i]));
        frameHi = std::max(frameHi, int(hi[i]));
    }
    const int threshold = std::max(12, (frameHi - frameLo) / 5);
    for (std::size_t i = 0; i < lo.size(); ++i)
        grid.textured[i] = hi[i] - lo[i] >= threshold ? 1 : 0;
    return grid;
}

using Region = std::array<int, 4>; // x, y, width, height in frame pixels

std::vector<Region> regionsOf(const BlockGrid& grid, int width, int height) {
    std::vector<Region> regions;
    std::vector<int> label(grid.textured.size(), -1);
    std::vector<int> stack;
    const int cell = kReduce * kBlock;
    for (int start = 0; start < int(grid.textured.size()); ++start) {
        if (!grid.textured[std::size_t(start)] || label[std::size_t(start)] >= 0)
            continue;
        int x0 = grid.cols, y0 = grid.rows, x1 = -1, y1 = -1, count = 0;
        stack.assign(1, start);
        label[std::size_t(start)] = start;
        while (!stack.empty()) {
            const int b = stack.back();
            stack.pop_back();
            const int bx = b % grid.cols, by = b / grid.cols;
            x0 = std::min(x0, bx), x1 = std::max(x1, bx), y0 = std::min(y0, by), y1 = std::max(y1, by);
            ++count;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = bx + dx, ny = by + dy;
                    if (nx < 0 || ny < 0 || nx >= grid.cols || ny >= grid.rows)
                        continue;
                    const int n = ny * grid.cols + nx;
                    if (grid.textured[std::size_t(n)] && label[std::size_t(n)] < 0) {
                        label[std::size_t(n)] = start;
                        stack.push_back(n);
                    }
                }
        }
        const int w = x1 - x0 + 1, h = y1 - y0 + 1;
        if (w < 2 || h < 2 || count * 10 < w * h * 3)
            continue; // a line (door frame, skirting) or a sparse scatter (text), not a code
        // One block of margin on every side for the quiet zone and the decoder's own search.
        const int rx = std::max(0, (x0 - 1) * cell), ry = std::max(0, (y0 - 1) * cell);
        const int rx1 = std::min(width, (x1 + 2) * cell), ry1 = std::min(height, (y1 + 2) * cell);
        regions.push_back({rx, ry, rx1 - rx, ry1 - ry});
    }
    // Overlapping regions become one, so that a code is never cut in two.
    bool merged = true;
    while (merged) {
        merged = false;
        for (std::size_t i = 0; i < regions.size() && !merged; ++i)
            for (std::size_t j = i + 1; j < regions.size() && !merged; ++j) {
                Region& a = regions[i];
                const Region& b = regions[j];
                if (a[0] < b[0] + b[2] && b[0] < a[0] + a[2] && a[1] < b[1] + b[3] && b[1] < a[1] + a[3]) {
                    const int x = std::min(a[0], b[0]), y = std::min(a[1], b[1]);
                    const int xe = std::max(a[0] + a[2], b[0] + b[2]),
                              ye = std::max(a[1] + a[3], b[1] + b[3]);
                    a = {x, y, xe - x, ye - y};
                    regions.erase(regions.begin() + std::ptrdiff_t(j));
                    merged = true;
                }
            }
    }
    return regions;
}

// --- Sub-pixel edges ---------------------------------------------------------------------------------

double sampleBilinear(const cv::Mat& grey, double x, double y) {
    const int x0 = int(std::floor(x)), y0 = int(std::floor(y));
    if (x0 < 0 || y0 < 0 || x0 + 1 >= grey.cols || y0 + 1 >= grey.rows)
        return std::numeric_limits<double>::quiet_NaN();
    const double fx = x - x0, fy = y - y0;
    const std::uint8_t* r0 = grey.ptr<std::uint8_t>(y0) + x0;
    const std::uint8_t* r1 = grey.ptr<std::uint8_t>(y0 + 1) + x0;
    return (1 - fy) * ((1 - fx) * r0[0] + fx * r0[1]) + fy * ((1 - fx) * r1[0] + fx * r1[1]);
}

/// A line n·p = d with |n| = 1, fitted by total least squares.
struct Line {
    Eigen::Vector2d normal = Eigen::Vector2d::UnitX();
    double d = 0.0;
    double distance(const Eigen::Vector2d& p) const { return normal.dot(p) - d; }
};

std::optional<Line> fitLine(const std::vector<Eigen::Vector2d>& points) {
    if (points.size() < 2)
        return std::nullopt;
    Eigen::Vector2d mean = Eigen::Vector2d::Zero();
    for (const auto& p : points)
        mean += p;
    mean /= double(points.size());
    Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
    for (const auto& p : points)
        scatter += (p - mean) * (p - mean).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(scatter);
    Line line;
    line.normal = eig.eigenvectors().col(0); // the smallest spread is across the line
    line.d = line.normal.dot(mean);
    return line;
}

/// Fits a line to edge points robustly: twice, each time dropping the points farther than three times
/// the robust spread (at least 0.3 px) from the previous fit.
std::optional<Line> fitLineRobust(std::vector<Eigen::Vector2d>& points) {
    auto line = fitLine(points);
    for (int pass = 0; line && pass < 2; ++pass) {
        std::vector<double> residuals;
        for (const auto& p : points)
            residuals.push_back(std::abs(line->distance(p)));
        std::vector<double> sorted = residuals;
        std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
        const double limit = std::max(0.3, 3.0 * 1.4826 * sorted[sorted.size() / 2]);
        std::vector<Eigen::Vector2d> kept;
        for (std::size_t i = 0; i < points.size(); ++i)
            if (residuals[i] <= limit)
                kept.push_back(points[i]);
        if (kept.size() < 4)
            return std::nullopt;
        points = std::move(kept);
        line = fitLine(points);
    }
    return line;
}

std::optional<Eigen::Vector2d> intersect(const Line& a, const Line& b) {
    Eigen::Matrix2d m;
    m.row(0) = a.normal.transpose();
    m.row(1) = b.normal.transpose();
    if (std::abs(m.determinant()) < 1e-6)
        return std::nullopt;
    return m.inverse() * Eigen::Vector2d(a.d, b.d);
}

/// The points of one side's outer edge: along the side, the image is searched across it for the
/// outermost rise from the dark code to its light surround; of those, the outermost cluster is kept
/// (on a timing side the light modules give a rise one module further in).
std::vector<Eigen::Vector2d> sideEdgePoints(const cv::Mat& grey, const Eigen::Vector2d& a,
                                            const Eigen::Vector2d& b, const Eigen::Vector2d& outward,
                                            double window) {
    constexpr double kStep = 0.25;
    const double length = (b - a).norm();
    if (length < 6.0)
        return {};
    const Eigen::Vector2d along = (b - a) / length;
    const int samples = std::clamp(int(length), 8, 160);
    const int steps = int(std::ceil(2.0 * window / kStep)) + 1;
    std::vector<double> profile(static_cast<std::size_t>(steps) + 2);
    struct Candidate {
        Eigen::Vector2d point;
        double offset;
        double strength;
    };
    std::vector<Candidate> candidates;
    for (int i = 0; i < samples; ++i) {
        // The middle 84 % of the side: the corners themselves belong to two sides.
        const double s = length * (0.08 + 0.84 * (i + 0.5) / samples);
        const Eigen::Vector2d base = a + s * along;
        bool inside = true;
        for (int k = 0; k < steps + 2 && inside; ++k) {
            const Eigen::Vector2d p = base + (-window + (k - 1) * kStep) * outward;
            profile[std::size_t(k)] = sampleBilinear(grey, p.x(), p.y());
            inside = !std::isnan(profile[std::size_t(k)]);
        }
        if (!inside)
            continue;
        // Outward derivative; the outermost local maximum above half the strongest is the code's edge.
        double strongest = 0.0;
        std::vector<double> derivative(static_cast<std::size_t>(steps));
        for (int k = 0; k < steps; ++k) {
            derivative[std::size_t(k)] =
                (profile[std::size_t(k) + 2] - profile[std::size_t(k)]) / (2 * kStep);
            strongest = std::max(strongest, derivative[std::size_t(k)]);
        }
        if (strongest < 4.0)
            continue;
        for (int k = steps - 2; k >= 1; --k) {
            const double d0 = derivative[std::size_t(k) - 1], d1 = derivative[std::size_t(k)],
                         d2 = derivative[std::size_t(k) + 1];
            if (d1 >= 0.5 * strongest && d1 >= d0 && d1 > d2) {
                // The edge is the centroid of the rise around the peak: exact for any symmetric blur,
                // where a parabola through a flat-topped peak would snap to the sampling grid.
                const int reach = int(1.5 / kStep);
                double sum = 0.0, moment = 0.0;
                for (int j = k; j >= std::max(0, k - reach) && derivative[std::size_t(j)] > 0.25 * d1; --j)
                    sum += derivative[std::size_t(j)], moment += derivative[std::size_t(j)] * j;
                for (int j = k + 1;
                     j <= std::min(steps - 1, k + reach) && derivative[std::size_t(j)] > 0.25 * d1; ++j)
                    sum += derivative[std::size_t(j)], moment += derivative[std::size_t(j)] * j;
                const double offset = -window + (moment / sum) * kStep;
                candidates.push_back({base + offset * outward, offset, d1});
                break;
            }
        }
    }
    if (candidates.size() < 4)
        return {};
    // The outermost cluster: within 0.8 px of the upper quartile of the offsets.
    std::vector<double> offsets, strengths;
    for (const auto& c : candidates)
        offsets.push_back(c.offset);
    std::sort(offsets.begin(), offsets.end());
    const double level = offsets[std::size_t(0.75 * double(offsets.size() - 1))];
    for (const auto& c : candidates)
        if (std::abs(c.offset - level) <= 0.8)
            strengths.push_back(c.strength);
    // Of those, the full-strength edges: where a dark module ends along the side, its corner blurs the
    // edge, which then is weaker and bent.
    std::sort(strengths.begin(), strengths.end());
    const double strong = strengths.empty() ? 0.0 : 0.75 * strengths[strengths.size() / 2];
    std::vector<Eigen::Vector2d> points;
    for (const auto& c : candidates)
        if (std::abs(c.offset - level) <= 0.8 && c.strength >= strong)
            points.push_back(c.point);
    return points;
}

/// The corners where the four sides' lines meet; false when a side cannot be fitted.
bool cornersFromEdges(std::array<std::vector<Eigen::Vector2d>, 4>& edges, CodeCorners& corners) {
    std::array<Line, 4> lines;
    for (int i = 0; i < 4; ++i) {
        auto line = fitLineRobust(edges[std::size_t(i)]);
        if (!line)
            return false;
        lines[std::size_t(i)] = *line;
    }
    // Side i runs from corner i to corner i + 1, so corner i is where sides i - 1 and i meet.
    CodeCorners result;
    for (int i = 0; i < 4; ++i) {
        auto p = intersect(lines[std::size_t((i + 3) % 4)], lines[std::size_t(i)]);
        if (!p)
            return false;
        result[std::size_t(i)] = *p;
    }
    corners = result;
    return true;
}

CodeCorners fromZxing(const ZXing::Position& position) {
    CodeCorners c;
    for (int i = 0; i < 4; ++i)
        c[std::size_t(i)] = Eigen::Vector2d(position[std::size_t(i)].x, position[std::size_t(i)].y);
    return c;
}

/// Modules across a symbol: the most dark/light alternations found on lines along its sides, just
/// inside or on the decoder's corners (a Data Matrix's timing sides alternate module by module).
int countModules(const cv::Mat& grey, const CodeCorners& corners, double orientation) {
    int best = 0;
    for (int i = 0; i < 4; ++i) {
        const Eigen::Vector2d a = corners[std::size_t(i)], b = corners[std::size_t((i + 1) % 4)];
        const double length = (b - a).norm();
        if (length < 8)
            continue;
        const Eigen::Vector2d along = (b - a) / length;
        const Eigen::Vector2d inward = -orientation * Eigen::Vector2d(along.y(), -along.x());
        const int n = int(length * 3);
        std::vector<double> profile(static_cast<std::size_t>(n));
        for (double shift = -1.0; shift <= 0.06 * length; shift += 0.5) {
            double lo = 255, hi = 0;
            bool inside = true;
            for (int k = 0; k < n && inside; ++k) {
                const Eigen::Vector2d p = a + (length * (k + 0.5) / n) * along + shift * inward;
                profile[std::size_t(k)] = sampleBilinear(grey, p.x(), p.y());
                inside = !std::isnan(profile[std::size_t(k)]);
                lo = std::min(lo, profile[std::size_t(k)]);
                hi = std::max(hi, profile[std::size_t(k)]);
            }
            if (!inside || hi - lo < 20)
                continue;
            // Runs with hysteresis: a change counts only past the middle ± a tenth of the range.
            const double mid = 0.5 * (lo + hi), band = 0.1 * (hi - lo);
            int runs = 1, state = profile[0] < mid ? 0 : 1;
            for (double v : profile)
                if ((state == 1 && v < mid - band) || (state == 0 && v > mid + band))
                    state = 1 - state, ++runs;
            best = std::max(best, runs);
        }
    }
    return best;
}

} // namespace

QString toString(CodeSymbology symbology) {
    switch (symbology) {
    case CodeSymbology::DataMatrix:
        return QStringLiteral("datamatrix");
    case CodeSymbology::Qr:
        return QStringLiteral("qr");
    case CodeSymbology::Aruco:
        return QStringLiteral("aruco");
    }
    return {};
}

double DetectedCode::sidePixels() const {
    double sum = 0.0;
    for (int i = 0; i < 4; ++i)
        sum += (corners[std::size_t((i + 1) % 4)] - corners[std::size_t(i)]).norm();
    return sum / 4.0;
}

CodeDetector::CodeDetector(DetectorOptions options)
    : m_options(std::move(options)) {}

std::vector<std::array<int, 4>> CodeDetector::candidateRegions(const cv::Mat& grey) const {
    if (grey.cols < kReduce * kBlock * 2 || grey.rows < kReduce * kBlock * 2)
        return {{0, 0, grey.cols, grey.rows}};
    return regionsOf(texturedBlocks(grey), grey.cols, grey.rows);
}

std::vector<DetectedCode> CodeDetector::detect(const cv::Mat& grey) const {
    CV_Assert(grey.type() == CV_8UC1);
    std::vector<Region> regions;
    if (m_options.prefilter) {
        regions = candidateRegions(grey);
        // Regions covering most of the frame (a close-up photograph) are searched as one.
        long long area = 0;
        for (const Region& r : regions)
            area += (long long)r[2] * r[3];
        if (area * 2 > (long long)grey.cols * grey.rows)
            regions = {{0, 0, grey.cols, grey.rows}};
    } else {
        regions = {{0, 0, grey.cols, grey.rows}};
    }

    std::vector<DetectedCode> found;
    ZXing::DecodeHints hints;
    ZXing::BarcodeFormats formats;
    if (m_options.dataMatrix)
        formats |= ZXing::BarcodeFormat::DataMatrix;
    if (m_options.qr)
        formats |= ZXing::BarcodeFormat::QRCode;
    hints.setFormats(formats);
    hints.setTryHarder(true);
    hints.setTryRotate(true); // zxing-cpp 1.4 scans a Data Matrix from one side unless told to rotate
    for (const Region& r : regions) {
        const Eigen::Vector2d origin(r[0], r[1]);
        if (m_options.dataMatrix || m_options.qr) {
            const ZXing::ImageView view(grey.ptr<std::uint8_t>(r[1]) + r[0], r[2], r[3],
                                        ZXing::ImageFormat::Lum, int(grey.step[0]));
            for (const ZXing::Result& result : ZXing::ReadBarcodes(view, hints)) {
                if (!result.isValid())
                    continue;
                DetectedCode code;
                code.symbology = result.format() == ZXing::BarcodeFormat::QRCode ? CodeSymbology::Qr
                                                                                 : CodeSymbology::DataMatrix;
                const ZXing::ByteArray& bytes = result.bytes();
                code.text = QByteArray(reinterpret_cast<const char*>(bytes.data()), qsizetype(bytes.size()));
                code.decoderCorners = fromZxing(result.position());
                for (auto& c : code.decoderCorners)
                    c += origin;
                code.corners = code.decoderCorners;
                found.push_back(std::move(code));
            }
        }
        if (!m_options.arucoDictionary.isEmpty()) {
            const cv::Mat crop = grey(cv::Rect(r[0], r[1], r[2], r[3]));
            for (const ArucoSighting& s : findArucoMarkers(crop, m_options.arucoDictionary)) {
                DetectedCode code;
                code.symbology = CodeSymbology::Aruco;
                code.markerId = s.id;
                for (int i = 0; i < 4; ++i)
                    code.decoderCorners[std::size_t(i)] =
                        Eigen::Vector2d(s.corners[std::size_t(i)][0], s.corners[std::size_t(i)][1]) + origin;
                code.corners = code.decoderCorners;
                found.push_back(std::move(code));
            }
        }
    }
    if (found.empty() && m_options.retryHarder) {
        DetectorOptions again = m_options;
        again.retryHarder = false;
        again.prefilter = false;
        const CodeDetector retry(again);
        // zxing-cpp looks at frames over 500 px reduced: a small code is read in its own region.
        DetectorOptions regional = again;
        regional.prefilter = true;
        found = CodeDetector(regional).detect(grey);
        if (!found.empty())
            return found;
        cv::Mat equalised;
        cv::createCLAHE(3.0, cv::Size(8, 8))->apply(grey, equalised);
        found = retry.detect(equalised);
        if (found.empty() && grey.cols >= 200 && grey.rows >= 200) {
            cv::Mat half;
            cv::resize(grey, half, cv::Size(grey.cols / 2, grey.rows / 2), 0, 0, cv::INTER_AREA);
            found = retry.detect(half);
            // Back to full-size pixels (centres at whole numbers), then refined on the full image.
            for (DetectedCode& code : found) {
                for (auto& c : code.decoderCorners)
                    c = 2.0 * c + Eigen::Vector2d(0.5, 0.5);
                code.corners = code.decoderCorners;
                code.edgePoints = {};
                if (m_options.refineCorners)
                    code.refined = refineCodeCorners(grey, code);
            }
        }
        return found;
    }
    if (m_options.refineCorners)
        for (DetectedCode& code : found)
            code.refined = refineCodeCorners(grey, code);
    return found;
}

bool refineCodeCorners(const cv::Mat& grey, DetectedCode& code) {
    const CodeCorners& c = code.decoderCorners;
    // Clockwise on screen (y down) for a code seen from its front: the outward normal of side a→b is
    // (along.y, -along.x). A mirrored view turns it round.
    double area = 0.0;
    for (int i = 0; i < 4; ++i) {
        const auto& p = c[std::size_t(i)];
        const auto& q = c[std::size_t((i + 1) % 4)];
        area += p.x() * q.y() - q.x() * p.y();
    }
    const double orientation = area >= 0 ? 1.0 : -1.0;
    double side = 0.0;
    for (int i = 0; i < 4; ++i)
        side += (c[std::size_t((i + 1) % 4)] - c[std::size_t(i)]).norm() / 4.0;
    // The search reaches a little more than a module either side of the decoder's sides (zxing-cpp puts
    // its corners up to half a module inside the symbol) and never past the quiet zone. OpenCV's marker
    // corners are on the border already.
    double window = std::clamp(0.03 * side, 2.0, 6.0);
    if (code.symbology != CodeSymbology::Aruco) {
        const int modules = countModules(grey, c, orientation);
        if (modules >= 8)
            window = std::clamp(1.2 * side / modules + 1.0, 2.0, 12.0);
    }

    std::array<std::vector<Eigen::Vector2d>, 4> edges;
    for (int pass = 0; pass < 2; ++pass) {
        const CodeCorners& start = pass == 0 ? code.decoderCorners : code.corners;
        for (int i = 0; i < 4; ++i) {
            const Eigen::Vector2d& a = start[std::size_t(i)];
            const Eigen::Vector2d& b = start[std::size_t((i + 1) % 4)];
            const Eigen::Vector2d along = (b - a).normalized();
            const Eigen::Vector2d outward = orientation * Eigen::Vector2d(along.y(), -along.x());
            edges[std::size_t(i)] = sideEdgePoints(grey, a, b, outward, pass == 0 ? window : 1.5);
        }
        CodeCorners corners;
        std::array<std::vector<Eigen::Vector2d>, 4> inliers = edges;
        if (!cornersFromEdges(inliers, corners))
            return pass > 0;
        // A refinement that moves a corner further than the search could reach is a wrong edge.
        for (int i = 0; i < 4; ++i)
            if ((corners[std::size_t(i)] - start[std::size_t(i)]).norm() > 2.0 * window + 1.0)
                return pass > 0;
        code.corners = corners;
        code.edgePoints = inliers;
    }
    return true;
}

std::vector<Eigen::Vector2d> undistortPixels(const std::vector<Eigen::Vector2d>& pixels,
                                             const CameraModel& camera) {
    if (!camera.hasDistortion() || pixels.empty())
        return pixels;
    std::vector<cv::Point2d> in, out;
    for (const auto& p : pixels)
        in.emplace_back(p.x(), p.y());
    const cv::Matx33d k(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
    // Iterate more than OpenCV's default 5 times: the corners must stay exact to a hundredth of a pixel
    // towards the frame's edges.
    cv::undistortPoints(in, out, k, camera.distortion, cv::noArray(), k,
                        cv::TermCriteria(cv::TermCriteria::COUNT | cv::TermCriteria::EPS, 30, 1e-10));
    std::vector<Eigen::Vector2d> result;
    for (const auto& p : out)
        result.emplace_back(p.x, p.y);
    return result;
}

CodeCorners idealCorners(const DetectedCode& code, const CameraModel& camera) {
    if (code.refined && camera.hasDistortion()) {
        std::array<std::vector<Eigen::Vector2d>, 4> edges;
        for (int i = 0; i < 4; ++i)
            edges[std::size_t(i)] = undistortPixels(code.edgePoints[std::size_t(i)], camera);
        CodeCorners corners;
        if (cornersFromEdges(edges, corners))
            return corners;
    }
    const auto undistorted =
        undistortPixels(std::vector<Eigen::Vector2d>(code.corners.begin(), code.corners.end()), camera);
    CodeCorners corners;
    std::copy(undistorted.begin(), undistorted.end(), corners.begin());
    return corners;
}

cv::Mat readGreyImage(const QString& path, QString& problem) {
    auto read = readBoundedFile(path, qint64(256) << 20, QStringLiteral("an image"));
    if (!read) {
        problem = read.error().message;
        return {};
    }
    const QByteArray& bytes = read.value();
    cv::Mat grey;
    try {
        grey = cv::imdecode(cv::Mat(1, int(bytes.size()), CV_8UC1, const_cast<char*>(bytes.constData())),
                            cv::IMREAD_GRAYSCALE);
    } catch (const cv::Exception&) {
        grey.release();
    }
    if (grey.empty())
        problem = QStringLiteral("is not a PNG or JPEG image that can be read");
    return grey;
}

} // namespace waymark
