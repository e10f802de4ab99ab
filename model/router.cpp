#include "router.h"

#include <QHash>
#include <QSet>
#include <QStringList>

#include <algorithm>
#include <limits>
#include <queue>

namespace waymark {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

QString quotedMaps(const Topology& t, const std::vector<int>& maps) {
    QStringList names;
    for (const int m : maps)
        names << QStringLiteral("“%1”").arg(t.maps[std::size_t(m)].id);
    return names.join(QStringLiteral(", "));
}

} // namespace

Router::Router(const Topology& topology, const std::vector<EdgeCostSchedule>& schedules,
               RouterOptions options)
    : m_topology(topology)
    , m_options(options) {
    if (!(m_options.speedMps > 0))
        m_options.speedMps = 1.0;
    QHash<QString, int> profileOf;
    double minMultiplier = 1.0;
    for (const EdgeCostSchedule& s : schedules) {
        profileOf.insert(s.id, int(m_profiles.size()));
        m_profiles.emplace_back(s);
        minMultiplier = std::min(minMultiplier, m_profiles.back().minMultiplier());
    }
    m_fastestRate = minMultiplier / m_options.speedMps;

    std::vector<int> mapProfile;
    for (const TopologyMap& m : topology.maps)
        mapProfile.push_back(profileOf.value(m.scheduleId, -1));

    // Both directions of every edge, grouped by source node (compressed rows).
    const std::size_t n = topology.nodes.size();
    std::vector<int> degree(n + 1, 0);
    for (const TopologyEdge& e : topology.edges) {
        ++degree[std::size_t(e.a)];
        ++degree[std::size_t(e.b)];
    }
    m_firstArc.assign(n + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
        m_firstArc[i + 1] = m_firstArc[i] + degree[i];
    m_arcs.resize(std::size_t(m_firstArc[n]));
    QHash<QString, int> floorIndex;
    m_nodes.reserve(n);
    for (const TopologyNode& node : topology.nodes) {
        const QString& floorId = topology.maps[std::size_t(node.map)].floorId;
        int floor = -1;
        if (!floorId.isEmpty()) {
            floor = floorIndex.value(floorId, int(floorIndex.size()));
            floorIndex.insert(floorId, floor);
        }
        m_nodes.push_back({node.map, floor, node.kind == TopologyNode::Kind::Poi,
                           node.floorPosition.has_value(), node.position,
                           node.floorPosition.value_or(Point2D{})});
    }
    std::vector<int> fill(m_firstArc.begin(), m_firstArc.end() - 1);
    for (int e = 0; e < int(topology.edges.size()); ++e) {
        const TopologyEdge& edge = topology.edges[std::size_t(e)];
        int profile = -1;
        double nominal = 0.0;
        switch (edge.kind) {
        case TopologyEdge::Kind::Local:
            profile = mapProfile[std::size_t(edge.map)];
            nominal = edge.lengthM / m_options.speedMps;
            break;
        case TopologyEdge::Kind::Connector:
            profile = profileOf.value(topology.connectors[std::size_t(edge.connector)].scheduleId, -1);
            nominal = topology.connectors[std::size_t(edge.connector)].travelTimeS;
            break;
        case TopologyEdge::Kind::Link:
            break;
        }
        m_arcs[std::size_t(fill[std::size_t(edge.a)]++)] = {edge.b, e, profile,
                                                            m_nodes[std::size_t(edge.b)].poi, nominal};
        m_arcs[std::size_t(fill[std::size_t(edge.b)]++)] = {edge.a, e, profile,
                                                            m_nodes[std::size_t(edge.a)].poi, nominal};
    }
    m_arrival.assign(n, kInfinity);
    m_parentArc.assign(n, -1);
    m_stamp.assign(n, 0);
}

double Router::heuristic(int node, int goal) const {
    const NodeInfo& a = m_nodes[std::size_t(node)];
    const NodeInfo& g = m_nodes[std::size_t(goal)];
    double d = 0.0;
    if (a.map == g.map)
        d = distance(a.position, g.position);
    else if (a.placed && g.placed && a.floor >= 0 && a.floor == g.floor)
        d = distance(a.floorPosition, g.floorPosition);
    return d * m_fastestRate;
}

Result<Route> Router::route(const QString& fromPoiId, const QString& toPoiId, WeekTime departure) const {
    const int start = m_topology.findNode(fromPoiId, {});
    const int goal = m_topology.findNode(toPoiId, {});
    for (const auto& [node, id] : {std::pair{start, fromPoiId}, std::pair{goal, toPoiId}})
        if (node < 0 || m_topology.nodes[std::size_t(node)].kind != TopologyNode::Kind::Poi)
            return Error{{}, {}, QStringLiteral("there is no POI “%1” in the topology").arg(id), {}};
    return route(start, goal, departure);
}

Result<Route> Router::route(int start, int goal, WeekTime departure) const {
    const int n = int(m_topology.nodes.size());
    if (start < 0 || goal < 0 || start >= n || goal >= n)
        return Error{{}, {}, QStringLiteral("no such node in the topology"), {}};
    departure = wrapWeekTime(departure);

    ++m_query;
    if (m_query == 0) { // the stamp wrapped around: forget everything
        std::fill(m_stamp.begin(), m_stamp.end(), 0u);
        m_query = 1;
    }
    const auto arrival = [&](int v) {
        return m_stamp[std::size_t(v)] == m_query ? m_arrival[std::size_t(v)] : kInfinity;
    };
    const auto settle = [&](int v, double t, int arc) {
        m_stamp[std::size_t(v)] = m_query;
        m_arrival[std::size_t(v)] = t;
        m_parentArc[std::size_t(v)] = arc;
    };

    struct Entry {
        double f;
        double g;
        int node;
        bool operator>(const Entry& o) const { return f > o.f; }
    };
    std::priority_queue<Entry, std::vector<Entry>, std::greater<Entry>> open;
    settle(start, 0.0, -1);
    open.push({heuristic(start, goal), 0.0, start});
    m_expansions = 0;
    bool found = false;
    while (!open.empty()) {
        const Entry e = open.top();
        open.pop();
        if (e.g != arrival(e.node))
            continue; // superseded by a faster arrival
        ++m_expansions;
        if (e.node == goal) {
            found = true;
            break;
        }
        if (e.node != start && m_nodes[std::size_t(e.node)].poi)
            continue;
        const WeekTime now = departure + e.g;
        for (int a = m_firstArc[std::size_t(e.node)]; a < m_firstArc[std::size_t(e.node) + 1]; ++a) {
            const Arc& arc = m_arcs[std::size_t(a)];
            if (arc.toPoi && arc.to != goal)
                continue;
            const double dt = arc.profile < 0
                                  ? arc.nominalS
                                  : m_profiles[std::size_t(arc.profile)].travelTime(arc.nominalS, now);
            const double t = e.g + dt;
            if (t < arrival(arc.to)) {
                settle(arc.to, t, a);
                open.push({t + heuristic(arc.to, goal), t, arc.to});
            }
        }
    }
    if (!found)
        return Error{{}, {}, explainNoRoute(start, goal), {}};
    return makeRoute(start, goal, departure);
}

Route Router::makeRoute(int start, int goal, WeekTime departure) const {
    // The arcs from the goal back to the start.
    std::vector<int> arcs;
    for (int v = goal; v != start;) {
        const int a = m_parentArc[std::size_t(v)];
        arcs.push_back(a);
        v = m_topology.edges[std::size_t(m_arcs[std::size_t(a)].edge)].a == v
                ? m_topology.edges[std::size_t(m_arcs[std::size_t(a)].edge)].b
                : m_topology.edges[std::size_t(m_arcs[std::size_t(a)].edge)].a;
    }
    std::reverse(arcs.begin(), arcs.end());

    Route route;
    route.departure = departure;
    const auto nodeOf = [&](int v) {
        const TopologyNode& n = m_topology.nodes[std::size_t(v)];
        return RouteNode{n.id, n.name, n.kind, m_topology.maps[std::size_t(n.map)].id, n.position};
    };
    route.nodes.push_back(nodeOf(start));
    int from = start;
    for (const int a : arcs) {
        const Arc& arc = m_arcs[std::size_t(a)];
        const TopologyEdge& edge = m_topology.edges[std::size_t(arc.edge)];
        const double depart = m_arrival[std::size_t(from)],
                     duration = m_arrival[std::size_t(arc.to)] - depart;
        const TopologyNode& u = m_topology.nodes[std::size_t(from)];
        const TopologyNode& v = m_topology.nodes[std::size_t(arc.to)];
        if (edge.kind == TopologyEdge::Kind::Link) {
            // Same spot, another map: the node is listed once, reached on the map the route goes on from.
            route.nodes.back() = nodeOf(arc.to);
            from = arc.to;
            continue;
        }
        RouteLeg leg;
        leg.kind = edge.kind == TopologyEdge::Kind::Local ? RouteLeg::Kind::Local : RouteLeg::Kind::Connector;
        leg.fromId = u.id;
        leg.toId = v.id;
        leg.departS = depart;
        leg.durationS = duration;
        if (edge.kind == TopologyEdge::Kind::Local) {
            leg.mapId = m_topology.maps[std::size_t(edge.map)].id;
            leg.lengthM = edge.lengthM;
            if (edge.path) {
                leg.path = *edge.path;
                if (edge.a != from)
                    std::reverse(leg.path.begin(), leg.path.end());
            }
        } else {
            leg.connectorId = m_topology.connectors[std::size_t(edge.connector)].id;
        }
        // Two drives in a row on one map (an equally short way through a switching node on it) are one
        // leg: the route only lists the nodes where it changes maps.
        if (!route.legs.empty() && leg.kind == RouteLeg::Kind::Local &&
            route.legs.back().kind == RouteLeg::Kind::Local && route.legs.back().mapId == leg.mapId) {
            RouteLeg& previous = route.legs.back();
            previous.toId = leg.toId;
            previous.lengthM += leg.lengthM;
            previous.durationS += leg.durationS;
            previous.path.insert(previous.path.end(), leg.path.begin() + (leg.path.empty() ? 0 : 1),
                                 leg.path.end());
            route.nodes.back() = nodeOf(arc.to);
        } else {
            route.legs.push_back(std::move(leg));
            route.nodes.push_back(nodeOf(arc.to));
        }
        from = arc.to;
    }
    for (const RouteLeg& leg : route.legs)
        route.lengthM += leg.lengthM;
    route.durationS = m_arrival[std::size_t(goal)];
    return route;
}

std::vector<char> Router::reachableFrom(int node) const {
    // Ignoring time; through switching nodes only, as routes go.
    std::vector<char> seen(m_topology.nodes.size(), 0);
    std::vector<int> stack{node};
    seen[std::size_t(node)] = 1;
    while (!stack.empty()) {
        const int u = stack.back();
        stack.pop_back();
        if (u != node && m_topology.nodes[std::size_t(u)].kind == TopologyNode::Kind::Poi)
            continue;
        for (int a = m_firstArc[std::size_t(u)]; a < m_firstArc[std::size_t(u) + 1]; ++a) {
            const int v = m_arcs[std::size_t(a)].to;
            if (!seen[std::size_t(v)]) {
                seen[std::size_t(v)] = 1;
                stack.push_back(v);
            }
        }
    }
    return seen;
}

QString Router::explainNoRoute(int start, int goal) const {
    const Topology& t = m_topology;
    const TopologyNode& s = t.nodes[std::size_t(start)];
    const TopologyNode& g = t.nodes[std::size_t(goal)];
    const QString head = QStringLiteral("no route from %1 to %2: ").arg(describeNode(s), describeNode(g));
    const auto mapLabel = [&](int m) { return QStringLiteral("“%1”").arg(t.maps[std::size_t(m)].id); };
    for (const int end : {start, goal}) {
        const TopologyNode& n = t.nodes[std::size_t(end)];
        if (m_firstArc[std::size_t(end)] != m_firstArc[std::size_t(end) + 1])
            continue;
        // Cut off on its own map: the topology's problem about it says why (boxed in, on an obstacle).
        for (const Problem& p : t.problems)
            if (p.id == n.id)
                return head + describeNode(n) + QLatin1Char(' ') + p.message;
        return head + QStringLiteral("%1 has no grid path to any other node of map %2")
                          .arg(describeNode(n), mapLabel(n.map));
    }

    const std::vector<char> fromStart = reachableFrom(start), fromGoal = reachableFrom(goal);
    std::vector<int> startMaps, goalMaps;
    std::vector<char> seenMap(t.maps.size(), 0), seenGoalMap(t.maps.size(), 0);
    for (std::size_t v = 0; v < t.nodes.size(); ++v) {
        const int m = t.nodes[v].map;
        if (fromStart[v] && !seenMap[std::size_t(m)]) {
            seenMap[std::size_t(m)] = 1;
            startMaps.push_back(m);
        }
        if (fromGoal[v] && !seenGoalMap[std::size_t(m)]) {
            seenGoalMap[std::size_t(m)] = 1;
            goalMaps.push_back(m);
        }
    }
    std::sort(startMaps.begin(), startMaps.end());
    std::sort(goalMaps.begin(), goalMaps.end());
    QString text = head;
    if (seenMap[std::size_t(g.map)])
        text += QStringLiteral("%1 cannot be reached from the switching nodes of map %2")
                    .arg(describeNode(g), mapLabel(g.map));
    else
        text += QStringLiteral("from map %1 the topology reaches map(s) %2, and map %3 is reached only from "
                               "map(s) %4; no switching node or connector joins the two")
                    .arg(mapLabel(s.map), quotedMaps(t, startMaps), mapLabel(g.map), quotedMaps(t, goalMaps));

    // The likely cause: a switching node on the way placed on one map only.
    QStringList hints;
    QSet<QString> hinted;
    for (std::size_t v = 0; v < t.nodes.size(); ++v) {
        const TopologyNode& n = t.nodes[v];
        if (n.kind != TopologyNode::Kind::SwitchingNode || !(fromStart[v] || fromGoal[v]) ||
            hinted.contains(n.id))
            continue;
        bool joinsOtherNode = false;
        for (int a = m_firstArc[v]; a < m_firstArc[v + 1] && !joinsOtherNode; ++a)
            joinsOtherNode =
                t.edges[std::size_t(m_arcs[std::size_t(a)].edge)].kind != TopologyEdge::Kind::Local;
        if (!joinsOtherNode) {
            hints << QStringLiteral("%1 is placed on map %2 only").arg(describeNode(n), mapLabel(n.map));
            hinted.insert(n.id);
        }
    }
    if (!hints.isEmpty())
        text += QStringLiteral(" (%1)").arg(hints.join(QStringLiteral("; ")));
    return text;
}

} // namespace waymark
