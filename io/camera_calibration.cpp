#include "camera_calibration.h"

#include "bounded_file.h"
#include "yaml_fields.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>

namespace waymark {

namespace {

constexpr qint64 kMaxYamlBytes = qint64(1) << 20;

Result<YAML::Node> loadYaml(const QString& path, const QString& what) {
    auto text = readBoundedFile(path, kMaxYamlBytes, what);
    if (!text)
        return text.error();
    std::string source = text.value().toStdString();
    // OpenCV's FileStorage writes a "%YAML:1.0" directive that YAML parsers refuse; it says nothing we
    // need, so it becomes a comment (the line numbers stay as they are).
    if (source.rfind("%YAML:", 0) == 0)
        source[0] = '#';
    auto doc = parseYamlDocument(source, path);
    if (!doc)
        return doc.error();
    if (!doc.value().IsMap())
        return Error{path, {}, QStringLiteral("expected a YAML mapping; this is not %1").arg(what), {}};
    return doc;
}

/// The numbers of a matrix field in either form ({rows, cols, data} with or without an
/// !!opencv-matrix tag, or a plain list), checked against the size expected (0 = any).
Result<std::vector<double>> matrixField(const QString& path, const YAML::Node& doc, const char* field,
                                        int rows, int cols) {
    const YAML::Node node = doc[field];
    if (!node)
        return Error{
            path, QStringLiteral("field '%1'").arg(QLatin1String(field)), QStringLiteral("is missing"), {}};
    // Copy-constructed, never assigned: assigning a YAML::Node writes into the node it refers to.
    const YAML::Node data = node.IsMap() ? node["data"] : node;
    if (node.IsMap()) {
        if (!data)
            return Error{path, yamlFieldLocation(field, node), QStringLiteral("has no 'data' list"), {}};
        const auto r = yamlNumber(node["rows"]);
        const auto c = yamlNumber(node["cols"]);
        if (!r || !c)
            return Error{path,
                         yamlFieldLocation(field, node),
                         QStringLiteral("needs whole numbers 'rows' and 'cols'"),
                         {}};
        if ((rows && int(*r) != rows) || (cols && int(*c) != cols))
            return Error{path,
                         yamlFieldLocation(field, node),
                         QStringLiteral("is %1 × %2; expected %3 × %4").arg(*r).arg(*c).arg(rows).arg(cols),
                         {}};
        if (data.IsSequence() && int(data.size()) != int(*r) * int(*c))
            return Error{
                path,
                yamlFieldLocation(field, data),
                QStringLiteral("'data' has %1 numbers; rows × cols is %2").arg(data.size()).arg(*r * *c),
                {}};
    }
    if (!data.IsSequence())
        return Error{path, yamlFieldLocation(field, data), QStringLiteral("expected a list of numbers"), {}};
    std::vector<double> values;
    for (std::size_t i = 0; i < data.size(); ++i) {
        const auto v = yamlNumber(data[i]);
        if (!v)
            return Error{path,
                         yamlFieldLocation(field, data[i]),
                         QStringLiteral("element %1 is not a finite number").arg(i + 1),
                         {}};
        values.push_back(*v);
    }
    if (rows && cols && !node.IsMap() && int(values.size()) != rows * cols)
        return Error{path,
                     yamlFieldLocation(field, data),
                     QStringLiteral("has %1 numbers; expected %2").arg(values.size()).arg(rows * cols),
                     {}};
    return values;
}

} // namespace

QString toString(DistortionModel model) {
    return model == DistortionModel::PlumbBob ? QStringLiteral("plumb_bob")
                                              : QStringLiteral("rational_polynomial");
}

Result<CameraModel> readCameraCalibration(const QString& path) {
    auto loaded = loadYaml(path, QStringLiteral("a camera calibration"));
    if (!loaded)
        return loaded.error();
    const YAML::Node& doc = loaded.value();
    CameraModel camera;

    auto k = matrixField(path, doc, "camera_matrix", 3, 3);
    if (!k)
        return k.error();
    const std::vector<double>& K = k.value();
    camera.fx = K[0];
    camera.fy = K[4];
    camera.cx = K[2];
    camera.cy = K[5];
    const YAML::Node kNode = doc["camera_matrix"];
    if (!(camera.fx > 0.0) || !(camera.fy > 0.0))
        return Error{
            path,
            yamlFieldLocation("camera_matrix", kNode),
            QStringLiteral("the focal lengths fx = %1, fy = %2 must be positive").arg(K[0]).arg(K[4]),
            {}};
    if (K[3] != 0.0 || K[6] != 0.0 || K[7] != 0.0 || K[8] != 1.0 || std::abs(K[1]) > 1e-6 * camera.fx)
        return Error{path,
                     yamlFieldLocation("camera_matrix", kNode),
                     QStringLiteral("expected [fx 0 cx; 0 fy cy; 0 0 1] (no skew)"),
                     {}};

    for (auto [field, size] :
         {std::pair{"image_width", &camera.width}, std::pair{"image_height", &camera.height}}) {
        const YAML::Node n = doc[field];
        if (!n)
            continue; // OpenCV calibrations often leave the size out
        const auto v = yamlNumber(n);
        if (!v || *v < 1 || *v != std::floor(*v))
            return Error{path,
                         yamlFieldLocation(field, n),
                         QStringLiteral("expected a positive whole number of pixels"),
                         {}};
        *size = int(*v);
    }

    camera.distortionModel = DistortionModel::PlumbBob;
    if (const YAML::Node m = doc["distortion_model"]) {
        const std::string name = m.IsScalar() ? m.Scalar() : std::string();
        if (name == "rational_polynomial")
            camera.distortionModel = DistortionModel::RationalPolynomial;
        else if (name != "plumb_bob")
            return Error{path,
                         yamlFieldLocation("distortion_model", m),
                         QStringLiteral("“%1” is not supported; expected plumb_bob or rational_polynomial")
                             .arg(QString::fromStdString(name)),
                         {}};
    }
    if (doc["distortion_coefficients"]) {
        auto d = matrixField(path, doc, "distortion_coefficients", 0, 0);
        if (!d)
            return d.error();
        camera.distortion = d.value();
        const std::size_t n = camera.distortion.size();
        const bool fits = camera.distortionModel == DistortionModel::PlumbBob ? (n == 4 || n == 5) : (n == 8);
        // OpenCV writes 5 coefficients, or 8 with CALIB_RATIONAL_MODEL, whatever the ROS name says.
        if (n == 8 && camera.distortionModel == DistortionModel::PlumbBob && !doc["distortion_model"])
            camera.distortionModel = DistortionModel::RationalPolynomial;
        else if (!fits)
            return Error{
                path,
                yamlFieldLocation("distortion_coefficients", doc["distortion_coefficients"]),
                QStringLiteral("has %1 coefficients; %2 takes %3")
                    .arg(n)
                    .arg(toString(camera.distortionModel), camera.distortionModel == DistortionModel::PlumbBob
                                                               ? QStringLiteral("4 or 5")
                                                               : QStringLiteral("8")),
                {}};
    }
    if (doc["projection_matrix"]) {
        auto p = matrixField(path, doc, "projection_matrix", 3, 4);
        if (!p)
            return p.error();
    }
    return camera;
}

Result<CameraRig> readCameraRig(const QString& path) {
    auto loaded = loadYaml(path, QStringLiteral("a camera rig"));
    if (!loaded)
        return loaded.error();
    const YAML::Node& doc = loaded.value();
    const YAML::Node mount = doc["camera_in_base"];
    if (!mount || !mount.IsMap())
        return Error{
            path,
            QStringLiteral("field 'camera_in_base'"),
            QStringLiteral("is missing; expected camera_in_base: {translation: [x, y, z], quaternion: "
                           "[qx, qy, qz, qw]}"),
            {}};
    auto list = [&](const char* field, std::size_t count) -> Result<std::vector<double>> {
        const YAML::Node n = mount[field];
        if (!n || !n.IsSequence() || n.size() != count)
            return Error{path,
                         yamlFieldLocation(field, n ? n : mount),
                         QStringLiteral("expected a list of %1 numbers").arg(count),
                         {}};
        std::vector<double> v;
        for (std::size_t i = 0; i < count; ++i) {
            const auto d = yamlNumber(n[i]);
            if (!d)
                return Error{path,
                             yamlFieldLocation(field, n[i]),
                             QStringLiteral("element %1 is not a finite number").arg(i + 1),
                             {}};
            v.push_back(*d);
        }
        return v;
    };
    auto t = list("translation", 3);
    if (!t)
        return t.error();
    auto q = list("quaternion", 4);
    if (!q)
        return q.error();
    const Eigen::Quaterniond rotation(q.value()[3], q.value()[0], q.value()[1], q.value()[2]);
    if (std::abs(rotation.norm() - 1.0) > 0.01)
        return Error{
            path,
            yamlFieldLocation("quaternion", mount["quaternion"]),
            QStringLiteral("has length %1, not 1 (order qx, qy, qz, qw)").arg(rotation.norm(), 0, 'g', 4),
            {}};
    CameraRig rig;
    rig.cameraInBase.linear() = rotation.normalized().toRotationMatrix();
    rig.cameraInBase.translation() = Eigen::Vector3d(t.value()[0], t.value()[1], t.value()[2]);
    if (const YAML::Node offset = doc["time_offset_s"]) {
        const auto d = yamlNumber(offset);
        if (!d)
            return Error{path,
                         yamlFieldLocation("time_offset_s", offset),
                         QStringLiteral("expected a number of seconds"),
                         {}};
        rig.timeOffsetS = *d;
    }
    return rig;
}

} // namespace waymark
