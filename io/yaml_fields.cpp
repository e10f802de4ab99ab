#include "yaml_fields.h"

#include <yaml-cpp/yaml.h>

#include <QSet>

#include <cmath>
#include <vector>

namespace waymark {

namespace {

// More nodes than a 1 MiB file can spell out means aliases multiply them: not walked further.
constexpr std::size_t kMaxNodesWalked = std::size_t(1) << 20;

Error yamlError(const QString& path, const YAML::Mark& mark, const QString& message) {
    return Error{
        path, mark.line >= 0 ? QStringLiteral("line %1").arg(mark.line + 1) : QString(), message, {}};
}

/// The first mapping key repeated within its mapping, walking the tree without recursion.
Status checkDuplicateKeys(const YAML::Node& root, const QString& path) {
    std::vector<YAML::Node> pending{root};
    std::size_t walked = 0;
    while (!pending.empty()) {
        const YAML::Node node = pending.back();
        pending.pop_back();
        if (++walked > kMaxNodesWalked)
            return yamlError(path, node.Mark(),
                             QStringLiteral("more than %1 YAML nodes (aliases repeated over and over?)")
                                 .arg(kMaxNodesWalked));
        if (node.IsMap()) {
            QSet<QString> keys;
            for (const auto& pair : node) {
                if (pair.first.IsScalar()) {
                    const QString key = QString::fromStdString(pair.first.Scalar());
                    if (keys.contains(key))
                        return yamlError(
                            path, pair.first.Mark(),
                            QStringLiteral("the key '%1' appears twice in one mapping").arg(key));
                    keys.insert(key);
                }
                pending.push_back(pair.second);
            }
        } else if (node.IsSequence()) {
            for (const auto& item : node)
                pending.push_back(item);
        }
    }
    return std::nullopt;
}

} // namespace

Result<YAML::Node> parseYamlDocument(const std::string& source, const QString& path) {
    // YAML 1.2 (§5.1, c-printable) allows no C0 control character but tab, LF and CR, nor DEL; and
    // yaml-cpp 0.7's LoadAll loops forever on some of them (",:e\0…", found by the camera_calibration
    // fuzz target). So they are refused before it sees them.
    int line = 1;
    for (const char c : source) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '\n')
            ++line;
        else if ((u < 0x20 && c != '\t' && c != '\r') || u == 0x7f)
            return Error{path,
                         QStringLiteral("line %1").arg(line),
                         QStringLiteral("holds the control character 0x%1: not YAML text")
                             .arg(u, 2, 16, QLatin1Char('0')),
                         {}};
    }
    std::vector<YAML::Node> documents;
    try {
        documents = YAML::LoadAll(source);
    } catch (const YAML::Exception& e) {
        return yamlError(path, e.mark,
                         QStringLiteral("not valid YAML: %1").arg(QString::fromStdString(e.msg)));
    }
    if (documents.size() > 1)
        return yamlError(path, documents[1].Mark(),
                         QStringLiteral("holds %1 YAML documents (separated by '---'); expected one")
                             .arg(documents.size()));
    if (documents.empty())
        return YAML::Node();
    if (Status s = checkDuplicateKeys(documents.front(), path))
        return *s;
    return documents.front();
}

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
