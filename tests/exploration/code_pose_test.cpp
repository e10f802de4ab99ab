// Code poses from sightings: IPPE's two solutions, the mounting, the fusion of many sightings with
// noisy corners and jittered robot poses, and the robot's pose from one sighting of a known code. The
// expected values are the poses the corners were projected from (a pinhole projection written here).
#include "io/square_pnp.h"
#include "model/code_fusion.h"
#include "model/code_localization.h"
#include "model/geometry.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

using namespace waymark;

namespace {

constexpr double kPi = std::numbers::pi;

CameraModel camera1280() {
    CameraModel c;
    c.width = 1280, c.height = 800, c.fx = 900, c.fy = 900, c.cx = 639.5, c.cy = 399.5;
    return c;
}

/// The camera's optical frame in the base: 0.2 m ahead, 1 m up, looking forward, pitched up by `pitch`.
Eigen::Isometry3d cameraInBase(double pitch) {
    Eigen::Matrix3d optical;
    optical << 0, 0, 1, -1, 0, 0, 0, -1, 0; // columns: optical x, y, z in the base
    Eigen::Isometry3d rig = Eigen::Isometry3d::Identity();
    rig.linear() = Eigen::AngleAxisd(-pitch, Eigen::Vector3d::UnitY()).toRotationMatrix() * optical;
    rig.translation() = Eigen::Vector3d(0.2, 0.0, 1.0);
    return rig;
}

Eigen::Isometry3d basePose(double x, double y, double yaw) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    p.translation() = Eigen::Vector3d(x, y, 0);
    return p;
}

Eigen::Isometry3d codePose(CodeMounting mounting, const Eigen::Vector3d& position, double yaw) {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.linear() = mountedCodeRotation(mounting, yaw);
    p.translation() = position;
    return p;
}

/// Pinhole projection of the code's corners seen from mapFromCamera, with Gaussian pixel noise.
std::optional<CornerQuad> project(const Eigen::Isometry3d& codeInMap, double width,
                                  const Eigen::Isometry3d& mapFromCamera, const CameraModel& c,
                                  double noisePx, std::mt19937& rng) {
    std::normal_distribution<double> noise(0.0, noisePx);
    CornerQuad quad;
    const auto corners = codeCornerPoints(width);
    for (int i = 0; i < 4; ++i) {
        const Eigen::Vector3d q = mapFromCamera.inverse() * codeInMap * corners[std::size_t(i)];
        if (q.z() <= 0.1)
            return std::nullopt;
        const Eigen::Vector2d px(c.fx * q.x() / q.z() + c.cx, c.fy * q.y() / q.z() + c.cy);
        if (px.x() < 0 || px.y() < 0 || px.x() > c.width - 1 || px.y() > c.height - 1)
            return std::nullopt;
        quad[std::size_t(i)] = px + Eigen::Vector2d(noise(rng), noise(rng));
    }
    return quad;
}

double side(const CornerQuad& q) {
    double s = 0;
    for (int i = 0; i < 4; ++i)
        s += (q[std::size_t((i + 1) % 4)] - q[std::size_t(i)]).norm() / 4;
    return s;
}

struct Scenario {
    Eigen::Isometry3d code;
    std::vector<CodeSighting> sightings;
};

/// A robot driving an arc in front of a wall code, facing it, at 0.5 m/s, frames at 10 Hz; each frame's
/// robot pose is looked up at a time jittered by up to ±jitter (the camera's clock), its corners carry
/// noisePx of noise.
Scenario wallArc(const Eigen::Vector3d& position, double yaw, double radius, double fromDeg, double toDeg,
                 double width, double noisePx, double jitter, std::mt19937& rng) {
    Scenario s;
    s.code = codePose(CodeMounting::Wall, position, yaw);
    const CameraModel cam = camera1280();
    const Eigen::Isometry3d rig = cameraInBase(15 * kPi / 180);
    const double speed = 0.5, fps = 10;
    const double arc = (toDeg - fromDeg) * kPi / 180 * radius;
    const int frames = int(arc / speed * fps);
    std::uniform_real_distribution<double> jitterOf(-jitter, jitter);
    auto robotAt = [&](double t) {
        const double a =
            (fromDeg + (toDeg - fromDeg) * std::clamp(t * speed / arc, 0.0, 1.0)) * kPi / 180 + yaw;
        const double x = position.x() + radius * std::cos(a), y = position.y() + radius * std::sin(a);
        return basePose(x, y, a + kPi); // facing the code
    };
    for (int f = 0; f <= frames; ++f) {
        const double t = f / fps;
        const Eigen::Isometry3d truth = robotAt(t) * rig;
        const auto quad = project(s.code, width, truth, cam, noisePx, rng);
        if (!quad)
            continue;
        CodeSighting sighting;
        sighting.frame = f;
        sighting.time = t;
        sighting.corners = *quad;
        sighting.sidePx = side(*quad);
        sighting.candidates = solveSquarePose(*quad, cam, width);
        sighting.mapFromCamera = robotAt(t + jitterOf(rng)) * rig; // what the path says
        s.sightings.push_back(sighting);
    }
    return s;
}

} // namespace

