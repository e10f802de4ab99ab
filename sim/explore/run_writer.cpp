#include "run_writer.h"

#include <opencv2/core.hpp>

#include <QSaveFile>

#include <charconv>
#include <cmath>

namespace waymark::explore {

QString number(double value) {
    char buffer[64];
    const auto r = std::to_chars(buffer, buffer + sizeof buffer, value);
    return QString::fromLatin1(buffer, int(r.ptr - buffer));
}

namespace {

QString list(const std::vector<double>& values) {
    QStringList items;
    for (double v : values)
        items << number(v);
    return QLatin1Char('[') + items.join(QStringLiteral(", ")) + QLatin1Char(']');
}

QString matrix(const char* name, int rows, int cols, const std::vector<double>& data) {
    return QStringLiteral("%1:\n  rows: %2\n  cols: %3\n  data: %4\n")
        .arg(QLatin1String(name))
        .arg(rows)
        .arg(cols)
        .arg(list(data));
}

} // namespace

QByteArray cameraInfoYaml(const SimCamera& c, const QString& cameraName) {
    QString y;
    y += QStringLiteral("image_width: %1\nimage_height: %2\ncamera_name: %3\n")
             .arg(c.width)
             .arg(c.height)
             .arg(cameraName);
    y += matrix("camera_matrix", 3, 3, {c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1});
    y += QStringLiteral("distortion_model: plumb_bob\n");
    y += matrix("distortion_coefficients", 1, 5, c.distortion());
    y += matrix("rectification_matrix", 3, 3, {1, 0, 0, 0, 1, 0, 0, 0, 1});
    y += matrix("projection_matrix", 3, 4, {c.fx, 0, c.cx, 0, 0, c.fy, c.cy, 0, 0, 0, 1, 0});
    return y.toUtf8();
}

QByteArray openCvCalibrationYaml(const SimCamera& c) {
    cv::FileStorage fs(".yaml",
                       cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
    fs << "image_width" << c.width << "image_height" << c.height;
    fs << "camera_matrix" << (cv::Mat_<double>(3, 3) << c.fx, 0, c.cx, 0, c.fy, c.cy, 0, 0, 1);
    fs << "distortion_coefficients" << (cv::Mat_<double>(1, 5) << c.k1, c.k2, c.p1, c.p2, c.k3);
    return QByteArray::fromStdString(fs.releaseAndGetString());
}

QByteArray rigYaml(const CameraRig& rig) {
    const Eigen::Vector3d t = rig.cameraInBase.translation();
    const Eigen::Quaterniond q(rig.cameraInBase.linear());
    QString y = QStringLiteral(
        "# Where the camera sits on the robot: T_base<-camera. Base frame REP 103 (x forward, y left, z "
        "up);\n"
        "# camera optical frame x right, y down, z forward. Quaternion as [qx, qy, qz, qw].\n");
    y += QStringLiteral("camera_in_base:\n  translation: %1\n  quaternion: %2\ntime_offset_s: %3\n")
             .arg(list({t.x(), t.y(), t.z()}), list({q.x(), q.y(), q.z(), q.w()}), number(rig.timeOffsetS));
    return y.toUtf8();
}

QByteArray tumTrajectory(const std::vector<StampedPose>& poses) {
    QByteArray out = "# robot base in the map frame (TUM): timestamp tx ty tz qx qy qz qw\n";
    char line[160];
    for (const StampedPose& p : poses) {
        const double h = normalizeAngle(p.pose.theta) / 2;
        std::snprintf(line, sizeof line, "%.6f %.6f %.6f 0 0 0 %.9f %.9f\n", p.t, p.pose.x, p.pose.y,
                      std::sin(h), std::cos(h));
        out += line;
    }
    return out;
}

QByteArray imageList(const std::vector<StampedImage>& images) {
    QByteArray out = "# camera frames: timestamp filename\n";
    char stamp[40];
    for (const StampedImage& i : images) {
        std::snprintf(stamp, sizeof stamp, "%.6f ", i.t);
        out += stamp + i.file.toUtf8() + '\n';
    }
    return out;
}

Status writeFileAtomically(const QString& path, const QByteArray& content) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return Error::io(path, file.errorString());
    if (file.write(content) != content.size() || !file.commit())
        return Error::io(path, file.errorString());
    return std::nullopt;
}

} // namespace waymark::explore
