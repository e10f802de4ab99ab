#include "object_property.h"

#include <cmath>

namespace waymark {

namespace {

// Conversions that refuse values of the wrong type instead of silently converting them to 0 or "".
std::optional<QString> asString(const QVariant& v) {
    if (v.typeId() != QMetaType::QString)
        return std::nullopt;
    return v.toString();
}

std::optional<double> asDouble(const QVariant& v) {
    bool ok = false;
    const double d = v.toDouble(&ok);
    if (!ok || !std::isfinite(d) || v.typeId() == QMetaType::QString)
        return std::nullopt;
    return d;
}

std::optional<int> asInt(const QVariant& v) {
    bool ok = false;
    const int i = v.toInt(&ok);
    if (!ok || v.typeId() == QMetaType::QString || v.typeId() == QMetaType::Double)
        return std::nullopt;
    return i;
}

std::optional<Pose2D> asPose(const QVariant& v) {
    if (!v.canConvert<Pose2D>() || v.typeId() != qMetaTypeId<Pose2D>())
        return std::nullopt;
    const auto p = v.value<Pose2D>();
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.theta))
        return std::nullopt;
    return Pose2D{p.x, p.y, normalizeAngle(p.theta)};
}

QString* poiText(Poi& p, Property property) {
    switch (property) {
    case Property::Name:
        return &p.name;
    case Property::Department:
        return &p.department;
    case Property::Room:
        return &p.room;
    case Property::Phone:
        return &p.phone;
    case Property::Email:
        return &p.email;
    case Property::Url:
        return &p.url;
    case Property::Hours:
        return &p.hours;
    case Property::Description:
        return &p.description;
    default:
        return nullptr;
    }
}

std::optional<QVariant> readPoi(const Poi& p, Property property) {
    if (QString* text = poiText(const_cast<Poi&>(p), property))
        return QVariant(*text);
    switch (property) {
    case Property::Pose:
        return QVariant::fromValue(p.pose);
    case Property::Plate:
        return p.plate ? QVariant::fromValue(*p.plate) : QVariant();
    case Property::MapId:
        return QVariant(p.mapId);
    case Property::Category:
        return QVariant(toString(p.category));
    default:
        return std::nullopt;
    }
}

bool writePoi(Poi& p, Property property, const QVariant& value) {
    if (QString* text = poiText(p, property)) {
        const auto s = asString(value);
        if (!s)
            return false;
        *text = *s;
        return true;
    }
    switch (property) {
    case Property::Pose:
        if (const auto pose = asPose(value)) {
            p.pose = *pose;
            return true;
        }
        return false;
    case Property::Plate:
        if (!value.isValid()) {
            p.plate.reset();
            return true;
        }
        if (value.typeId() == qMetaTypeId<PlatePose>()) {
            const auto plate = value.value<PlatePose>();
            if (std::isfinite(plate.x) && std::isfinite(plate.y) && std::isfinite(plate.z) &&
                std::isfinite(plate.theta)) {
                p.plate = PlatePose{plate.x, plate.y, plate.z, normalizeAngle(plate.theta)};
                return true;
            }
        }
        return false;
    case Property::MapId:
        if (const auto s = asString(value)) {
            p.mapId = *s;
            return true;
        }
        return false;
    case Property::Category:
        if (const auto s = asString(value))
            if (const auto c = poiCategoryFromString(*s)) {
                p.category = *c;
                return true;
            }
        return false;
    default:
        return false;
    }
}

std::optional<QVariant> readFloor(const Floor& f, Property property) {
    switch (property) {
    case Property::Name:
        return QVariant(f.name);
    case Property::Order:
        return QVariant(f.order);
    case Property::ElevationM:
        return QVariant(f.elevationM);
    case Property::MeanPressureHpa:
        return f.meanPressureHpa ? QVariant(*f.meanPressureHpa) : QVariant();
    default:
        return std::nullopt;
    }
}

bool writeFloor(Floor& f, Property property, const QVariant& value) {
    switch (property) {
    case Property::Name:
        if (const auto s = asString(value)) {
            f.name = *s;
            return true;
        }
        return false;
    case Property::Order:
        if (const auto i = asInt(value)) {
            f.order = *i;
            return true;
        }
        return false;
    case Property::ElevationM:
        if (const auto d = asDouble(value)) {
            f.elevationM = *d;
            return true;
        }
        return false;
    case Property::MeanPressureHpa:
        if (value.isNull()) {
            f.meanPressureHpa.reset();
            return true;
        }
        if (const auto d = asDouble(value); d && *d > 0) {
            f.meanPressureHpa = *d;
            return true;
        }
        return false;
    default:
        return false;
    }
}

