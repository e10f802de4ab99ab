// waymark-explore-sim end to end, read back without any of Waymark's readers: yaml-cpp for the YAML,
// cv::FileStorage for OpenCV's calibration, plain parsing for the TUM files, QJson for the truth, and the
// truth's corners recomputed with cv::projectPoints from the poses the files give.
#include "support/test_files.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/imgcodecs.hpp>
#include <yaml-cpp/yaml.h>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <Eigen/Geometry>
#include <gtest/gtest.h>
#include <opencv2/core/eigen.hpp>

#include <cmath>
#include <fstream>
#include <map>
#include <numbers>
#include <sstream>

namespace {

struct SimOutput {
    int exitCode = -1;
    QString out, err;
};

SimOutput explore(const QStringList& args) {
    QProcess p;
    p.start(QStringLiteral(WAYMARK_EXPLORE_SIM), args);
    if (!p.waitForFinished(240000) || p.exitStatus() != QProcess::NormalExit)
        return {};
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

QString demoProject() {
    return waymark::test::sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark"));
}

struct Stamped {
    double t;
    std::vector<double> values;
};

/// A TUM-style text file: `#` comments, whitespace-separated columns, the first a timestamp.
std::vector<Stamped> readStamped(const QString& path, std::vector<std::string>* names = nullptr) {
    std::ifstream in(path.toStdString());
    std::vector<Stamped> rows;
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#')
            continue;
        std::istringstream fields(line);
        Stamped s;
        fields >> s.t;
        if (names) {
            std::string name;
            fields >> name;
            names->push_back(name);
        } else {
            double v;
            while (fields >> v)
                s.values.push_back(v);
        }
        rows.push_back(s);
    }
    return rows;
}

QJsonObject readJson(const QString& path) {
    QFile f(path);
    EXPECT_TRUE(f.open(QIODevice::ReadOnly)) << path.toStdString();
    return QJsonDocument::fromJson(f.readAll()).object();
}

std::vector<double> yamlList(const YAML::Node& node) {
    std::vector<double> v;
    for (const auto& item : node)
        v.push_back(item.as<double>());
    return v;
}

/// The code's outer corners from the truth's x, y, z, theta, by the convention written out here again:
/// wall codes z = (cos θ, sin θ, 0), y up; ceiling codes z down, y = (cos θ, sin θ, 0); x = y × z.
std::vector<cv::Point3d> cornersFromTruth(const QJsonObject& code) {
    const double th = code[QStringLiteral("theta")].toDouble();
    const Eigen::Vector3d c(code[QStringLiteral("x")].toDouble(), code[QStringLiteral("y")].toDouble(),
                            code[QStringLiteral("z")].toDouble());
    const bool wall = code[QStringLiteral("kind")].toString() == QStringLiteral("doorplate");
    const Eigen::Vector3d z =
        wall ? Eigen::Vector3d(std::cos(th), std::sin(th), 0) : Eigen::Vector3d(0, 0, -1);
    const Eigen::Vector3d y =
        wall ? Eigen::Vector3d(0, 0, 1) : Eigen::Vector3d(std::cos(th), std::sin(th), 0);
    const Eigen::Vector3d x = y.cross(z);
    const double h = code[QStringLiteral("width_mm")].toDouble() / 2000.0;
    std::vector<cv::Point3d> corners;
    for (const auto& [a, b] : {std::pair{-h, h}, {h, h}, {h, -h}, {-h, -h}}) {
        const Eigen::Vector3d p = c + a * x + b * y;
        corners.emplace_back(p.x(), p.y(), p.z());
    }
    return corners;
}

class ExploreSimCli : public ::testing::Test {
protected:
    static void SetUpTestSuite() {
        s_dir = new QTemporaryDir;
        s_run = new SimOutput(explore(
            {QStringLiteral("--project"), demoProject(), QStringLiteral("--map"), QStringLiteral("icu"),
             QStringLiteral("--out"), s_dir->path() + QStringLiteral("/run"), QStringLiteral("--fps"),
             QStringLiteral("3"), QStringLiteral("--jitter"), QStringLiteral("0.05"),
             QStringLiteral("--drift"), QStringLiteral("--seed"), QStringLiteral("4")}));
    }
    static void TearDownTestSuite() {
        delete s_run;
        delete s_dir;
    }
    static QString path(const QString& name) { return s_dir->path() + QStringLiteral("/run/") + name; }
    static inline QTemporaryDir* s_dir = nullptr;
    static inline SimOutput* s_run = nullptr;
};

} // namespace

