#pragma once

#include "model/result.h"

#include <QString>

#include <optional>
#include <string>

namespace YAML {
class Node;
}

namespace waymark {

/// Where a YAML field is, for error messages: "field 'origin' (line 4)" (without the line when the node
/// has no mark).
QString yamlFieldLocation(const char* field, const YAML::Node& node);

/// The one YAML document of `source` (a file's text, `path` names it in errors): refused when it is not
/// valid YAML, holds several documents ("---"), or any mapping in it repeats a key (YAML 1.2 forbids
/// it; yaml-cpp keeps both and answers lookups with the first, so a second value would pass unseen).
Result<YAML::Node> parseYamlDocument(const std::string& source, const QString& path);

/// A scalar's value as a finite number; nullopt for a missing node, a non-scalar, text or inf/nan.
std::optional<double> yamlNumber(const YAML::Node& node);

} // namespace waymark
