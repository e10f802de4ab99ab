#pragma once

#include "edge_cost_schedule.h"
#include "result.h"
#include "topology.h"

#include <vector>

namespace waymark {

/// A node a route passes: the start POI, the switching nodes where it changes maps (or takes a
/// connector), the goal POI.
struct RouteNode {
    QString id;
    QString name;
    TopologyNode::Kind kind = TopologyNode::Kind::Poi;
    QString mapId;    ///< the map the route reaches it on
    Point2D position; ///< in that map's frame
};

/// One stretch of a route: a drive across one local map, or a ride on a connector.
struct RouteLeg {
    enum class Kind { Local, Connector };
    Kind kind = Kind::Local;
    QString mapId;       ///< Local: the map driven on
    QString connectorId; ///< Connector: the elevator, stairs or ramp
    QString fromId;      ///< POI or switching node ids
    QString toId;
    double lengthM = 0.0;      ///< Local: length of the grid path; Connector: 0 (no path on a map)
    double departS = 0.0;      ///< seconds after the route's departure the leg starts
    double durationS = 0.0;    ///< expected time, with the schedules in force on the way
    std::vector<Point2D> path; ///< Local: the path in the map's frame, metres
};

struct Route {
    WeekTime departure = 0.0;
    std::vector<RouteNode> nodes;
    std::vector<RouteLeg> legs;
    double lengthM = 0.0;   ///< all local legs
    double durationS = 0.0; ///< expected, from departure to arrival
};

struct RouterOptions {
    double speedMps = 1.0; ///< a local edge of L metres takes L / speed seconds at multiplier 1
};

/// Time-dependent A* over a Topology. The cost of a route is its expected travel time in seconds: local
/// edges take length / speed, connectors their travel time, each times its schedule's multiplier from
/// the moment the edge is entered (ScheduleProfile::travelTime). The heuristic is the straight-line
/// distance to the goal at the fastest rate any schedule allows — on the goal's own map, or on the goal's
/// floor when both maps have floor placements — and 0 otherwise. Nodes may be reopened, so a slightly
/// inconsistent heuristic (placements of one tag on two maps a few millimetres apart after alignment)
/// costs re-expansions, not optimality. POIs other than the start are never passed through: grid path
/// lengths obey the triangle inequality, so a detour via a POI is never shorter.
///
/// The router refers to the topology it was built from, which must outlive it. Not thread-safe (it
/// keeps its search arrays between queries).
class Router {
public:
    Router(const Topology& topology, const std::vector<EdgeCostSchedule>& schedules,
           RouterOptions options = {});

    /// The fastest route between two POIs leaving at `departure`, or why there is none.
    Result<Route> route(const QString& fromPoiId, const QString& toPoiId, WeekTime departure) const;
    /// The same between two nodes (indices into the topology's nodes), for a robot that stands at a
    /// switching node. A POI other than the two ends is never passed through.
    Result<Route> route(int startNode, int goalNode, WeekTime departure) const;

    /// Nodes taken from the open list by the last query.
    std::size_t lastExpansions() const { return m_expansions; }

private:
    struct Arc {
        int to;
        int edge;
        int profile;     ///< index into m_profiles, -1 when the edge has no schedule
        bool toPoi;      ///< only the goal is entered among POIs
        double nominalS; ///< at multiplier 1
    };
    // What the search reads of each node, packed (the topology's nodes carry names and ids).
    struct NodeInfo {
        int map;
        int floor; ///< index among the floor ids, -1 when the map has none
        bool poi;
        bool placed; ///< floorPosition is known
        Point2D position;
        Point2D floorPosition;
    };

    double heuristic(int node, int goal) const;
    QString explainNoRoute(int start, int goal) const;
    std::vector<char> reachableFrom(int node) const;
    Route makeRoute(int start, int goal, WeekTime departure) const;

    const Topology& m_topology;
    RouterOptions m_options;
    std::vector<ScheduleProfile> m_profiles;
    double m_fastestRate = 1.0; ///< seconds per metre at the smallest multiplier
    std::vector<int> m_firstArc;
    std::vector<Arc> m_arcs;
    std::vector<NodeInfo> m_nodes;

    // Search state, reused between queries; valid where m_stamp equals m_query.
    mutable std::vector<double> m_arrival;
    mutable std::vector<int> m_parentArc;
    mutable std::vector<unsigned> m_stamp;
    mutable unsigned m_query = 0;
    mutable std::size_t m_expansions = 0;
};

} // namespace waymark
