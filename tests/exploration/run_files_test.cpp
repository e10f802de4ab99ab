// The exploration run's files: TUM trajectories, camera calibrations in both forms, the rig, the image
// list and the folder as a whole; bad input names its file and line.
#include "io/bounded_file.h"
#include "io/camera_calibration.h"
#include "io/exploration_run.h"
#include "io/tum_trajectory.h"
#include "support/test_files.h"

#include <QDir>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <opencv2/core.hpp>

#include <cmath>
#include <numbers>

using namespace waymark;
using waymark::test::writeFile;

namespace {

Eigen::Quaterniond yawQuaternion(double yaw) {
    return Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()));
}

QString errorOf(const Error& e) {
    return e.toString();
}

} // namespace

TEST(Trajectory, InterpolatesPositionLinearlyAndOrientationAlongTheShortestArc) {
    // From yaw 170° to yaw -170° the shortest way is through 180°, not back through 0°.
    const double a = 170 * std::numbers::pi / 180, b = -170 * std::numbers::pi / 180;
    Trajectory path(
        {StampedPose{10.0, {0, 0, 0}, yawQuaternion(a)}, StampedPose{10.1, {1, 2, 0}, yawQuaternion(b)}});
    const auto mid = path.poseAt(10.05);
    ASSERT_TRUE(mid);
    EXPECT_NEAR(mid->translation().x(), 0.5, 1e-9);
    EXPECT_NEAR(mid->translation().y(), 1.0, 1e-9);
    // Closed form: halfway between 170° and 190° is 180°.
    EXPECT_NEAR(std::abs(yawOf(mid->linear())), std::numbers::pi, 1e-9);
    const auto quarter = path.poseAt(10.025);
    ASSERT_TRUE(quarter);
    EXPECT_NEAR(yawOf(quarter->linear()), 175 * std::numbers::pi / 180, 1e-9);
}

TEST(Trajectory, RefusesTimesOutsideThePathOrFarFromAnySample) {
    Trajectory path({StampedPose{0.0, {}, {}}, StampedPose{0.1, {}, {}}, StampedPose{1.0, {}, {}}});
    EXPECT_FALSE(path.poseAt(-0.01));
    EXPECT_FALSE(path.poseAt(1.01));
    EXPECT_TRUE(path.poseAt(0.05));
    EXPECT_TRUE(path.poseAt(0.29)); // 0.19 s from the sample at 0.1
    EXPECT_FALSE(path.poseAt(0.5)); // 0.4 s from both samples around it
    EXPECT_TRUE(path.poseAt(0.81));
    EXPECT_TRUE(path.poseAt(0.5, 0.5));
}

TEST(TumTrajectory, ReadsCommentsBlankLinesAndCrlf) {
    const QByteArray text = "# timestamp tx ty tz qx qy qz qw\r\n\r\n"
                            "1305031102.175304 1.3405 0.6266 1.6575 0.6574 0.6126 -0.2949 -0.3248\r\n"
                            "  1305031102.211214 1.3303 0.6256 1.6464 0.6579 0.6161 -0.2932 -0.3189\n";
    auto path = parseTumTrajectory(text, QStringLiteral("t.txt"));
    ASSERT_TRUE(path) << errorOf(path.error()).toStdString();
    ASSERT_EQ(path.value().samples().size(), 2u);
    EXPECT_DOUBLE_EQ(path.value().samples()[0].t, 1305031102.175304);
    EXPECT_DOUBLE_EQ(path.value().samples()[1].position.z(), 1.6464);
    EXPECT_NEAR(path.value().samples()[0].orientation.norm(), 1.0, 1e-12);
    EXPECT_NEAR(path.value().samples()[0].orientation.w(),
                -0.3248 / Eigen::Vector4d(0.6574, 0.6126, -0.2949, -0.3248).norm(), 1e-12);
}

