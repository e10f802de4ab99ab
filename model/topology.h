#pragma once

#include "geometry.h"
#include "project_validator.h"

#include <QHash>
#include <QString>

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

namespace waymark {

/// A node of the global topology: a POI, or the placement of a switching node on one local map (a
/// switching node placed on three maps is three nodes, joined by symbolic links).
struct TopologyNode {
    enum class Kind : std::uint8_t { Poi, SwitchingNode };
    Kind kind = Kind::Poi;
    QString id; ///< the POI's or the switching node's id
    QString name;
    int map = -1;     ///< index into Topology::maps
    Point2D position; ///< in the map's frame, metres
    /// In the floor's frame, when the map has a floor placement (for the routing heuristic).
    std::optional<Point2D> floorPosition;

    friend bool operator==(const TopologyNode&, const TopologyNode&) = default;
};

/// A local map as the topology sees it.
struct TopologyMap {
    QString id;
    QString name;
    QString floorId;
    QString scheduleId; ///< applies to every local edge of the map; empty = none
    bool hasGrid = false;
    std::vector<int> nodes; ///< its nodes, POIs first, each group in project order

    friend bool operator==(const TopologyMap&, const TopologyMap&) = default;
};

/// An undirected edge of the topology.
struct TopologyEdge {
    enum class Kind : std::uint8_t {
        Local,     ///< two nodes of one map, joined by a grid path
        Link,      ///< two placements of one switching node (the same spot): cost 0
        Connector, ///< two switching nodes of an elevator, stairs or ramp
    };
    Kind kind = Kind::Local;
    int a = -1; ///< node indices
    int b = -1;
    int map = -1;         ///< Local: index into Topology::maps
    int connector = -1;   ///< Connector: index into Topology::connectors
    double lengthM = 0.0; ///< Local: length of the grid path
    /// Local: the path in the map's frame, from node a's position to node b's.
    std::shared_ptr<const std::vector<Point2D>> path;

    friend bool operator==(const TopologyEdge& x, const TopologyEdge& y);
};

/// An elevator, stairs or ramp as the topology sees it.
struct TopologyConnector {
    QString id;
    QString name;
    QString scheduleId; ///< empty = none
    double travelTimeS = 0.0;

    friend bool operator==(const TopologyConnector&, const TopologyConnector&) = default;
};

/// The global topology (DESIGN.md §1): POIs and switching node placements; every pair of nodes on a map
/// joined by the length of the grid path between them (when one exists); symbolic links between the
/// placements of one switching node; connectors between floors. Built by TopologyBuilder, kept current
/// by LiveTopology, searched by Router.
struct Topology {
    std::vector<TopologyNode> nodes;
    std::vector<TopologyMap> maps;
    std::vector<TopologyEdge> edges;
    std::vector<TopologyConnector> connectors;
    /// Pairs without a grid path, nodes a robot cannot stand on, maps no switching node joins.
    std::vector<Problem> problems;

    /// Rebuilds the look-up tables after nodes or maps changed.
    void reindex();
    int findMap(const QString& mapId) const { return m_mapIndex.value(mapId, -1); }
    /// The node of a POI, or of a switching node's placement on `mapId`; -1 when there is none.
    int findNode(const QString& objectId, const QString& mapId) const;
    /// Every node of a POI (one) or switching node (one per placement).
    std::vector<int> nodesOf(const QString& objectId) const { return m_byObject.value(objectId); }
    /// The edges touching each node (indices into `edges`), built by reindex().
    const std::vector<std::vector<int>>& incidentEdges() const { return m_incident; }

    std::size_t countEdges(TopologyEdge::Kind kind) const;

    friend bool operator==(const Topology& x, const Topology& y) {
        return x.nodes == y.nodes && x.maps == y.maps && x.edges == y.edges && x.connectors == y.connectors &&
               x.problems == y.problems;
    }

private:
    QHash<QString, int> m_mapIndex;
    QHash<QString, std::vector<int>> m_byObject;
    std::vector<std::vector<int>> m_incident;
};

/// "POI “Kitchen”" / "switching node “Offices / AMA”".
QString describeNode(const TopologyNode& node);

} // namespace waymark