TEST(SquarePose, BothIppeSolutionsWithTheTrueOneAmongThem) {
    std::mt19937 rng(1);
    const CameraModel cam = camera1280();
    const Eigen::Isometry3d code = codePose(CodeMounting::Wall, {2, 0, 1.45}, kPi);
    const Eigen::Isometry3d camera = basePose(0.6, 0.4, -0.2) * cameraInBase(15 * kPi / 180);
    const auto quad = project(code, 0.15, camera, cam, 0.0, rng);
    ASSERT_TRUE(quad);
    const auto candidates = solveSquarePose(*quad, cam, 0.15);
    ASSERT_EQ(candidates.size(), 2u);
    const Eigen::Isometry3d truth = camera.inverse() * code;
    EXPECT_LT(candidates[0].reprojectionPx, 1e-6);
    EXPECT_LT((candidates[0].cameraFromCode.translation() - truth.translation()).norm(), 1e-6);
    EXPECT_LT(Eigen::AngleAxisd(candidates[0].cameraFromCode.linear().transpose() * truth.linear()).angle(),
              1e-6);
    // The other solution is a genuinely different orientation.
    EXPECT_GT(Eigen::AngleAxisd(candidates[1].cameraFromCode.linear().transpose() * truth.linear()).angle(),
              0.05);
}

TEST(CodeMountingGeometry, WallAndCeilingFramesAreRightHandedAndLookTheWayTheirYawSays) {
    for (double yaw : {0.0, 0.7, -2.5}) {
        const Eigen::Matrix3d wall = mountedCodeRotation(CodeMounting::Wall, yaw);
        EXPECT_NEAR(wall.determinant(), 1.0, 1e-12);
        EXPECT_TRUE(wall.col(2).isApprox(Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0), 1e-12));
        EXPECT_TRUE(wall.col(1).isApprox(Eigen::Vector3d::UnitZ(), 1e-12));
        EXPECT_NEAR(mountedYaw(CodeMounting::Wall, wall), yaw, 1e-12);
        const Eigen::Matrix3d ceiling = mountedCodeRotation(CodeMounting::Ceiling, yaw);
        EXPECT_NEAR(ceiling.determinant(), 1.0, 1e-12);
        EXPECT_TRUE(ceiling.col(2).isApprox(-Eigen::Vector3d::UnitZ(), 1e-12));
        EXPECT_TRUE(ceiling.col(1).isApprox(Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0), 1e-12));
        EXPECT_NEAR(mountedYaw(CodeMounting::Ceiling, ceiling), yaw, 1e-12);
        EXPECT_NEAR(mountingError(CodeMounting::Wall, wall), 0.0, 1e-9);
        // A face looking down is a quarter turn at least from any wall's.
        EXPECT_GE(mountingError(CodeMounting::Wall, ceiling), kPi / 2 - 1e-9);
    }
}