TEST(TumTrajectory, NamesTheLineOfEachProblem) {
    struct Case {
        const char* text;
        const char* expected;
    } cases[] = {
        {"0 0 0 0 0 0 0 1\n1 0 0 0 0 0 1\n", "line 2: expected 8 numbers"},
        {"0 0 0 0 0 0 0 1\n# c\n1 0 0 x 0 0 0 1\n", "line 3: not a number"},
        {"0 0 0 0 0 0 0 1\n0 1 0 0 0 0 0 1\n",
         "line 2: time 0.000000 s does not come after 0.000000 s (line 1)"},
        {"0 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 2\n", "line 2: the quaternion (qx qy qz qw) has length 2"},
        {"0 0 0 0 0 0 0 1\n", "has 1 pose sample(s)"},
        {"0 0 0 0 0 0 0 1\n1 nan 0 0 0 0 0 1\n", "line 2: a value is not finite"},
    };
    for (const Case& c : cases) {
        auto path = parseTumTrajectory(c.text, QStringLiteral("trajectory.txt"));
        ASSERT_FALSE(path) << c.text;
        EXPECT_TRUE(errorOf(path.error()).contains(QLatin1String(c.expected)))
            << errorOf(path.error()).toStdString();
        EXPECT_TRUE(errorOf(path.error()).startsWith(QLatin1String("trajectory.txt")));
    }
}

TEST(TumTrajectory, WritesWhatItReads) {
    QTemporaryDir dir;
    std::vector<StampedPose> samples;
    for (int i = 0; i < 50; ++i)
        samples.push_back({1000.0 + 0.05 * i, {0.1 * i, -0.2 * i, 0.0}, yawQuaternion(0.03 * i)});
    const QString file = dir.filePath(QStringLiteral("t.txt"));
    ASSERT_FALSE(writeTumTrajectory(file, Trajectory(samples), QStringLiteral("test")));
    auto back = readTumTrajectory(file);
    ASSERT_TRUE(back);
    ASSERT_EQ(back.value().samples().size(), samples.size());
    for (std::size_t i = 0; i < samples.size(); ++i) {
        EXPECT_NEAR(back.value().samples()[i].t, samples[i].t, 1e-6);
        EXPECT_NEAR(back.value().samples()[i].position.x(), samples[i].position.x(), 1e-6);
        EXPECT_NEAR(back.value().samples()[i].orientation.angularDistance(samples[i].orientation), 0.0, 1e-7);
    }
}

TEST(TumTrajectory, RefusesADeviceInsteadOfReadingForever) {
    auto path = readTumTrajectory(QStringLiteral("/dev/zero"));
    ASSERT_FALSE(path);
    EXPECT_TRUE(errorOf(path.error()).contains(QLatin1String("not a regular file")));
}

// Found by the image_list fuzz target: every images.txt cost its 256 MiB limit in memory before reading.
TEST(BoundedFile, ASmallFileUnderAHugeLimitCostsItsSizeNotTheLimit) {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("images.txt"));
    writeFile(file, "1.0 a.png\n");
    // A limit no allocation could meet: reading may only take what the file holds.
    const auto text = readBoundedFile(file, qint64(1) << 50, QStringLiteral("an image list"));
    ASSERT_TRUE(text) << errorOf(text.error()).toStdString();
    EXPECT_EQ(text.value(), QByteArray("1.0 a.png\n"));
    // The limit still holds, one byte over it refused.
    writeFile(file, QByteArray(70 * 1024 + 1, 'x'));
    EXPECT_FALSE(readBoundedFile(file, 70 * 1024, QStringLiteral("an image list")));
    writeFile(file, QByteArray(70 * 1024, 'x'));
    EXPECT_TRUE(readBoundedFile(file, 70 * 1024, QStringLiteral("an image list")));
}

