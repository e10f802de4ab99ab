#pragma once

#include "object_property.h"
#include "project.h"

#include <QMetaType>
#include <QString>

#include <optional>

namespace waymark {

/// What one primitive edit of a Document did. Views update exactly the items a change names.
struct Change {
    enum class Type {
        Added,
        Removed,
        Modified,                 ///< `property` changed
        PlacementChanged,         ///< a switching node's placement on `mapId` was added, moved or removed
        PressureReferenceChanged, ///< the project's pressure reference was set or cleared (kind Floor, no id)
        ScheduleChanged,          ///< edge-cost schedule `id` was added, edited or removed (kind Connector)
    };
    Type type = Type::Modified;
    ObjectKind kind = ObjectKind::Poi;
    QString id;
    std::optional<Property> property; ///< for Modified
    QString mapId;                    ///< for PlacementChanged
};

} // namespace waymark

Q_DECLARE_METATYPE(waymark::Change)