TEST(CodeFusion, MeetsTheAccuracyTargetsWithNoisyCornersAndJitteredTimes) {
    // 30 doorplates, each passed on an arc of 80° at 1.0 to 1.8 m; 1 px corner noise, ±0.1 s jitter.
    std::mt19937 rng(42);
    std::uniform_real_distribution<double> coord(-20, 20), yawOf(-kPi, kPi), radius(1.0, 1.8),
        start(-60, -20);
    std::vector<double> positionErrors, yawErrors;
    for (int k = 0; k < 30; ++k) {
        const Eigen::Vector3d position(coord(rng), coord(rng), 1.45);
        const double yaw = yawOf(rng), from = start(rng);
        const Scenario s = wallArc(position, yaw, radius(rng), from, from + 80, 0.15, 1.0, 0.1, rng);
        ASSERT_GE(s.sightings.size(), 10u);
        const auto fused = fuseCodeSightings(s.sightings, CodeMounting::Wall, 0.15, camera1280());
        ASSERT_TRUE(fused);
        positionErrors.push_back((fused->position.head<2>() - position.head<2>()).norm());
        yawErrors.push_back(std::abs(normalizeAngle(fused->yaw - yaw)));
        EXPECT_NEAR(fused->position.z(), 1.45, 0.05);
        EXPECT_GT(fused->stdXyM, 0.0);
        EXPECT_LT(fused->stdXyM, 0.1);
    }
    std::sort(positionErrors.begin(), positionErrors.end());
    EXPECT_LE(positionErrors[positionErrors.size() / 2], 0.05);
    EXPECT_LE(positionErrors.back(), 0.15);
    EXPECT_LE(*std::max_element(yawErrors.begin(), yawErrors.end()), 0.03);
}

TEST(CodeFusion, SettlesTheMirrorSolutionOfLevelSideViewsByConsensus) {
    // The camera level with the code (no pitch, code at camera height): seen from the side, both IPPE
    // solutions are vertical, so the mounting cannot tell them apart; the views from different sides
    // agree only on the true yaw.
    std::mt19937 rng(3);
    const CameraModel cam = camera1280();
    Eigen::Matrix3d optical;
    optical << 0, 0, 1, -1, 0, 0, 0, -1, 0;
    Eigen::Isometry3d rig = Eigen::Isometry3d::Identity();
    rig.linear() = optical;
    rig.translation() = Eigen::Vector3d(0, 0, 1.45);
    const double yaw = 0.4;
    const Eigen::Isometry3d code = codePose(CodeMounting::Wall, {1, 2, 1.45}, yaw);
    std::vector<CodeSighting> sightings;
    int ambiguous = 0;
    for (double deg = -45; deg <= 45; deg += 7.5) {
        const double a = yaw + deg * kPi / 180;
        const Eigen::Isometry3d camera =
            basePose(1 + 1.5 * std::cos(a), 2 + 1.5 * std::sin(a), a + kPi) * rig;
        const auto quad = project(code, 0.15, camera, cam, 0.3, rng);
        ASSERT_TRUE(quad);
        CodeSighting s;
        s.corners = *quad;
        s.sidePx = side(*quad);
        s.candidates = solveSquarePose(*quad, cam, 0.15);
        s.mapFromCamera = camera;
        int fitting = 0;
        for (const auto& c : s.candidates)
            fitting += mountingError(CodeMounting::Wall, (camera * c.cameraFromCode).linear()) < 0.35 ? 1 : 0;
        ambiguous += fitting == 2 ? 1 : 0;
        sightings.push_back(s);
    }
    EXPECT_GE(ambiguous, 8); // the case this test is about
    const auto fused = fuseCodeSightings(sightings, CodeMounting::Wall, 0.15, cam);
    ASSERT_TRUE(fused);
    EXPECT_NEAR(normalizeAngle(fused->yaw - yaw), 0.0, 0.01);
    EXPECT_LT((fused->position - code.translation()).norm(), 0.01);
}

TEST(CodeFusion, SetsAsideTooSmallTooObliqueAndWrongSightings) {
    std::mt19937 rng(5);
    Scenario s = wallArc({0, 0, 1.45}, 0.0, 1.3, -30, 30, 0.15, 0.5, 0.0, rng);
    ASSERT_GE(s.sightings.size(), 8u);
    // One frame's robot pose is a metre off (a SLAM jump): its corners cannot fit the others' code.
    s.sightings[3].mapFromCamera.translation() += Eigen::Vector3d(1.0, 0.0, 0.0);
    s.sightings[5].sidePx = 10; // as if far away
    const auto fused = fuseCodeSightings(s.sightings, CodeMounting::Wall, 0.15, camera1280());
    ASSERT_TRUE(fused);
    EXPECT_EQ(fused->verdicts[3], SightingVerdict::Outlier);
    EXPECT_EQ(fused->verdicts[5], SightingVerdict::TooSmall);
    EXPECT_EQ(fused->used, int(s.sightings.size()) - 2);
    EXPECT_LT(fused->position.head<2>().norm(), 0.01);
    // A code seen only edge-on is not placed at all.
    std::mt19937 rng2(6);
    Scenario oblique = wallArc({0, 0, 1.45}, 0.0, 1.3, 78, 85, 0.15, 0.5, 0.0, rng2);
    if (!oblique.sightings.empty()) {
        const auto none = fuseCodeSightings(oblique.sightings, CodeMounting::Wall, 0.15, camera1280());
        EXPECT_FALSE(none && none->used > 0);
    }
    // A doorplate taken for a ceiling marker matches neither solution.
    const auto wrong = fuseCodeSightings(s.sightings, CodeMounting::Ceiling, 0.15, camera1280());
    EXPECT_FALSE(wrong);
}

