// The exploration-run simulator (issue 11, item 6), in process: its camera against OpenCV's projection,
// its rendered edges against the exact area of the projected shapes, its codes against zxing-cpp, the
// demo hospital's ICU run, and what --jitter and --drift change (and what they must not).
#include "support/test_files.h"

#include "sim/explore/exploration_run.h"
#include "sim/explore/photo_sim.h"

#include "io/aruco_marker.h"
#include "io/project_file.h"

#include <ZXing/ReadBarcode.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>

#include <QDir>

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <numbers>
#include <random>

using namespace waymark;
using namespace waymark::explore;

namespace {

const SimCamera kVga = *SimCamera::forResolution(640, 480);

cv::Mat cameraMatrix(const SimCamera& c) {
    return (cv::Mat_<double>(3, 3) << c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1);
}

/// OpenCV's projection of points given in the camera frame.
std::vector<cv::Point2d> projectWithOpenCv(const SimCamera& c, const std::vector<cv::Point3d>& points) {
    std::vector<cv::Point2d> image;
    cv::projectPoints(points, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), cameraMatrix(c), c.distortion(), image);
    return image;
}

/// A camera at `eye` looking at `target`, its image x axis as level as it can be (T_map←camera).
Eigen::Isometry3d lookAt(const Eigen::Vector3d& eye, const Eigen::Vector3d& target, double rollRad = 0.0) {
    const Eigen::Vector3d z = (target - eye).normalized();
    Eigen::Vector3d x = z.cross(Eigen::Vector3d::UnitZ());
    if (x.norm() < 1e-6)
        x = Eigen::Vector3d::UnitX();
    x = Eigen::AngleAxisd(rollRad, z) * x.normalized();
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear().col(0) = x;
    pose.linear().col(1) = z.cross(x);
    pose.linear().col(2) = z;
    pose.translation() = eye;
    return pose;
}

struct Demo {
    Project project;
    QString path;
};

const Demo& demo() {
    static const Demo d = [] {
        Demo demo;
        demo.path = test::sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark"));
        auto project = readProjectFile(demo.path);
        EXPECT_TRUE(project.ok());
        demo.project = project.value();
        EXPECT_TRUE(loadProjectMaps(demo.project, demo.path).empty());
        return demo;
    }();
    return d;
}

std::optional<std::string> decodeDataMatrix(const cv::Mat& grey,
                                            std::vector<Eigen::Vector2d>* corners = nullptr) {
    ZXing::DecodeHints hints;
    hints.setFormats(ZXing::BarcodeFormat::DataMatrix);
    hints.setTryHarder(true);
    const ZXing::ImageView view(grey.data, grey.cols, grey.rows, ZXing::ImageFormat::Lum, int(grey.step));
    const ZXing::Result r = ZXing::ReadBarcode(view, hints);
    if (!r.isValid())
        return std::nullopt;
    if (corners) {
        const auto p = r.position();
        for (const auto& q : {p.topLeft(), p.topRight(), p.bottomRight(), p.bottomLeft()})
            corners->emplace_back(q.x, q.y);
    }
    return r.text();
}

/// Keeps a rendered image for a look, in $WAYMARK_SCREENSHOT_DIR (default /tmp/waymark-screenshots).
void keep(const cv::Mat& image, const QString& name) {
    const QString dir =
        qEnvironmentVariable("WAYMARK_SCREENSHOT_DIR", QStringLiteral("/tmp/waymark-screenshots"));
    QDir().mkpath(dir);
    cv::imwrite((dir + QLatin1Char('/') + name).toStdString(), image);
}

} // namespace

TEST(ExplorationSimCamera, ProjectsAsOpenCvDoes) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    std::vector<cv::Point3d> points;
    for (int i = 0; i < 500; ++i) {
        const double z = 0.3 + 5 * (u(rng) + 1);
        points.emplace_back(0.55 * u(rng) * z, 0.42 * u(rng) * z, z);
    }
    const std::vector<cv::Point2d> expected = projectWithOpenCv(kVga, points);
    for (std::size_t i = 0; i < points.size(); ++i) {
        const auto p = kVga.project({points[i].x, points[i].y, points[i].z});
        ASSERT_TRUE(p);
        EXPECT_NEAR(p->x(), expected[i].x, 1e-9);
        EXPECT_NEAR(p->y(), expected[i].y, 1e-9);
        // The renderer's rays come from the inverse: it must be the inverse to far below a pixel.
        const Eigen::Vector2d n = kVga.undistort(*p);
        EXPECT_NEAR(n.x(), points[i].x / points[i].z, 1e-10);
        EXPECT_NEAR(n.y(), points[i].y / points[i].z, 1e-10);
    }
}

