// Finding codes in frames and refining their corners. The frames are rendered here: the symbol warped
// by a known homography at 8× resolution and area-averaged down (so every edge is where the homography
// puts it to a small fraction of a pixel), blurred and noised; the truth is the homography applied to
// the symbol's outer corners.
#include "io/aruco_marker.h"
#include "io/code_detector.h"
#include "io/code_symbol.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

using namespace waymark;

namespace {

constexpr int kSuper = 8;

struct Rendered {
    cv::Mat image;
    CodeCorners truth; ///< TL, TR, BR, BL of the symbol as printed
};

/// The symbol with a quiet zone of `quiet` modules, `m` pixels a module, dark = 0, light = 255.
cv::Mat symbolImage(const SymbolMatrix& symbol, int quiet, int m) {
    cv::Mat img((symbol.rows + 2 * quiet) * m, (symbol.cols + 2 * quiet) * m, CV_8UC1, cv::Scalar(255));
    for (int r = 0; r < symbol.rows; ++r)
        for (int c = 0; c < symbol.cols; ++c)
            if (symbol.dark(r, c))
                img(cv::Rect((c + quiet) * m, (r + quiet) * m, m, m)).setTo(0);
    return img;
}

/// Renders the symbol so that its outer corners land on `corners` (image pixels, centres at integers).
Rendered render(const SymbolMatrix& symbol, const CodeCorners& corners, cv::Size size, double blur,
                double noise, std::mt19937& rng, int background = 150) {
    const int quiet = 4, m = 16;
    const cv::Mat source = symbolImage(symbol, quiet, m);
    // Module coordinates (0..cols, 0..rows across the symbol) to the low-resolution image.
    const std::vector<cv::Point2f> modulePts{
        {0, 0}, {float(symbol.cols), 0}, {float(symbol.cols), float(symbol.rows)}, {0, float(symbol.rows)}};
    std::vector<cv::Point2f> imagePts;
    for (const auto& c : corners)
        imagePts.emplace_back(float(c.x()), float(c.y()));
    const cv::Matx33d h = cv::getPerspectiveTransform(modulePts, imagePts);
    // Source pixel (x, y) -> module coordinates: x = (u + quiet) m - 0.5 at pixel centres.
    const cv::Matx33d sourceToModule(1.0 / m, 0, 0.5 / m - quiet, 0, 1.0 / m, 0.5 / m - quiet, 0, 0, 1);
    // Low-resolution pixel -> high-resolution pixel: X = 8 (x + 0.5) - 0.5.
    const cv::Matx33d lowToHigh(kSuper, 0, 0.5 * kSuper - 0.5, 0, kSuper, 0.5 * kSuper - 0.5, 0, 0, 1);
    cv::Mat high;
    cv::warpPerspective(source, high, lowToHigh * h * sourceToModule,
                        cv::Size(size.width * kSuper, size.height * kSuper), cv::INTER_LINEAR,
                        cv::BORDER_CONSTANT, cv::Scalar(background));
    Rendered out;
    cv::resize(high, out.image, size, 0, 0, cv::INTER_AREA);
    if (blur > 0)
        cv::GaussianBlur(out.image, out.image, cv::Size(0, 0), blur);
    if (noise > 0) {
        cv::Mat n(size, CV_32F);
        cv::randn(n, 0, noise);
        cv::Mat f;
        out.image.convertTo(f, CV_32F);
        f += n;
        f.convertTo(out.image, CV_8U);
    }
    (void)rng;
    out.truth = corners;
    return out;
}

/// A random view of a square code: centre, size, in-plane rotation and a perspective squeeze.
CodeCorners randomQuad(std::mt19937& rng, cv::Size size, double sidePx) {
    std::uniform_real_distribution<double> angle(-std::numbers::pi, std::numbers::pi), squeeze(0.75, 1.0),
        cx(size.width * 0.3, size.width * 0.7), cy(size.height * 0.3, size.height * 0.7), skew(-0.05, 0.05);
    const double a = angle(rng), sq = squeeze(rng), k = skew(rng);
    const Eigen::Vector2d centre(cx(rng), cy(rng));
    CodeCorners quad;
    const double h = sidePx / 2;
    const Eigen::Vector2d local[4] = {{-h, -h}, {h, -h}, {h, h}, {-h, h}};
    for (int i = 0; i < 4; ++i) {
        // Foreshortening: one side shorter than the other, as a turned plate looks.
        Eigen::Vector2d p = local[i];
        p.x() *= sq;
        p.y() *= 1.0 + k * p.x() / h;
        const Eigen::Vector2d r(std::cos(a) * p.x() - std::sin(a) * p.y(),
                                std::sin(a) * p.x() + std::cos(a) * p.y());
        quad[std::size_t(i)] = centre + r;
    }
    return quad;
}

const char* kPayload =
    "BEGIN:VCARD\r\nVERSION:3.0\r\nFN:Intensive Care Station\r\nN:Intensive Care Station;;;;\r\n"
    "ORG:Bispebjerg Hospital;Intensive Care Unit\r\nADR;TYPE=WORK:;60.1.14;;;;;\r\n"
    "X-WAYMARK-POI:poi-1\r\nX-WAYMARK-MAP:icu\r\nX-WAYMARK-WIDTH-MM:150\r\nEND:VCARD\r\n";

std::vector<double> cornerErrors(const DetectedCode& code, const CodeCorners& truth, bool decoder = false) {
    std::vector<double> e;
    for (int i = 0; i < 4; ++i)
        e.push_back(
            ((decoder ? code.decoderCorners : code.corners)[std::size_t(i)] - truth[std::size_t(i)]).norm());
    return e;
}

double medianOf(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
}

} // namespace

