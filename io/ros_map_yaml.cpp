#include "ros_map_yaml.h"

#include "bounded_file.h"
#include "yaml_fields.h"

#include <QFile>
#include <QSaveFile>

#include <yaml-cpp/yaml.h>

#include <cmath>

namespace waymark {

namespace {

Error fieldError(const QString& path, const YAML::Node& node, const char* field, const QString& message) {
    return Error{path, yamlFieldLocation(field, node), message, {}};
}

} // namespace

QString toString(MapMode mode) {
    switch (mode) {
    case MapMode::Trinary:
        return QStringLiteral("trinary");
    case MapMode::Scale:
        return QStringLiteral("scale");
    case MapMode::Raw:
        return QStringLiteral("raw");
    }
    return QStringLiteral("trinary");
}

std::optional<MapMode> mapModeFromString(const QString& text) {
    for (MapMode m : {MapMode::Trinary, MapMode::Scale, MapMode::Raw})
        if (toString(m) == text)
            return m;
    return std::nullopt;
}

Result<MapMetadata> readMapYaml(const QString& yamlPath) {
    const auto text = readBoundedFile(yamlPath, qint64(1) << 20, QStringLiteral("a map YAML"));
    if (!text)
        return text.error();
    auto parsed = parseYamlDocument(text.value().toStdString(), yamlPath);
    if (!parsed)
        return parsed.error();
    const YAML::Node doc = parsed.value();
    if (!doc.IsMap())
        return Error{yamlPath,
                     {},
                     QStringLiteral("expected a mapping with the fields image, resolution, origin, ..."),
                     {}};

    MapMetadata meta;
    try {
        const YAML::Node image = doc["image"];
        if (!image)
            return Error{yamlPath,
                         QStringLiteral("field 'image'"),
                         QStringLiteral("missing (the map's image file)"),
                         {}};
        if (!image.IsScalar() || image.as<std::string>().empty())
            return fieldError(yamlPath, image, "image", QStringLiteral("expected a file name"));
        meta.image = QString::fromStdString(image.as<std::string>());

        const YAML::Node resolution = doc["resolution"];
        if (!resolution)
            return Error{yamlPath,
                         QStringLiteral("field 'resolution'"),
                         QStringLiteral("missing (metres per cell)"),
                         {}};
        const auto res = yamlNumber(resolution);
        if (!res || *res <= 0)
            return fieldError(yamlPath, resolution, "resolution",
                              QStringLiteral("expected a positive number of metres per cell"));
        meta.resolution = *res;

        const YAML::Node origin = doc["origin"];
        if (!origin)
            return Error{yamlPath,
                         QStringLiteral("field 'origin'"),
                         QStringLiteral("missing ([x, y, yaw] of the lower-left pixel)"),
                         {}};
        if (!origin.IsSequence() || origin.size() != 3)
            return fieldError(yamlPath, origin, "origin",
                              QStringLiteral("expected a list of three numbers [x, y, yaw]"));
        double o[3];
        for (std::size_t i = 0; i < 3; ++i) {
            const auto v = yamlNumber(origin[i]);
            if (!v)
                return fieldError(yamlPath, origin, "origin",
                                  QStringLiteral("element %1 is not a number").arg(i + 1));
            o[i] = *v;
        }
        meta.origin = {o[0], o[1], o[2]};

        for (const auto& [key, target] : {std::pair{"occupied_thresh", &meta.occupiedThresh},
                                          std::pair{"free_thresh", &meta.freeThresh}}) {
            const YAML::Node node = doc[key];
            if (!node)
                return Error{yamlPath,
                             QStringLiteral("field '%1'").arg(QLatin1String(key)),
                             QStringLiteral("missing (a probability between 0 and 1)"),
                             {}};
            const auto v = yamlNumber(node);
            if (!v || *v < 0 || *v > 1)
                return fieldError(yamlPath, node, key, QStringLiteral("expected a number between 0 and 1"));
            *target = *v;
        }
        if (meta.freeThresh >= meta.occupiedThresh)
            return fieldError(yamlPath, doc["free_thresh"], "free_thresh",
                              QStringLiteral("free_thresh (%1) must be below occupied_thresh (%2)")
                                  .arg(meta.freeThresh)
                                  .arg(meta.occupiedThresh));

        if (const YAML::Node negate = doc["negate"]) {
            const std::string v = negate.IsScalar() ? negate.as<std::string>() : std::string();
            if (v == "0" || v == "false" || v == "False")
                meta.negate = false;
            else if (v == "1" || v == "true" || v == "True")
                meta.negate = true;
            else
                return fieldError(yamlPath, negate, "negate", QStringLiteral("expected 0, 1, true or false"));
        }
        if (const YAML::Node mode = doc["mode"]) {
            const auto m = mode.IsScalar() ? mapModeFromString(QString::fromStdString(mode.as<std::string>()))
                                           : std::nullopt;
            if (!m)
                return fieldError(yamlPath, mode, "mode", QStringLiteral("expected trinary, scale or raw"));
            meta.mode = *m;
        }
    } catch (const YAML::Exception& e) {
        return Error{
            yamlPath, QStringLiteral("line %1").arg(e.mark.line + 1), QString::fromStdString(e.msg), {}};
    }
    return meta;
}

Status writeMapYaml(const QString& yamlPath, const MapMetadata& m) {
    YAML::Emitter out;
    out.SetDoublePrecision(12); // 0.05, not 0.050000000000000003
    out << YAML::BeginMap;
    out << YAML::Key << "image" << YAML::Value << m.image.toStdString();
    out << YAML::Key << "mode" << YAML::Value << toString(m.mode).toStdString();
    out << YAML::Key << "resolution" << YAML::Value << m.resolution;
    out << YAML::Key << "origin" << YAML::Value << YAML::Flow << YAML::BeginSeq << m.origin.x << m.origin.y
        << m.origin.theta << YAML::EndSeq;
    out << YAML::Key << "negate" << YAML::Value << (m.negate ? 1 : 0);
    out << YAML::Key << "occupied_thresh" << YAML::Value << m.occupiedThresh;
    out << YAML::Key << "free_thresh" << YAML::Value << m.freeThresh;
    out << YAML::EndMap;

    QSaveFile file(yamlPath);
    if (!file.open(QIODevice::WriteOnly))
        return Error::io(yamlPath, QStringLiteral("cannot write: %1").arg(file.errorString()));
    file.write(out.c_str());
    file.write("\n");
    if (!file.commit())
        return Error::io(yamlPath, QStringLiteral("cannot write: %1").arg(file.errorString()));
    return std::nullopt;
}

} // namespace waymark