std::optional<QVariant> readMap(const LocalMap& m, Property property) {
    switch (property) {
    case Property::Name:
        return QVariant(m.name);
    case Property::FloorId:
        return QVariant(m.floorId);
    case Property::SourcePath:
        return QVariant(m.sourcePath);
    case Property::FloorPlacement:
        return m.floorPlacement ? QVariant::fromValue(*m.floorPlacement) : QVariant();
    case Property::Schedule:
        return QVariant(m.scheduleId);
    default:
        return std::nullopt;
    }
}

bool writeMap(LocalMap& m, Property property, const QVariant& value) {
    switch (property) {
    case Property::Name:
    case Property::FloorId:
    case Property::SourcePath:
        if (const auto s = asString(value)) {
            (property == Property::Name      ? m.name
             : property == Property::FloorId ? m.floorId
                                             : m.sourcePath) = *s;
            return true;
        }
        return false;
    case Property::FloorPlacement:
        if (value.isNull()) {
            m.floorPlacement.reset();
            return true;
        }
        if (const auto pose = asPose(value)) {
            m.floorPlacement = *pose;
            return true;
        }
        return false;
    default:
        return false;
    }
}

std::optional<QVariant> readSwitchingNode(const SwitchingNode& s, Property property) {
    switch (property) {
    case Property::Name:
        return QVariant(s.name);
    case Property::TagId:
        return QVariant(s.tagId);
    default:
        return std::nullopt;
    }
}

bool writeSwitchingNode(SwitchingNode& s, Property property, const QVariant& value) {
    switch (property) {
    case Property::Name:
        if (const auto text = asString(value)) {
            s.name = *text;
            return true;
        }
        return false;
    case Property::TagId:
        if (const auto i = asInt(value); i && *i >= 0) {
            s.tagId = *i;
            return true;
        }
        return false;
    default:
        return false;
    }
}

std::optional<QVariant> readConnector(const Connector& c, Property property) {
    switch (property) {
    case Property::Name:
        return QVariant(c.name);
    case Property::ConnectorKind:
        return QVariant(toString(c.kind));
    case Property::NodeIds:
        return QVariant(c.nodeIds);
    case Property::TravelTimeS:
        return QVariant(c.travelTimeS);
    case Property::Schedule:
        return QVariant(c.scheduleId);
    default:
        return std::nullopt;
    }
}

bool writeConnector(Connector& c, Property property, const QVariant& value) {
    switch (property) {
    case Property::Name:
        if (const auto s = asString(value)) {
            c.name = *s;
            return true;
        }
        return false;
    case Property::ConnectorKind:
        if (const auto s = asString(value))
            if (const auto k = connectorKindFromString(*s)) {
                c.kind = *k;
                return true;
            }
        return false;
    case Property::NodeIds:
        if (value.typeId() != QMetaType::QStringList)
            return false;
        c.nodeIds = value.toStringList();
        return true;
    case Property::TravelTimeS:
        if (const auto d = asDouble(value); d && *d >= 0) {
            c.travelTimeS = *d;
            return true;
        }
        return false;
    default:
        return false;
    }
}

} // namespace

QString toString(Property property) {
    switch (property) {
    case Property::Name:
        return QStringLiteral("name");
    case Property::Pose:
        return QStringLiteral("pose");
    case Property::MapId:
        return QStringLiteral("map");
    case Property::Category:
        return QStringLiteral("category");
    case Property::Department:
        return QStringLiteral("department");
    case Property::Room:
        return QStringLiteral("room");
    case Property::Phone:
        return QStringLiteral("phone");
    case Property::Email:
        return QStringLiteral("email");
    case Property::Url:
        return QStringLiteral("url");
    case Property::Hours:
        return QStringLiteral("hours");
    case Property::Description:
        return QStringLiteral("description");
    case Property::FloorId:
        return QStringLiteral("floor");
    case Property::SourcePath:
        return QStringLiteral("file");
    case Property::FloorPlacement:
        return QStringLiteral("placement");
    case Property::Order:
        return QStringLiteral("order");
    case Property::ElevationM:
        return QStringLiteral("elevation_m");
    case Property::MeanPressureHpa:
        return QStringLiteral("mean_pressure_hpa");
    case Property::TagId:
        return QStringLiteral("tag");
    case Property::ConnectorKind:
        return QStringLiteral("kind");
    case Property::NodeIds:
        return QStringLiteral("nodes");
    case Property::TravelTimeS:
        return QStringLiteral("travel_time_s");
    case Property::Schedule:
        return QStringLiteral("schedule");
    case Property::Plate:
        return QStringLiteral("plate");
    }
    return {};
}