TEST(CodeDetector, RefinesDataMatrixCornersToATenthOfAPixel) {
    auto symbol = encodeDataMatrix(kPayload);
    ASSERT_TRUE(symbol);
    std::mt19937 rng(11);
    const CodeDetector detector;
    std::vector<double> refined, decoder;
    int found = 0;
    const int views = 24;
    for (int v = 0; v < views; ++v) {
        const double modulePx = 3.4 + 0.15 * (v % 8);
        const Rendered r = render(symbol.value(), randomQuad(rng, {640, 480}, modulePx * symbol.value().cols),
                                  {640, 480}, 0.7, 2.0, rng);
        const auto codes = detector.detect(r.image);
        if (codes.size() != 1)
            continue;
        ++found;
        EXPECT_EQ(codes[0].symbology, CodeSymbology::DataMatrix);
        EXPECT_EQ(codes[0].text, QByteArray(kPayload));
        EXPECT_TRUE(codes[0].refined);
        for (double e : cornerErrors(codes[0], r.truth))
            refined.push_back(e);
        for (double e : cornerErrors(codes[0], r.truth, true))
            decoder.push_back(e);
    }
    EXPECT_GE(found, views - 2);
    ASSERT_FALSE(refined.empty());
    EXPECT_LE(medianOf(refined), 0.1) << "decoder's own corners: median " << medianOf(decoder);
    EXPECT_LT(*std::max_element(refined.begin(), refined.end()), 0.5);
    EXPECT_LT(medianOf(refined), medianOf(decoder));
}

TEST(CodeDetector, NamesTheCornersAsPrintedWhateverTheViewsRotation) {
    auto symbol = encodeDataMatrix("X-WAYMARK-POI:poi-7");
    ASSERT_TRUE(symbol);
    std::mt19937 rng(2);
    const CodeDetector detector;
    for (int quarter = 0; quarter < 4; ++quarter) {
        // The printed top-left corner at each of the image's four corners in turn.
        CodeCorners quad{Eigen::Vector2d(200, 150), Eigen::Vector2d(400, 160), Eigen::Vector2d(390, 350),
                         Eigen::Vector2d(210, 340)};
        std::rotate(quad.begin(), quad.begin() + quarter, quad.end());
        const Rendered r = render(symbol.value(), quad, {640, 480}, 0.6, 1.0, rng);
        const auto codes = detector.detect(r.image);
        ASSERT_EQ(codes.size(), 1u) << quarter;
        for (int i = 0; i < 4; ++i) {
            // zxing-cpp's corners are whole pixels, up to about half a module off.
            EXPECT_LT((codes[0].decoderCorners[std::size_t(i)] - r.truth[std::size_t(i)]).norm(), 8.0)
                << quarter << i;
            EXPECT_LT((codes[0].corners[std::size_t(i)] - r.truth[std::size_t(i)]).norm(), 0.25)
                << quarter << i;
        }
    }
}

TEST(CodeDetector, FindsArucoMarkersAndQrCodesWithRefinedCorners) {
    std::mt19937 rng(4);
    const CodeDetector detector;
    auto marker = encodeArucoMarker(QStringLiteral("4x4_50"), 17);
    ASSERT_TRUE(marker);
    auto qr = encodeQr("https://bispebjerg-demo.example/poi/poi-1.html");
    ASSERT_TRUE(qr);
    std::vector<double> markerErrors, qrErrors;
    for (int v = 0; v < 8; ++v) {
        const Rendered m = render(marker.value(), randomQuad(rng, {640, 480}, 90), {640, 480}, 0.8, 2.0, rng);
        const auto codes = detector.detect(m.image);
        ASSERT_EQ(codes.size(), 1u);
        EXPECT_EQ(codes[0].symbology, CodeSymbology::Aruco);
        EXPECT_EQ(codes[0].markerId, 17);
        for (double e : cornerErrors(codes[0], m.truth))
            markerErrors.push_back(e);
        const Rendered q =
            render(qr.value(), randomQuad(rng, {640, 480}, 3.5 * qr.value().cols), {640, 480}, 0.7, 2.0, rng);
        const auto qrCodes = detector.detect(q.image);
        ASSERT_EQ(qrCodes.size(), 1u);
        EXPECT_EQ(qrCodes[0].symbology, CodeSymbology::Qr);
        for (double e : cornerErrors(qrCodes[0], q.truth))
            qrErrors.push_back(e);
    }
    EXPECT_LE(medianOf(markerErrors), 0.1);
    EXPECT_LE(medianOf(qrErrors), 0.15);
}

