#pragma once

#include "project.h"

#include <QVariant>

#include <optional>
#include <vector>

namespace waymark {

/// The editable fields of project objects, addressed uniformly so that one undo command and one
/// properties editor serve them all.
///
/// Value types in the QVariant: strings for text and for enumerations (category, connector kind, as
/// their identifiers), int for Order and TagId, double for ElevationM and TravelTimeS, Pose2D for Pose,
/// QStringList for NodeIds, the schedule's id (or "") for Schedule; MeanPressureHpa and FloorPlacement hold a
/// double / Pose2D or a null QVariant when unset.
enum class Property {
    Name,
    Pose,
    MapId,
    Category,
    Department,
    Room,
    Phone,
    Email,
    Url,
    Hours,
    Description,
    FloorId,
    SourcePath,
    FloorPlacement,
    Order,
    ElevationM,
    MeanPressureHpa,
    TagId,
    ConnectorKind,
    NodeIds,
    TravelTimeS,
    Schedule, ///< a map's or connector's edge-cost schedule id; "" = none
    Plate,    ///< a POI's measured doorplate pose (PlatePose); an invalid QVariant = none
};

QString toString(Property property);
/// A label for editors ("Floor", "Tag id", ...).
QString displayName(Property property);

/// The properties objects of `kind` have, in display order.
std::vector<Property> propertiesOf(ObjectKind kind);

/// The value, or nullopt when the object does not exist or has no such property.
std::optional<QVariant> readProperty(const Project& project, ObjectKind kind, const QString& id,
                                     Property property);

/// Writes a value. Returns false (and changes nothing) when the object does not exist, has no such
/// property, or the value has the wrong type or is out of range (a negative tag id, an unknown category,
/// a schedule the project does not have).
bool writeProperty(Project& project, ObjectKind kind, const QString& id, Property property,
                   const QVariant& value);

} // namespace waymark
