#include "yaml_fields.h"

#include <yaml-cpp/yaml.h>

#include <cmath>

namespace waymark {

QString yamlFieldLocation(const char* field, const YAML::Node& node) {
    QString location = QStringLiteral("field '%1'").arg(QLatin1String(field));
    const YAML::Mark mark = node.Mark();
    if (mark.line >= 0)
        location += QStringLiteral(" (line %1)").arg(mark.line + 1);
    return location;
}

std::optional<double> yamlNumber(const YAML::Node& node) {
    if (!node || !node.IsScalar())
        return std::nullopt;
    try {
        const double d = node.as<double>();
        return std::isfinite(d) ? std::optional<double>(d) : std::nullopt;
    } catch (const YAML::Exception&) {
        return std::nullopt;
    }
}

} // namespace waymark
