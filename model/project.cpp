#include "project.h"

namespace waymark {

QString toString(ObjectKind kind) {
    switch (kind) {
    case ObjectKind::Floor:
        return QStringLiteral("floor");
    case ObjectKind::Map:
        return QStringLiteral("map");
    case ObjectKind::Poi:
        return QStringLiteral("POI");
    case ObjectKind::SwitchingNode:
        return QStringLiteral("switching node");
    case ObjectKind::Connector:
        return QStringLiteral("connector");
    }
    return {};
}

bool Project::contains(ObjectKind kind, const QString& id) const {
    switch (kind) {
    case ObjectKind::Floor:
        return indexOf<Floor>(id) >= 0;
    case ObjectKind::Map:
        return indexOf<LocalMap>(id) >= 0;
    case ObjectKind::Poi:
        return indexOf<Poi>(id) >= 0;
    case ObjectKind::SwitchingNode:
        return indexOf<SwitchingNode>(id) >= 0;
    case ObjectKind::Connector:
        return indexOf<Connector>(id) >= 0;
    }
    return false;
}

bool Project::idInUse(const QString& id) const {
    for (ObjectKind k : {ObjectKind::Floor, ObjectKind::Map, ObjectKind::Poi, ObjectKind::SwitchingNode,
                         ObjectKind::Connector})
        if (contains(k, id))
            return true;
    return false;
}

QString Project::uniqueId(const QString& prefix) const {
    for (int n = 1;; ++n) {
        QString candidate = prefix + QLatin1Char('-') + QString::number(n);
        if (!idInUse(candidate))
            return candidate;
    }
}

const Poi* Project::poiByName(const QString& poiName) const {
    for (const Poi& p : pois)
        if (p.name == poiName)
            return &p;
    return nullptr;
}

const EdgeCostSchedule* Project::schedule(const QString& id) const {
    for (const EdgeCostSchedule& s : schedules)
        if (s.id == id)
            return &s;
    return nullptr;
}

std::vector<const Poi*> Project::poisOnMap(const QString& mapId) const {
    std::vector<const Poi*> out;
    for (const Poi& p : pois)
        if (p.mapId == mapId)
            out.push_back(&p);
    return out;
}

std::vector<const SwitchingNode*> Project::switchingNodesOnMap(const QString& mapId) const {
    std::vector<const SwitchingNode*> out;
    for (const SwitchingNode& s : switchingNodes)
        if (s.placements.contains(mapId))
            out.push_back(&s);
    return out;
}

std::vector<const LocalMap*> Project::mapsOnFloor(const QString& floorId) const {
    std::vector<const LocalMap*> out;
    for (const LocalMap& m : maps)
        if (m.floorId == floorId)
            out.push_back(&m);
    return out;
}

std::vector<const Floor*> Project::floorsByOrder() const {
    std::vector<const Floor*> out;
    for (const Floor& f : floors)
        out.push_back(&f);
    std::stable_sort(out.begin(), out.end(),
                     [](const Floor* a, const Floor* b) { return a->order < b->order; });
    return out;
}

} // namespace waymark