TEST(CodeDetector, RejectsFramesWithoutACodeBeforeDecoding) {
    const CodeDetector detector;
    // A corridor-like frame: smooth shading, a door frame (a line), sensor noise.
    cv::Mat frame(480, 640, CV_8UC1);
    for (int y = 0; y < frame.rows; ++y)
        for (int x = 0; x < frame.cols; ++x)
            frame.at<std::uint8_t>(y, x) = std::uint8_t(90 + 80 * x / 640 + 30 * y / 480);
    cv::line(frame, {300, 40}, {300, 440}, cv::Scalar(20), 4);
    cv::line(frame, {0, 400}, {640, 380}, cv::Scalar(230), 3);
    cv::Mat noise(frame.size(), CV_8SC1);
    cv::randn(noise, 0, 2);
    cv::add(frame, noise, frame, cv::noArray(), CV_8U);
    EXPECT_TRUE(detector.candidateRegions(frame).empty());
    EXPECT_TRUE(detector.detect(frame).empty());

    // The same frame with a code: one region, and it holds the code.
    auto symbol = encodeDataMatrix(kPayload);
    ASSERT_TRUE(symbol);
    std::mt19937 rng(8);
    const CodeCorners quad{Eigen::Vector2d(420, 120), Eigen::Vector2d(560, 125), Eigen::Vector2d(555, 265),
                           Eigen::Vector2d(425, 260)};
    Rendered r = render(symbol.value(), quad, {640, 480}, 0.7, 0.0, rng, 255);
    cv::Mat composed = frame.clone();
    // Paste the code with its quiet zone and a margin of white plate.
    const cv::Rect box(400, 100, 180, 185);
    r.image(box).copyTo(composed(box));
    const auto regions = detector.candidateRegions(composed);
    ASSERT_EQ(regions.size(), 1u);
    EXPECT_LE(regions[0][0], 420);
    EXPECT_LE(regions[0][1], 120);
    EXPECT_GE(regions[0][0] + regions[0][2], 560);
    EXPECT_GE(regions[0][1] + regions[0][3], 265);
    EXPECT_EQ(detector.detect(composed).size(), 1u);
}

TEST(CodeDetector, UndistortsTheEdgesBeforeFittingTheCorners) {
    // An ideal pinhole view of a code, then distorted pixel by pixel with OpenCV's model: the refined
    // corners, undistorted, must come back to the ideal ones.
    auto symbol = encodeDataMatrix(kPayload);
    ASSERT_TRUE(symbol);
    std::mt19937 rng(21);
    CameraModel camera;
    camera.width = 640, camera.height = 480, camera.fx = 525, camera.fy = 525, camera.cx = 319.5,
    camera.cy = 239.5;
    camera.distortion = {-0.12, 0.03, 0.001, -0.0015, 0.0};
    const CodeCorners ideal{Eigen::Vector2d(330, 190), Eigen::Vector2d(600, 200), Eigen::Vector2d(590, 465),
                            Eigen::Vector2d(320, 455)};
    const Rendered r = render(symbol.value(), ideal, {640, 480}, 0.0, 0.0, rng);
    // Distort: each raw pixel looks up the ideal pixel it shows.
    std::vector<cv::Point2f> raw;
    for (int y = 0; y < 480; ++y)
        for (int x = 0; x < 640; ++x)
            raw.emplace_back(float(x), float(y));
    std::vector<Eigen::Vector2d> rawE;
    for (const auto& p : raw)
        rawE.emplace_back(p.x, p.y);
    const auto idealOfRaw = undistortPixels(rawE, camera);
    cv::Mat mapX(480, 640, CV_32F), mapY(480, 640, CV_32F);
    for (int i = 0; i < 640 * 480; ++i) {
        mapX.at<float>(i / 640, i % 640) = float(idealOfRaw[std::size_t(i)].x());
        mapY.at<float>(i / 640, i % 640) = float(idealOfRaw[std::size_t(i)].y());
    }
    cv::Mat distorted;
    cv::remap(r.image, distorted, mapX, mapY, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(150));
    cv::GaussianBlur(distorted, distorted, cv::Size(0, 0), 0.6);
    const auto codes = CodeDetector().detect(distorted);
    ASSERT_EQ(codes.size(), 1u);
    const CodeCorners back = idealCorners(codes[0], camera);
    for (int i = 0; i < 4; ++i)
        EXPECT_LT((back[std::size_t(i)] - ideal[std::size_t(i)]).norm(), 0.2) << i;
}
