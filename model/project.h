#pragma once

#include "connector.h"
#include "doorplate_template.h"
#include "edge_cost_schedule.h"
#include "floor.h"
#include "local_map.h"
#include "poi.h"
#include "pressure_reference.h"
#include "switching_node.h"

#include <QString>

#include <algorithm>
#include <optional>
#include <vector>

namespace waymark {

enum class ObjectKind { Floor, Map, Poi, SwitchingNode, Connector };

QString toString(ObjectKind kind);

template <class T> struct ObjectTraits;
template <> struct ObjectTraits<Floor> { static constexpr ObjectKind kind = ObjectKind::Floor; };
template <> struct ObjectTraits<LocalMap> { static constexpr ObjectKind kind = ObjectKind::Map; };
template <> struct ObjectTraits<Poi> { static constexpr ObjectKind kind = ObjectKind::Poi; };
template <> struct ObjectTraits<SwitchingNode> {
    static constexpr ObjectKind kind = ObjectKind::SwitchingNode;
};
template <> struct ObjectTraits<Connector> { static constexpr ObjectKind kind = ObjectKind::Connector; };

/// Everything a Waymark project holds. Objects refer to each other by stable id, never by index.
/// Ids are unique across all kinds (POIs and switching nodes share the topology's node namespace).
class Project {
public:
    QString name;
    std::vector<Floor> floors;
    std::vector<LocalMap> maps;
    std::vector<Poi> pois;
    std::vector<SwitchingNode> switchingNodes;
    std::vector<Connector> connectors;
    std::vector<DoorplateTemplate> doorplateTemplates; ///< by id; empty: the built-in defaults apply
    /// The stationary barometer the floors' mean pressures refer to, when one was used.
    std::optional<PressureReference> pressureReference;
    std::vector<EdgeCostSchedule> schedules; ///< referred to by maps and connectors

    template <class T> std::vector<T>& objects();
    template <class T> const std::vector<T>& objects() const {
        return const_cast<Project*>(this)->objects<T>();
    }

    template <class T> int indexOf(const QString& id) const {
        const auto& list = objects<T>();
        const auto it = std::find_if(list.begin(), list.end(), [&](const T& o) { return o.id == id; });
        return it == list.end() ? -1 : int(it - list.begin());
    }
    template <class T> const T* find(const QString& id) const {
        const int i = indexOf<T>(id);
        return i < 0 ? nullptr : &objects<T>()[std::size_t(i)];
    }
    template <class T> T* find(const QString& id) {
        const int i = indexOf<T>(id);
        return i < 0 ? nullptr : &objects<T>()[std::size_t(i)];
    }

    bool contains(ObjectKind kind, const QString& id) const;
    /// True when any object of any kind has this id.
    bool idInUse(const QString& id) const;
    /// "prefix-N" with the smallest N >= 1 not in use.
    QString uniqueId(const QString& prefix) const;

    const Poi* poiByName(const QString& name) const;
    const EdgeCostSchedule* schedule(const QString& id) const;
    std::vector<const Poi*> poisOnMap(const QString& mapId) const;
    std::vector<const SwitchingNode*> switchingNodesOnMap(const QString& mapId) const;
    std::vector<const LocalMap*> mapsOnFloor(const QString& floorId) const;
    /// Floors sorted by order, lowest first.
    std::vector<const Floor*> floorsByOrder() const;
};

template <> inline std::vector<Floor>& Project::objects<Floor>() {
    return floors;
}
template <> inline std::vector<LocalMap>& Project::objects<LocalMap>() {
    return maps;
}
template <> inline std::vector<Poi>& Project::objects<Poi>() {
    return pois;
}
template <> inline std::vector<SwitchingNode>& Project::objects<SwitchingNode>() {
    return switchingNodes;
}
template <> inline std::vector<Connector>& Project::objects<Connector>() {
    return connectors;
}

} // namespace waymark