TEST_F(ExploreSimCli, WritesTheRunsFiles) {
    ASSERT_EQ(s_run->exitCode, 0) << s_run->err.toStdString();
    for (const char* name : {"camera.yaml", "rig.yaml", "trajectory.txt", "images.txt", "truth.json"})
        EXPECT_TRUE(QFile::exists(path(QLatin1String(name)))) << name;

    const YAML::Node camera = YAML::LoadFile(path(QStringLiteral("camera.yaml")).toStdString());
    EXPECT_EQ(camera["image_width"].as<int>(), 640);
    EXPECT_EQ(camera["image_height"].as<int>(), 480);
    EXPECT_EQ(camera["distortion_model"].as<std::string>(), "plumb_bob");
    EXPECT_EQ(yamlList(camera["camera_matrix"]["data"]),
              (std::vector<double>{525, 0, 319.5, 0, 525, 239.5, 0, 0, 1}));
    EXPECT_EQ(camera["distortion_coefficients"]["cols"].as<int>(), 5);
    EXPECT_EQ(camera["projection_matrix"]["rows"].as<int>(), 3);
    EXPECT_EQ(camera["projection_matrix"]["cols"].as<int>(), 4);
    EXPECT_EQ(yamlList(camera["projection_matrix"]["data"]).size(), 12u);

    const YAML::Node rig = YAML::LoadFile(path(QStringLiteral("rig.yaml")).toStdString());
    EXPECT_EQ(yamlList(rig["camera_in_base"]["translation"]), (std::vector<double>{0.2, 0.0, 1.0}));
    const std::vector<double> q = yamlList(rig["camera_in_base"]["quaternion"]);
    ASSERT_EQ(q.size(), 4u);
    const Eigen::Matrix3d r = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).toRotationMatrix();
    // The optical axis forward and 15° up, the image's x axis to the robot's right.
    EXPECT_NEAR(std::asin(r(2, 2)) * 180 / std::numbers::pi, 15.0, 1e-9);
    EXPECT_NEAR(r(1, 0), -1.0, 1e-9);
    EXPECT_EQ(rig["time_offset_s"].as<double>(), 0.0);
}

TEST_F(ExploreSimCli, TrajectoryCoversEveryImage) {
    ASSERT_EQ(s_run->exitCode, 0) << s_run->err.toStdString();
    const std::vector<Stamped> trajectory = readStamped(path(QStringLiteral("trajectory.txt")));
    ASSERT_GT(trajectory.size(), 100u);
    for (std::size_t i = 0; i < trajectory.size(); ++i) {
        ASSERT_EQ(trajectory[i].values.size(), 7u);
        const auto& v = trajectory[i].values;
        EXPECT_EQ(v[2], 0.0); // on the floor
        EXPECT_EQ(v[3], 0.0); // yaw only
        EXPECT_EQ(v[4], 0.0);
        EXPECT_NEAR(v[5] * v[5] + v[6] * v[6], 1.0, 1e-8);
        if (i > 0) {
            EXPECT_GT(trajectory[i].t, trajectory[i - 1].t);
            EXPECT_LE(trajectory[i].t - trajectory[i - 1].t, 0.05 + 1e-6); // 20 Hz
        }
    }
    std::vector<std::string> names;
    const std::vector<Stamped> images = readStamped(path(QStringLiteral("images.txt")), &names);
    ASSERT_GT(images.size(), 50u);
    for (std::size_t i = 0; i < images.size(); ++i) {
        EXPECT_GT(images[i].t, trajectory.front().t);
        EXPECT_LT(images[i].t, trajectory.back().t);
    }
    for (std::size_t i : {std::size_t(0), images.size() / 2, images.size() - 1}) {
        const cv::Mat image =
            cv::imread(path(QString::fromStdString(names[i])).toStdString(), cv::IMREAD_UNCHANGED);
        ASSERT_FALSE(image.empty()) << names[i];
        EXPECT_EQ(image.cols, 640);
        EXPECT_EQ(image.rows, 480);
    }
}