QString displayName(Property property) {
    switch (property) {
    case Property::Name:
        return QStringLiteral("Name");
    case Property::Pose:
        return QStringLiteral("Pose (m, m, °)");
    case Property::MapId:
        return QStringLiteral("Map");
    case Property::Category:
        return QStringLiteral("Category");
    case Property::Department:
        return QStringLiteral("Department");
    case Property::Room:
        return QStringLiteral("Room");
    case Property::Phone:
        return QStringLiteral("Phone");
    case Property::Email:
        return QStringLiteral("E-mail");
    case Property::Url:
        return QStringLiteral("URL");
    case Property::Hours:
        return QStringLiteral("Opening hours");
    case Property::Description:
        return QStringLiteral("Description");
    case Property::FloorId:
        return QStringLiteral("Floor");
    case Property::SourcePath:
        return QStringLiteral("Map file");
    case Property::FloorPlacement:
        return QStringLiteral("Placement on floor (m, m, °)");
    case Property::Order:
        return QStringLiteral("Order");
    case Property::ElevationM:
        return QStringLiteral("Elevation (m)");
    case Property::MeanPressureHpa:
        return QStringLiteral("Mean pressure (hPa)");
    case Property::TagId:
        return QStringLiteral("Tag id");
    case Property::ConnectorKind:
        return QStringLiteral("Kind");
    case Property::NodeIds:
        return QStringLiteral("Switching nodes");
    case Property::TravelTimeS:
        return QStringLiteral("Travel time (s)");
    case Property::Schedule:
        return QStringLiteral("Cost schedule");
    case Property::Plate:
        return QStringLiteral("Doorplate (measured)");
    }
    return {};
}

std::vector<Property> propertiesOf(ObjectKind kind) {
    switch (kind) {
    case ObjectKind::Floor:
        return {Property::Name, Property::Order, Property::ElevationM, Property::MeanPressureHpa};
    case ObjectKind::Map:
        return {Property::Name, Property::FloorId, Property::SourcePath, Property::FloorPlacement,
                Property::Schedule};
    case ObjectKind::Poi:
        return {Property::Name,       Property::Category, Property::Pose,       Property::MapId,
                Property::Department, Property::Room,     Property::Phone,      Property::Email,
                Property::Url,        Property::Hours,    Property::Description};
    case ObjectKind::SwitchingNode:
        return {Property::Name, Property::TagId};
    case ObjectKind::Connector:
        return {Property::Name, Property::ConnectorKind, Property::NodeIds, Property::TravelTimeS,
                Property::Schedule};
    }
    return {};
}

std::optional<QVariant> readProperty(const Project& project, ObjectKind kind, const QString& id,
                                     Property property) {
    switch (kind) {
    case ObjectKind::Floor:
        if (const Floor* f = project.find<Floor>(id))
            return readFloor(*f, property);
        break;
    case ObjectKind::Map:
        if (const LocalMap* m = project.find<LocalMap>(id))
            return readMap(*m, property);
        break;
    case ObjectKind::Poi:
        if (const Poi* p = project.find<Poi>(id))
            return readPoi(*p, property);
        break;
    case ObjectKind::SwitchingNode:
        if (const SwitchingNode* s = project.find<SwitchingNode>(id))
            return readSwitchingNode(*s, property);
        break;
    case ObjectKind::Connector:
        if (const Connector* c = project.find<Connector>(id))
            return readConnector(*c, property);
        break;
    }
    return std::nullopt;
}

bool writeProperty(Project& project, ObjectKind kind, const QString& id, Property property,
                   const QVariant& value) {
    if (property == Property::Schedule) {
        // A reference: only to a schedule the project has (or none).
        const auto scheduleId = asString(value);
        if (!scheduleId || (!scheduleId->isEmpty() && !project.schedule(*scheduleId)))
            return false;
        if (kind == ObjectKind::Map)
            if (LocalMap* m = project.find<LocalMap>(id)) {
                m->scheduleId = *scheduleId;
                return true;
            }
        if (kind == ObjectKind::Connector)
            if (Connector* c = project.find<Connector>(id)) {
                c->scheduleId = *scheduleId;
                return true;
            }
        return false;
    }
    switch (kind) {
    case ObjectKind::Floor:
        if (Floor* f = project.find<Floor>(id))
            return writeFloor(*f, property, value);
        break;
    case ObjectKind::Map:
        if (LocalMap* m = project.find<LocalMap>(id))
            return writeMap(*m, property, value);
        break;
    case ObjectKind::Poi:
        if (Poi* p = project.find<Poi>(id))
            return writePoi(*p, property, value);
        break;
    case ObjectKind::SwitchingNode:
        if (SwitchingNode* s = project.find<SwitchingNode>(id))
            return writeSwitchingNode(*s, property, value);
        break;
    case ObjectKind::Connector:
        if (Connector* c = project.find<Connector>(id))
            return writeConnector(*c, property, value);
        break;
    }
    return false;
}

} // namespace waymark