TEST(ExplorationSimCamera, RigLooksForwardPitchedUp) {
    const CameraRig rig = CameraRig::forwardLooking(15.0);
    const Eigen::Matrix3d r = rig.cameraInBase.linear();
    EXPECT_NEAR(r.determinant(), 1.0, 1e-12);
    const double a = 15.0 * std::numbers::pi / 180.0;
    // Optical z forward and up 15°, optical x to the robot's right, optical y down (and forward).
    EXPECT_TRUE(r.col(2).isApprox(Eigen::Vector3d(std::cos(a), 0, std::sin(a)), 1e-12));
    EXPECT_TRUE(r.col(0).isApprox(Eigen::Vector3d(0, -1, 0), 1e-12));
    EXPECT_LT(r.col(1).z(), -0.9);
    EXPECT_TRUE(rig.cameraInBase.translation().isApprox(Eigen::Vector3d(0.2, 0, 1.0)));
}

TEST(ExplorationSimScene, CodeFramesFollowTheConvention) {
    for (double theta : {0.0, 0.7, 2.5, -1.9}) {
        const Eigen::Isometry3d wall = wallCodePose(1, 2, 1.45, theta);
        const Eigen::Vector3d n(std::cos(theta), std::sin(theta), 0);
        EXPECT_TRUE(wall.linear().col(2).isApprox(n, 1e-12));
        EXPECT_TRUE(wall.linear().col(1).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
        EXPECT_TRUE(wall.linear().col(0).isApprox(Eigen::Vector3d::UnitZ().cross(n), 1e-12));
        const Eigen::Isometry3d ceiling = ceilingCodePose(1, 2, 2.6, theta);
        EXPECT_TRUE(ceiling.linear().col(2).isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
        EXPECT_TRUE(ceiling.linear().col(1).isApprox(n, 1e-12));
        EXPECT_NEAR(ceiling.linear().determinant(), 1.0, 1e-12);
    }
    // Seen from its front, upright, a wall code's TL corner is left of TR and above BL in the image.
    SymbolMatrix one{1, 1, {1}, {}};
    const SimCode code = plainCode(one, 0.15, 2, 0.0, wallCodePose(0, 0, 1.45, 0.4));
    const Eigen::Vector3d eye = code.pose * Eigen::Vector3d(0, 0, 1.0);
    const Eigen::Isometry3d camera = lookAt(eye, code.pose.translation());
    const auto c = code.corners();
    const auto tl = *kVga.project(camera.inverse() * c[0]), tr = *kVga.project(camera.inverse() * c[1]);
    const auto br = *kVga.project(camera.inverse() * c[2]), bl = *kVga.project(camera.inverse() * c[3]);
    EXPECT_LT(tl.x(), tr.x() - 50);
    EXPECT_LT(tl.y(), bl.y() - 50);
    EXPECT_LT(bl.x(), br.x() - 50);
}

// Each image row through a black square on white: the darkness summed along the row is the area of the
// square inside that row's band, which the edge curves projected by OpenCV give independently.
TEST(ExplorationSimRenderer, EdgesAreAreaExact) {
    SymbolMatrix one{1, 1, {1}, {}};
    const double w = 0.12;
    SimCode code = plainCode(one, w, 1, 0.0, wallCodePose(0, 0, 0, 0));
    FrameRenderer renderer(kVga, CameraRig::forwardLooking());
    const Eigen::Isometry3d views[] = {
        lookAt(code.pose * Eigen::Vector3d(0.25, 0.05, 0.6), code.pose * Eigen::Vector3d(0.02, 0.01, 0), 0.2),
        lookAt(code.pose * Eigen::Vector3d(-0.4, 0.2, 0.5), code.pose * Eigen::Vector3d(-0.03, 0.0, 0),
               -0.35),
    };
    double worst = 0.0;
    int rows = 0;
    for (const Eigen::Isometry3d& camera : views) {
        cv::Mat radiance;
        renderer.renderCodes({&code}, camera, radiance, true, float(kPaperAlbedo));
        // The square's left and right edges, densely projected by OpenCV.
        const Eigen::Isometry3d toCamera = camera.inverse() * code.pose;
        std::vector<cv::Point3d> left, right;
        constexpr int kPoints = 4000;
        for (int i = 0; i <= kPoints; ++i) {
            const double b = w / 2 - w * i / kPoints;
            const Eigen::Vector3d l = toCamera * Eigen::Vector3d(-w / 2, b, 0),
                                  r = toCamera * Eigen::Vector3d(w / 2, b, 0);
            left.emplace_back(l.x(), l.y(), l.z());
            right.emplace_back(r.x(), r.y(), r.z());
        }
        const auto pl = projectWithOpenCv(kVga, left), pr = projectWithOpenCv(kVga, right);
        auto crossing = [](const std::vector<cv::Point2d>& edge, double v) -> std::optional<double> {
            for (std::size_t i = 0; i + 1 < edge.size(); ++i) {
                const double v0 = edge[i].y, v1 = edge[i + 1].y;
                if ((v0 - v) * (v1 - v) <= 0 && v0 != v1)
                    return edge[i].x + (v - v0) / (v1 - v0) * (edge[i + 1].x - edge[i].x);
            }
            return std::nullopt;
        };
        // Rows whose band neither the top nor the bottom edge reaches (they are bowed by the distortion).
        std::vector<cv::Point3d> top, bottom;
        for (int i = 0; i <= kPoints; ++i) {
            const double a = -w / 2 + w * i / kPoints;
            const Eigen::Vector3d t = toCamera * Eigen::Vector3d(a, w / 2, 0),
                                  b = toCamera * Eigen::Vector3d(a, -w / 2, 0);
            top.emplace_back(t.x(), t.y(), t.z());
            bottom.emplace_back(b.x(), b.y(), b.z());
        }
        double topLowest = -1e9, bottomHighest = 1e9;
        for (const cv::Point2d& p : projectWithOpenCv(kVga, top))
            topLowest = std::max(topLowest, p.y);
        for (const cv::Point2d& p : projectWithOpenCv(kVga, bottom))
            bottomHighest = std::min(bottomHighest, p.y);
        ASSERT_LT(topLowest + 20, bottomHighest);
        for (int v = int(std::ceil(topLowest + 1.0)); v + 1.0 < bottomHighest; ++v) {
            double expected = 0.0;
            bool ok = true;
            constexpr int kSub = 64;
            for (int s = 0; s < kSub && ok; ++s) {
                const double y = v - 0.5 + (s + 0.5) / kSub;
                const auto a = crossing(pl, y), b = crossing(pr, y);
                ok = a && b;
                if (ok)
                    expected += std::abs(*b - *a) / kSub;
            }
            if (!ok)
                continue;
            double measured = 0.0;
            const float* line = radiance.ptr<float>(v);
            for (int u = 0; u < radiance.cols; ++u)
                measured += (kPaperAlbedo - line[u]) / (kPaperAlbedo - kInkAlbedo);
            worst = std::max(worst, std::abs(measured - expected));
            ++rows;
        }
    }
    EXPECT_GT(rows, 100);
    EXPECT_LT(worst, 0.05) << "the worst row's area differs by " << worst << " px";
}

TEST(ExplorationSimRenderer, ZxingReadsARenderedDoorplateWhereTheTruthSaysItIs) {
    auto scene = buildScene(demo().project, demo().path, QStringLiteral("icu"), {});
    ASSERT_TRUE(scene.ok()) << scene.error().toString().toStdString();
    const auto plate = std::find_if(scene.value().codes.begin(), scene.value().codes.end(),
                                    [](const SimCode& c) { return c.kind == CodeKind::Doorplate; });
    ASSERT_NE(plate, scene.value().codes.end());
    EXPECT_FALSE(plate->plateTexture.empty()); // the template's plate around it
    FrameRenderer renderer(kVga, CameraRig::forwardLooking());
    // Where a module covers 3.5 to 5 pixels (the payload decides the module count), head on and obliquely.
    const double readable = kVga.fx * plate->moduleM() / 3.5;
    for (const auto& [distance, sideways] :
         {std::pair{readable, 0.0}, {0.8 * readable, 0.4 * readable}, {0.7 * readable, -0.5 * readable}}) {
        const Eigen::Vector3d eye = plate->pose * Eigen::Vector3d(sideways, -0.1 * readable, distance);
        const CodeView view = renderCodeView(renderer, *plate, lookAt(eye, plate->pose.translation()), {}, 5);
        ASSERT_TRUE(view.complete);
        keep(view.image, QStringLiteral("explore-sim-doorplate-%1m.png").arg(distance));
        std::vector<Eigen::Vector2d> corners;
        const auto text = decodeDataMatrix(view.image, &corners);
        ASSERT_TRUE(text) << "zxing-cpp did not read the code at " << distance << " m";
        EXPECT_EQ(*text, plate->text.toStdString());
        // zxing-cpp 1.4 gives whole-pixel corners: each true corner has one of them within 2 px.
        for (const Eigen::Vector2d& truth : view.corners) {
            double nearest = 1e9;
            for (const Eigen::Vector2d& c : corners)
                nearest = std::min(nearest, (c - truth).norm());
            EXPECT_LT(nearest, 2.5);
        }
    }
}

TEST(ExplorationSimRun, EveryIcuDoorplateIsSeenFromSeveralAngles) {
    const auto run = planRun(demo().project, demo().path, QStringLiteral("icu"), {});
    ASSERT_TRUE(run.ok()) << run.error().toString().toStdString();
    const PlannedRun& r = run.value();
    ASSERT_FALSE(r.scene.codes.empty());
    std::map<int, std::vector<const Sighting*>> seen;
    for (const FramePlan& f : r.frames)
        for (const Sighting& s : f.sightings)
            if ((s.corners[1] - s.corners[0]).norm() > 30) // big enough to read
                seen[s.code].push_back(&s);
    int doorplates = 0;
    for (int i = 0; i < int(r.scene.codes.size()); ++i) {
        const SimCode& code = r.scene.codes[std::size_t(i)];
        if (code.kind == CodeKind::Marker) {
            EXPECT_GE(seen[i].size(), 1u) << "marker " << code.tagId;
            continue;
        }
        ++doorplates;
        ASSERT_GE(seen[i].size(), 3u) << code.poiName.toStdString();
        double lo = 1e9, hi = -1e9, near = 1e9, far = 0;
        for (const Sighting* s : seen[i]) {
            lo = std::min(lo, s->viewAngleDeg);
            hi = std::max(hi, s->viewAngleDeg);
            near = std::min(near, s->distanceM);
            far = std::max(far, s->distanceM);
        }
        EXPECT_GT(hi - lo, 15.0) << "viewing angles " << lo << "–" << hi;
        EXPECT_LE(hi, 50.0);
        EXPECT_GT(far - near, 0.3);
    }
    EXPECT_EQ(doorplates, int(demo().project.poisOnMap(QStringLiteral("icu")).size()));
    // Most frames see no code, as on a real run.
    const auto withCode = std::count_if(r.frames.begin(), r.frames.end(),
                                        [](const FramePlan& f) { return !f.sightings.empty(); });
    EXPECT_LT(withCode, std::ptrdiff_t(r.frames.size()));
    EXPECT_GT(withCode, 10);
}

// On every map of the demo hospital each POI gets a doorplate, and the route sees each one in three
// frames or more.
TEST(ExplorationSimRun, EveryDemoDoorplateIsSeen) {
    for (const LocalMap& map : demo().project.maps) {
        const auto run = planRun(demo().project, demo().path, map.id, {});
        ASSERT_TRUE(run.ok()) << map.id.toStdString() << ": " << run.error().toString().toStdString();
        const PlannedRun& r = run.value();
        std::map<int, int> seen;
        for (const FramePlan& f : r.frames)
            for (const Sighting& s : f.sightings)
                ++seen[s.code];
        int doorplates = 0;
        for (int i = 0; i < int(r.scene.codes.size()); ++i)
            if (r.scene.codes[std::size_t(i)].kind == CodeKind::Doorplate) {
                ++doorplates;
                EXPECT_GE(seen[i], 3)
                    << map.id.toStdString() << ": " << r.scene.codes[std::size_t(i)].poiName.toStdString();
            }
        EXPECT_EQ(doorplates, int(demo().project.poisOnMap(map.id).size())) << map.id.toStdString();
    }
}

// OpenCV's ArUco detector finds the ceiling marker in the frame that sees it largest (with its white
// margin in the picture too).
TEST(ExplorationSimRun, OpenCvFindsTheCeilingMarker) {
    ExploreOptions options;
    const auto run = planRun(demo().project, demo().path, QStringLiteral("icu"), options);
    ASSERT_TRUE(run.ok());
    const PlannedRun& r = run.value();
    std::size_t best = r.frames.size();
    double bestSize = 0.0;
    int tag = -1;
    for (std::size_t i = 0; i < r.frames.size(); ++i)
        for (const Sighting& s : r.frames[i].sightings) {
            const SimCode& code = r.scene.codes[std::size_t(s.code)];
            const double size = (s.corners[2] - s.corners[0]).norm();
            const bool clear = std::all_of(s.corners.begin(), s.corners.end(), [&](const Eigen::Vector2d& c) {
                return c.x() > 15 && c.y() > 15 && c.x() < r.camera.width - 16 &&
                       c.y() < r.camera.height - 16;
            });
            if (code.kind == CodeKind::Marker && clear && size > bestSize) {
                bestSize = size;
                best = i;
                tag = code.tagId;
            }
        }
    ASSERT_LT(best, r.frames.size());
    FrameRenderer renderer(r.camera, r.rig);
    const cv::Mat frame = renderFrame(r, renderer, best, options);
    keep(frame, QStringLiteral("explore-sim-marker.png"));
    const QImage image(frame.data, frame.cols, frame.rows, int(frame.step), QImage::Format_Grayscale8);
    const std::vector<int> found = detectArucoMarkers(image, QStringLiteral("4x4_50"));
    EXPECT_NE(std::find(found.begin(), found.end(), tag), found.end())
        << "marker " << tag << ", " << bestSize << " px";
}

TEST(ExplorationSimRun, DoorplatesHangOnTheWallTheirPoiFaces) {
    auto scene = buildScene(demo().project, demo().path, QStringLiteral("icu"), {});
    ASSERT_TRUE(scene.ok());
    for (const SimCode& code : scene.value().codes) {
        if (code.kind != CodeKind::Doorplate)
            continue;
        const Poi* poi = demo().project.find<Poi>(code.poiId);
        ASSERT_TRUE(poi);
        const Eigen::Vector3d c = code.pose.translation();
        EXPECT_DOUBLE_EQ(c.z(), 1.45);
        // The face looks back at the POI, and 2 cm behind the face is a wall cell.
        EXPECT_GT(std::cos(code.theta - std::atan2(poi->pose.y - c.y(), poi->pose.x - c.x())), 0.7);
        const auto behind = scene.value().grid->cellAt(
            {c.x() - 0.02 * std::cos(code.theta), c.y() - 0.02 * std::sin(code.theta)});
        ASSERT_TRUE(behind);
        EXPECT_TRUE(scene.value().walls->solid(behind->col, behind->row));
        EXPECT_NEAR(code.poiPose.x, c.x() + 0.6 * std::cos(code.theta), 1e-9);
        EXPECT_NEAR(std::cos(code.poiPose.theta - code.theta), -1.0, 1e-9);
    }
}

TEST(ExplorationSimRun, JitterChangesOnlyTheImageStamps) {
    ExploreOptions base;
    base.maxFrames = 400;
    ExploreOptions jittered = base;
    jittered.jitterS = 0.1;
    const auto a = planRun(demo().project, demo().path, QStringLiteral("icu"), base);
    const auto b = planRun(demo().project, demo().path, QStringLiteral("icu"), jittered);
    ASSERT_TRUE(a.ok() && b.ok());
    ASSERT_EQ(a.value().writtenTrajectory.size(), b.value().writtenTrajectory.size());
    for (std::size_t i = 0; i < a.value().writtenTrajectory.size(); ++i)
        EXPECT_EQ(a.value().writtenTrajectory[i].pose, b.value().writtenTrajectory[i].pose);
    // The same capture times a margin later (the trajectory must cover the jittered stamps).
    const auto& fa = a.value().frames;
    const auto& fb = b.value().frames;
    ASSERT_FALSE(fb.empty());
    double maxOffset = 0.0, sumOffset = 0.0;
    for (const FramePlan& f : fb) {
        const double offset = f.tStamp - f.tTrue;
        EXPECT_LE(std::abs(offset), 0.1);
        maxOffset = std::max(maxOffset, std::abs(offset));
        sumOffset += offset;
        const Pose2D truth = b.value().route.trajectory.poseAt(f.tTrue);
        EXPECT_EQ(f.base, truth);
    }
    EXPECT_GT(maxOffset, 0.08);
    EXPECT_LT(std::abs(sumOffset / double(fb.size())), 0.02);
    for (const FramePlan& f : fa)
        EXPECT_EQ(f.tStamp, f.tTrue);
}

TEST(ExplorationSimRun, DriftChangesOnlyTheWrittenTrajectory) {
    ExploreOptions base;
    base.maxFrames = 300;
    ExploreOptions drifting = base;
    drifting.drift = true;
    const auto a = planRun(demo().project, demo().path, QStringLiteral("icu"), base);
    const auto b = planRun(demo().project, demo().path, QStringLiteral("icu"), drifting);
    ASSERT_TRUE(a.ok() && b.ok());
    const PlannedRun& ra = a.value();
    const PlannedRun& rb = b.value();
    ASSERT_EQ(ra.frames.size(), rb.frames.size());
    for (std::size_t i = 0; i < ra.frames.size(); ++i) {
        EXPECT_EQ(ra.frames[i].tStamp, rb.frames[i].tStamp);
        EXPECT_EQ(ra.frames[i].base, rb.frames[i].base);
        EXPECT_EQ(ra.frames[i].sightings.size(), rb.frames[i].sightings.size());
    }
    ASSERT_EQ(ra.writtenTrajectory.size(), rb.writtenTrajectory.size());
    double first = -1, last = 0, worstXy = 0, worstYaw = 0;
    for (std::size_t i = 0; i < ra.writtenTrajectory.size(); ++i) {
        const Pose2D t = ra.writtenTrajectory[i].pose, d = rb.writtenTrajectory[i].pose;
        EXPECT_EQ(ra.writtenTrajectory[i].t, rb.writtenTrajectory[i].t);
        const double e = std::hypot(d.x - t.x, d.y - t.y);
        worstXy = std::max(worstXy, e);
        worstYaw = std::max(worstYaw, std::abs(d.theta - t.theta));
        if (first < 0)
            first = e;
        last = e;
    }
    EXPECT_EQ(first, 0.0);
    EXPECT_GT(last, 0.003);
    EXPECT_LE(worstXy, std::hypot(0.06, 0.06) + 1e-12);
    EXPECT_LE(worstYaw, 0.6 * std::numbers::pi / 180.0 + 1e-12);
    // Frames render from the true pose: the same pixels with and without drift.
    FrameRenderer renderer(ra.camera, ra.rig);
    const std::size_t k = ra.frames.size() / 2;
    const cv::Mat ia = renderFrame(ra, renderer, k, base), ib = renderFrame(rb, renderer, k, drifting);
    EXPECT_EQ(cv::norm(ia, ib, cv::NORM_INF), 0.0);
}

TEST(ExplorationSimPhotos, ZxingReadsSomePhotosAndTheirCornersAreInside) {
    const SimCamera camera = *SimCamera::forResolution(1280, 800);
    int read = 0;
    constexpr int kPhotos = 12;
    for (int i = 0; i < kPhotos; ++i) {
        const Photo p = simulatePhoto(camera, 7, i);
        for (const Eigen::Vector2d& c : p.corners)
            EXPECT_TRUE(camera.insideImage(c)) << "photo " << i;
        if (const auto text = decodeDataMatrix(p.image)) {
            EXPECT_EQ(*text, p.setup.text.toStdString());
            ++read;
        }
    }
    // Hard photos on purpose (the decoder tests compare readers on them), but not hopeless.
    EXPECT_GE(read, kPhotos / 3);
}