TEST_F(ExploreSimCli, TruthCornersAreOpenCvsProjectionsOfTheTruthPoses) {
    ASSERT_EQ(s_run->exitCode, 0) << s_run->err.toStdString();
    const QJsonObject truth = readJson(path(QStringLiteral("truth.json")));
    EXPECT_EQ(truth[QStringLiteral("map")].toString(), QStringLiteral("icu"));
    const YAML::Node camera = YAML::LoadFile(path(QStringLiteral("camera.yaml")).toStdString());
    const YAML::Node rigYaml = YAML::LoadFile(path(QStringLiteral("rig.yaml")).toStdString());
    const std::vector<double> k = yamlList(camera["camera_matrix"]["data"]);
    const std::vector<double> dist = yamlList(camera["distortion_coefficients"]["data"]);
    const cv::Mat K = (cv::Mat_<double>(3, 3) << k[0], k[1], k[2], k[3], k[4], k[5], k[6], k[7], k[8]);
    const std::vector<double> t = yamlList(rigYaml["camera_in_base"]["translation"]);
    const std::vector<double> q = yamlList(rigYaml["camera_in_base"]["quaternion"]);
    Eigen::Isometry3d cameraInBase = Eigen::Isometry3d::Identity();
    cameraInBase.linear() = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).toRotationMatrix();
    cameraInBase.translation() = Eigen::Vector3d(t[0], t[1], t[2]);

    std::map<QString, QJsonObject> codes; // by text or tag
    for (const QJsonValue& v : truth[QStringLiteral("codes")].toArray()) {
        const QJsonObject c = v.toObject();
        codes[c.contains(QStringLiteral("text")) ? c[QStringLiteral("text")].toString()
                                                 : QString::number(c[QStringLiteral("tag")].toInt())] = c;
        if (c[QStringLiteral("kind")].toString() == QStringLiteral("doorplate")) {
            EXPECT_TRUE(c[QStringLiteral("text")].toString().contains(QStringLiteral("X-WAYMARK-POI:") +
                                                                      c[QStringLiteral("poi")].toString()));
            EXPECT_EQ(c[QStringLiteral("poi_pose")].toArray().size(), 3);
        }
    }
    ASSERT_FALSE(codes.empty());
    int checked = 0;
    std::map<QString, int> seen;
    double worst = 0.0;
    for (const QJsonValue& fv : truth[QStringLiteral("frames")].toArray()) {
        const QJsonObject f = fv.toObject();
        const QJsonArray pose = f[QStringLiteral("base_pose")].toArray();
        EXPECT_LE(std::abs(f[QStringLiteral("t_stamp")].toDouble() - f[QStringLiteral("t_true")].toDouble()),
                  0.05 + 1e-9);
        Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
        base.linear() = Eigen::AngleAxisd(pose[2].toDouble(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
        base.translation() = Eigen::Vector3d(pose[0].toDouble(), pose[1].toDouble(), 0);
        const Eigen::Isometry3d mapToCamera = (base * cameraInBase).inverse();
        cv::Mat rotation;
        cv::eigen2cv(Eigen::Matrix3d(mapToCamera.linear()), rotation);
        cv::Vec3d rvec;
        cv::Rodrigues(rotation, rvec);
        const cv::Vec3d tvec(mapToCamera.translation().x(), mapToCamera.translation().y(),
                             mapToCamera.translation().z());
        for (const QJsonValue& sv : f[QStringLiteral("codes")].toArray()) {
            const QJsonObject s = sv.toObject();
            const QString key = s.contains(QStringLiteral("text"))
                                    ? s[QStringLiteral("text")].toString()
                                    : QString::number(s[QStringLiteral("tag")].toInt());
            ASSERT_TRUE(codes.count(key));
            std::vector<cv::Point2d> expected;
            cv::projectPoints(cornersFromTruth(codes[key]), rvec, tvec, K, dist, expected);
            const QJsonArray corners = s[QStringLiteral("corners")].toArray();
            ASSERT_EQ(corners.size(), 4);
            for (int i = 0; i < 4; ++i) {
                const double du = corners[i].toArray()[0].toDouble() - expected[std::size_t(i)].x;
                const double dv = corners[i].toArray()[1].toDouble() - expected[std::size_t(i)].y;
                worst = std::max(worst, std::hypot(du, dv));
                EXPECT_GT(expected[std::size_t(i)].x, -0.5);
                EXPECT_LT(expected[std::size_t(i)].x, 639.5);
            }
            ++checked;
            ++seen[key];
        }
    }
    EXPECT_LT(worst, 1e-6);
    EXPECT_GT(checked, 5);
    for (const auto& [key, code] : codes) {
        if (code[QStringLiteral("kind")].toString() == QStringLiteral("doorplate")) {
            EXPECT_GE(seen[key], 3) << code[QStringLiteral("name")].toString().toStdString();
        }
    }
}

TEST(ExploreSimCliOptions, OpenCvCalibrationAndPngFrames) {
    QTemporaryDir dir;
    const QString out = dir.path() + QStringLiteral("/run");
    const SimOutput run =
        explore({QStringLiteral("--project"), demoProject(), QStringLiteral("--map"), QStringLiteral("icu"),
                 QStringLiteral("--out"), out, QStringLiteral("--frames"), QStringLiteral("4"),
                 QStringLiteral("--png"), QStringLiteral("--opencv-calibration"),
                 QStringLiteral("--resolution"), QStringLiteral("1280x800")});
    ASSERT_EQ(run.exitCode, 0) << run.err.toStdString();
    cv::FileStorage fs((out + QStringLiteral("/camera.yaml")).toStdString(), cv::FileStorage::READ);
    ASSERT_TRUE(fs.isOpened());
    cv::Mat k, d;
    fs["camera_matrix"] >> k;
    fs["distortion_coefficients"] >> d;
    EXPECT_EQ(k.at<double>(0, 0), 900.0);
    EXPECT_EQ(k.at<double>(1, 2), 399.5);
    EXPECT_EQ(d.total(), 5u);
    const QStringList images = QDir(out + QStringLiteral("/images")).entryList({QStringLiteral("*.png")});
    ASSERT_EQ(images.size(), 4);
    const cv::Mat image =
        cv::imread((out + QStringLiteral("/images/") + images[0]).toStdString(), cv::IMREAD_UNCHANGED);
    EXPECT_EQ(image.cols, 1280);
    EXPECT_EQ(image.rows, 800);
}

TEST(ExploreSimCliOptions, BadInputWritesNothing) {
    QTemporaryDir dir;
    const QString out = dir.path() + QStringLiteral("/run");
    SimOutput run = explore({QStringLiteral("--project"), demoProject(), QStringLiteral("--map"),
                             QStringLiteral("nowhere"), QStringLiteral("--out"), out});
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_TRUE(run.err.contains(QStringLiteral("nowhere"))) << run.err.toStdString();
    run = explore({QStringLiteral("--project"), demoProject(), QStringLiteral("--map"), QStringLiteral("icu"),
                   QStringLiteral("--out"), out, QStringLiteral("--resolution"), QStringLiteral("800x600")});
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_TRUE(run.err.contains(QStringLiteral("--resolution"))) << run.err.toStdString();
    run = explore({QStringLiteral("--project"), demoProject(), QStringLiteral("--map"), QStringLiteral("icu"),
                   QStringLiteral("--out"), out, QStringLiteral("--fps"), QStringLiteral("fast")});
    EXPECT_EQ(run.exitCode, 2);
    run = explore({QStringLiteral("--project"), dir.path() + QStringLiteral("/missing.waymark"),
                   QStringLiteral("--map"), QStringLiteral("icu"), QStringLiteral("--out"), out});
    EXPECT_EQ(run.exitCode, 1);
    EXPECT_FALSE(QFileInfo::exists(out));
}

TEST(ExploreSimCliOptions, PhotosWithTheirTruth) {
    QTemporaryDir dir;
    const SimOutput run = explore({QStringLiteral("--photos"), dir.path(), QStringLiteral("--count"),
                                   QStringLiteral("6"), QStringLiteral("--seed"), QStringLiteral("2")});
    ASSERT_EQ(run.exitCode, 0) << run.err.toStdString();
    const QJsonArray photos =
        readJson(dir.path() + QStringLiteral("/truth.json"))[QStringLiteral("photos")].toArray();
    ASSERT_EQ(photos.size(), 6);
    for (const QJsonValue& v : photos) {
        const QJsonObject p = v.toObject();
        EXPECT_TRUE(p[QStringLiteral("text")].toString().startsWith(QStringLiteral("BEGIN:VCARD")));
        EXPECT_EQ(p[QStringLiteral("corners")].toArray().size(), 4);
        const cv::Mat image =
            cv::imread((dir.path() + QLatin1Char('/') + p[QStringLiteral("image")].toString()).toStdString());
        EXPECT_FALSE(image.empty());
    }
}