TEST(CameraCalibration, ReadsRosCameraInfoYaml) {
    QTemporaryDir dir;
    // As ROS's camera_calibration writes it (ost.yaml).
    const QString file = dir.filePath(QStringLiteral("camera.yaml"));
    writeFile(file, "image_width: 640\n"
                    "image_height: 480\n"
                    "camera_name: narrow_stereo\n"
                    "camera_matrix:\n"
                    "  rows: 3\n"
                    "  cols: 3\n"
                    "  data: [525.1, 0.0, 319.2, 0.0, 524.7, 240.8, 0.0, 0.0, 1.0]\n"
                    "distortion_model: plumb_bob\n"
                    "distortion_coefficients:\n"
                    "  rows: 1\n"
                    "  cols: 5\n"
                    "  data: [0.1623, -0.2869, 0.0012, -0.0006, 0.0]\n"
                    "rectification_matrix:\n"
                    "  rows: 3\n"
                    "  cols: 3\n"
                    "  data: [1, 0, 0, 0, 1, 0, 0, 0, 1]\n"
                    "projection_matrix:\n"
                    "  rows: 3\n"
                    "  cols: 4\n"
                    "  data: [530.2, 0, 318.9, 0, 0, 531.0, 241.3, 0, 0, 0, 1, 0]\n");
    auto camera = readCameraCalibration(file);
    ASSERT_TRUE(camera) << errorOf(camera.error()).toStdString();
    EXPECT_EQ(camera.value().width, 640);
    EXPECT_EQ(camera.value().height, 480);
    EXPECT_DOUBLE_EQ(camera.value().fx, 525.1);
    EXPECT_DOUBLE_EQ(camera.value().fy, 524.7);
    EXPECT_DOUBLE_EQ(camera.value().cx, 319.2);
    EXPECT_DOUBLE_EQ(camera.value().cy, 240.8);
    EXPECT_EQ(camera.value().distortionModel, DistortionModel::PlumbBob);
    EXPECT_EQ(camera.value().distortion, (std::vector<double>{0.1623, -0.2869, 0.0012, -0.0006, 0.0}));
}

TEST(CameraCalibration, ReadsWhatOpenCvsFileStorageWrites) {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("calib.yaml"));
    {
        // The independent writer: OpenCV itself, with the names its calibration sample uses.
        cv::FileStorage fs(file.toStdString(), cv::FileStorage::WRITE);
        fs << "image_width" << 1280 << "image_height" << 800;
        fs << "camera_matrix" << cv::Mat(cv::Matx33d(901.5, 0, 640.2, 0, 899.8, 401.1, 0, 0, 1));
        fs << "distortion_coefficients"
           << cv::Mat(cv::Matx<double, 1, 8>(-0.1, 0.02, 0.001, 0.002, 0.0, 0.01, 0.003, 0.0005));
    }
    ASSERT_TRUE(test::readFile(file).startsWith("%YAML:1.0"));
    auto camera = readCameraCalibration(file);
    ASSERT_TRUE(camera) << errorOf(camera.error()).toStdString();
    EXPECT_EQ(camera.value().width, 1280);
    EXPECT_DOUBLE_EQ(camera.value().fx, 901.5);
    EXPECT_DOUBLE_EQ(camera.value().cy, 401.1);
    EXPECT_EQ(camera.value().distortionModel, DistortionModel::RationalPolynomial);
    ASSERT_EQ(camera.value().distortion.size(), 8u);
    EXPECT_DOUBLE_EQ(camera.value().distortion[5], 0.01);
}

