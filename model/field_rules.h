#pragma once

#include "object_property.h"
#include "project.h"

#include <QString>
#include <QVariant>

#include <optional>

namespace waymark {

/// Why a value typed into an editor field cannot be right, or nullopt when it can. Stricter than
/// writeProperty (which takes anything of the right type, so that files load as they are): what the
/// editor refuses at the field before it becomes an edit — an empty or taken POI name, an e-mail address
/// or a phone number that would be printed on a doorplate and cannot be dialled or written to, a pose
/// outside its map.
std::optional<QString> fieldProblem(const Project& project, ObjectKind kind, const QString& id,
                                    Property property, const QVariant& value);

/// The same for the pose of a switching node's placement on a map.
std::optional<QString> placementProblem(const Project& project, const QString& mapId, const Pose2D& pose);

/// An e-mail address as the WHATWG HTML standard defines a "valid e-mail address" (what browsers accept
/// in `<input type=email>`).
bool isValidEmail(const QString& text);
/// A telephone number in the ITU-T E.123 notation people write: an optional leading +, digits (at least
/// three), spaces, hyphens, dots, slashes and parentheses as separators, an optional extension
/// ("ext. 12", "x12").
bool isValidPhone(const QString& text);

} // namespace waymark
