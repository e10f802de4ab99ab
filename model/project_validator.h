#pragma once

#include "project.h"

#include <QString>

#include <vector>

namespace waymark {

struct Problem {
    enum class Severity { Error, Warning };
    Severity severity = Severity::Error;
    ObjectKind kind = ObjectKind::Poi;
    QString id; ///< the object the problem is about
    QString message;

    friend bool operator==(const Problem&, const Problem&) = default;

    /// "error: POI “Lab” (poi-3): outside map “icu”".
    QString toString(const Project& project) const;
};

/// Problems that make a project inconsistent: empty, malformed or duplicate ids and references to
/// objects that do not exist. A project with any of these is not opened.
std::vector<Problem> checkIntegrity(const Project& project);

/// Everything checkIntegrity() finds, plus: POI names unique and non-empty, every annotation inside its
/// map (warning when on an occupied or unknown cell), every switching node placed on at least one map,
/// tag ids unique, connectors joining at least two nodes on different floors, maps assigned to floors.
/// Maps whose grid is not loaded are skipped for the in-map checks (the loader reports why).
std::vector<Problem> validateProject(const Project& project);

bool hasErrors(const std::vector<Problem>& problems);

/// Ids are used as file names on export and as VDA 5050 map ids: letters, digits, '_', '-', '.',
/// starting with a letter or digit.
bool isValidId(const QString& id);

} // namespace waymark