TEST(CodeLocalization, GivesBackTheRobotPoseTheCornersWereSeenFrom) {
    std::mt19937 rng(9);
    const CameraModel cam = camera1280();
    const Eigen::Isometry3d rig = cameraInBase(15 * kPi / 180);
    const Eigen::Isometry3d plate = codePose(CodeMounting::Wall, {3, -1, 1.45}, 2.0);
    const Eigen::Isometry3d marker = codePose(CodeMounting::Ceiling, {0, 0, 2.6}, -0.5);
    for (const auto& [code, width, heightKnown] :
         {std::tuple{plate, 0.15, true}, std::tuple{marker, 0.2, false}}) {
        // A robot 1.2 m in front of the plate / 3 m before the marker, facing it.
        const Eigen::Vector3d target = code.translation();
        const double heading = heightKnown ? 2.0 + kPi + 0.3 : 0.8;
        const double back = heightKnown ? 1.2 : 3.0;
        const Eigen::Isometry3d robot =
            basePose(target.x() - back * std::cos(heading), target.y() - back * std::sin(heading), heading);
        const auto quad = project(code, width, robot * rig, cam, 0.0, rng);
        ASSERT_TRUE(quad);
        const auto fix = localizeFromCode(solveSquarePose(*quad, cam, width), code, rig, heightKnown);
        ASSERT_TRUE(fix);
        EXPECT_NEAR(fix->pose.x, robot.translation().x(), 1e-6);
        EXPECT_NEAR(fix->pose.y, robot.translation().y(), 1e-6);
        EXPECT_NEAR(normalizeAngle(fix->pose.theta - heading), 0.0, 1e-6);
        EXPECT_LT(fix->tiltRad, 1e-6);
        if (heightKnown)
            EXPECT_NEAR(fix->heightM, 0.0, 1e-6);
    }
}

TEST(CodeFusion, PlacesACeilingMarkerSeenObliquelyOnTheWayTowardsIt) {
    // A 200 mm marker 2.6 m up, passed as a robot drives towards it from 3.3 to 2.7 m: views at 55-61°
    // from its normal, 26-35 px wide; the image stamps jittered by up to ±0.1 s.
    std::mt19937 rng(17);
    std::uniform_real_distribution<double> jitter(-0.1, 0.1);
    const CameraModel cam = [] {
        CameraModel c;
        c.width = 640, c.height = 480, c.fx = 525, c.fy = 525, c.cx = 319.5, c.cy = 239.5;
        return c;
    }();
    const Eigen::Isometry3d rig = cameraInBase(15 * kPi / 180);
    const Eigen::Isometry3d marker = codePose(CodeMounting::Ceiling, {16, 0, 2.6}, 0.0);
    std::vector<CodeSighting> sightings;
    for (int f = 0; f < 14; ++f) {
        const double t = 0.1 * f;
        auto robotAt = [](double time) { return basePose(12.45 + 0.5 * time, 0.0, 0.0); };
        const auto quad = project(marker, 0.2, robotAt(t) * rig, cam, 0.3, rng);
        ASSERT_TRUE(quad) << f;
        CodeSighting s;
        s.frame = f;
        s.corners = *quad;
        s.sidePx = side(*quad);
        s.candidates = solveSquarePose(*quad, cam, 0.2);
        s.mapFromCamera = robotAt(t + jitter(rng)) * rig;
        sightings.push_back(s);
    }
    const auto fused = fuseCodeSightings(sightings, CodeMounting::Ceiling, 0.2, cam);
    ASSERT_TRUE(fused);
    EXPECT_LT((fused->position - marker.translation()).norm(), 0.05)
        << fused->position.transpose() << " used " << fused->used;
    EXPECT_NEAR(normalizeAngle(fused->yaw), 0.0, 0.02);
}
