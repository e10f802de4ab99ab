#pragma once

#include <QString>

#include <optional>

namespace YAML {
class Node;
}

namespace waymark {

/// Where a YAML field is, for error messages: "field 'origin' (line 4)" (without the line when the node
/// has no mark).
QString yamlFieldLocation(const char* field, const YAML::Node& node);

/// A scalar's value as a finite number; nullopt for a missing node, a non-scalar, text or inf/nan.
std::optional<double> yamlNumber(const YAML::Node& node);

} // namespace waymark