TEST(CameraCalibration, NamesFieldAndLineOfEachProblem) {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("camera.yaml"));
    struct Case {
        const char* text;
        const char* expected;
    } cases[] = {
        {"image_width: 640\n", "field 'camera_matrix': is missing"},
        {"camera_matrix:\n  rows: 3\n  cols: 3\n  data: [1, 0, 0, 0, 1, 0, 0, 0]\n",
         "field 'camera_matrix' (line 4): 'data' has 8 numbers; rows × cols is 9"},
        {"camera_matrix: {rows: 3, cols: 3, data: [-5, 0, 1, 0, 5, 1, 0, 0, 1]}\n", "must be positive"},
        {"camera_matrix: {rows: 3, cols: 3, data: [5, 0, 1, 0, 5, 1, 0, 0, 1]}\ndistortion_model: "
         "equidistant\n",
         "field 'distortion_model' (line 2): “equidistant” is not supported"},
        {"camera_matrix: {rows: 3, cols: 3, data: [5, 0, 1, 0, 5, 1, 0, 0, 1]}\ndistortion_model: plumb_bob\n"
         "distortion_coefficients: {rows: 1, cols: 3, data: [0, 0, 0]}\n",
         "has 3 coefficients; plumb_bob takes 4 or 5"},
        {"camera_matrix: {rows: 3, cols: 3, data: [5, 0, 1, 0, 5, 1, 0, 0, 1]}\nimage_width: wide\n",
         "field 'image_width' (line 2): expected a positive whole number"},
        {"camera_matrix: [\n", "not valid YAML"},
        {"camera_matrix: {rows: 3, cols: 3, data: [5, 0, 1, 0, 5, x, 0, 0, 1]}\n",
         "element 6 is not a finite number"},
    };
    for (const Case& c : cases) {
        writeFile(file, c.text);
        auto camera = readCameraCalibration(file);
        ASSERT_FALSE(camera) << c.text;
        EXPECT_TRUE(errorOf(camera.error()).contains(QString::fromUtf8(c.expected)))
            << errorOf(camera.error()).toStdString();
        EXPECT_TRUE(errorOf(camera.error()).startsWith(file));
    }
}

TEST(CameraRig, ReadsTheMountingAndTheTimeOffset) {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("rig.yaml"));
    // The optical frame of a camera looking straight ahead: z forward = base x, x right = base -y,
    // y down = base -z (REP 103 base_link -> camera_optical_frame, quaternion (-0.5, 0.5, -0.5, 0.5)).
    writeFile(file, "camera_in_base:\n  translation: [0.2, 0.0, 1.0]\n  quaternion: [-0.5, 0.5, -0.5, 0.5]\n"
                    "time_offset_s: -0.035\n");
    auto rig = readCameraRig(file);
    ASSERT_TRUE(rig) << errorOf(rig.error()).toStdString();
    const Eigen::Matrix3d r = rig.value().cameraInBase.linear();
    EXPECT_TRUE(r.col(2).isApprox(Eigen::Vector3d::UnitX(), 1e-12));  // optical z = forward
    EXPECT_TRUE(r.col(0).isApprox(-Eigen::Vector3d::UnitY(), 1e-12)); // optical x = right
    EXPECT_TRUE(r.col(1).isApprox(-Eigen::Vector3d::UnitZ(), 1e-12)); // optical y = down
    EXPECT_TRUE(rig.value().cameraInBase.translation().isApprox(Eigen::Vector3d(0.2, 0, 1.0)));
    EXPECT_DOUBLE_EQ(rig.value().timeOffsetS, -0.035);

    writeFile(file, "camera_in_base:\n  translation: [0.2, 0.0]\n  quaternion: [0, 0, 0, 1]\n");
    auto bad = readCameraRig(file);
    ASSERT_FALSE(bad);
    EXPECT_TRUE(errorOf(bad.error())
                    .contains(QLatin1String("field 'translation' (line 2): expected a list of 3 numbers")))
        << errorOf(bad.error()).toStdString();
    writeFile(file, "camera:\n  translation: [0, 0, 0]\n");
    EXPECT_TRUE(errorOf(readCameraRig(file).error()).contains(QLatin1String("'camera_in_base'")));
    writeFile(file, "camera_in_base: {translation: [0, 0, 0], quaternion: [0, 0, 0, 0.5]}\n");
    EXPECT_TRUE(errorOf(readCameraRig(file).error()).contains(QLatin1String("has length 0.5")));
}

namespace {

/// A small valid run: 3 images at 0.0, 0.5 and 5.0 s, a path from 0 to 1 s at 10 Hz.
QString writeRun(const QTemporaryDir& dir) {
    const QString root = dir.path();
    writeFile(root + QStringLiteral("/camera.yaml"),
              "camera_matrix: {rows: 3, cols: 3, data: [525, 0, 319.5, 0, 525, 239.5, 0, 0, 1]}\n");
    writeFile(root + QStringLiteral("/rig.yaml"),
              "camera_in_base: {translation: [0.2, 0, 1], quaternion: [-0.5, 0.5, -0.5, 0.5]}\n");
    QByteArray path = "# t x y z qx qy qz qw\n";
    for (int i = 0; i <= 10; ++i)
        path += QByteArray::number(0.1 * i, 'f', 3) + " 0 0 0 0 0 0 1\n";
    writeFile(root + QStringLiteral("/trajectory.txt"), path);
    for (const char* name : {"images/a.png", "images/b.png", "images/c.png"})
        writeFile(root + QLatin1Char('/') + QLatin1String(name), "not decoded here");
    writeFile(root + QStringLiteral("/images.txt"),
              "# timestamp filename\n0.0 images/a.png\n0.5 images/b.png\n5.0 images/c.png\n");
    return root;
}

} // namespace

TEST(ExplorationRun, ReadsTheFolderAndCountsFramesThePathDoesNotCover) {
    QTemporaryDir dir;
    auto run = readExplorationRun(writeRun(dir));
    ASSERT_TRUE(run) << errorOf(run.error()).toStdString();
    ASSERT_EQ(run.value().frames.size(), 3u);
    EXPECT_EQ(run.value().frames[1].line, 3);
    EXPECT_TRUE(run.value().frames[2].path.endsWith(QLatin1String("images/c.png")));
    ASSERT_EQ(run.value().warnings.size(), 1);
    EXPECT_TRUE(run.value().warnings.first().contains(QLatin1String("1 of 3 images (the first on line 4)")));
}

TEST(ExplorationRun, NamesWhatIsMissingOrWrong) {
    {
        QTemporaryDir dir;
        const QString root = writeRun(dir);
        QFile::remove(root + QStringLiteral("/rig.yaml"));
        auto run = readExplorationRun(root);
        ASSERT_FALSE(run);
        EXPECT_TRUE(errorOf(run.error()).contains(QLatin1String("rig.yaml: is missing")));
    }
    {
        QTemporaryDir dir;
        const QString root = writeRun(dir);
        writeFile(root + QStringLiteral("/images.txt"), "0.0 images/a.png\n0.1 images/nope.png\n");
        auto run = readExplorationRun(root);
        ASSERT_FALSE(run);
        EXPECT_TRUE(
            errorOf(run.error())
                .contains(QLatin1String("images.txt: line 2: the image images/nope.png does not exist")))
            << errorOf(run.error()).toStdString();
    }
    {
        QTemporaryDir dir;
        const QString root = writeRun(dir);
        writeFile(root + QStringLiteral("/images.txt"), "100.0 images/a.png\n");
        auto run = readExplorationRun(root);
        ASSERT_FALSE(run);
        EXPECT_TRUE(errorOf(run.error()).contains(QLatin1String("no image time lies on the path")));
    }
    {
        QTemporaryDir dir;
        const QString root = writeRun(dir);
        // The rig's time offset brings the images onto the path's clock.
        writeFile(root + QStringLiteral("/images.txt"), "100.0 images/a.png\n");
        writeFile(
            root + QStringLiteral("/rig.yaml"),
            "camera_in_base: {translation: [0, 0, 1], quaternion: [0, 0, 0, 1]}\ntime_offset_s: -99.5\n");
        auto run = readExplorationRun(root);
        ASSERT_TRUE(run) << errorOf(run.error()).toStdString();
        EXPECT_TRUE(run.value().warnings.isEmpty());
    }
    {
        QTemporaryDir dir;
        const QString root = writeRun(dir);
        writeFile(root + QStringLiteral("/images.txt"), "0.0\n");
        auto run = readExplorationRun(root);
        ASSERT_FALSE(run);
        EXPECT_TRUE(errorOf(run.error()).contains(QLatin1String("line 1: expected 'timestamp filename'")));
    }
}
