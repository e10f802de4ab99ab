#include "topology_views.h"

#include <set>

namespace waymark {

LocalTopologyLines localTopologyLines(const Topology& topology, const QString& mapId) {
    LocalTopologyLines lines;
    const int map = topology.findMap(mapId);
    if (map < 0)
        return lines;
    std::set<std::pair<int, int>> joined;
    for (const TopologyEdge& e : topology.edges)
        if (e.kind == TopologyEdge::Kind::Local && e.map == map) {
            joined.insert({std::min(e.a, e.b), std::max(e.a, e.b)});
            if (e.path)
                lines.reachable.push_back(*e.path);
        }
    const std::vector<int>& nodes = topology.maps[std::size_t(map)].nodes;
    for (std::size_t i = 0; i < nodes.size(); ++i)
        for (std::size_t j = i + 1; j < nodes.size(); ++j) {
            const int a = std::min(nodes[i], nodes[j]), b = std::max(nodes[i], nodes[j]);
            if (!joined.count({a, b}))
                lines.unreachable.emplace_back(topology.nodes[std::size_t(a)].position,
                                               topology.nodes[std::size_t(b)].position);
        }
    return lines;
}

std::vector<std::vector<Point2D>> routeLegsOn(const Route& route, const QString& mapId) {
    std::vector<std::vector<Point2D>> legs;
    for (const RouteLeg& leg : route.legs)
        if (leg.kind == RouteLeg::Kind::Local && leg.mapId == mapId)
            legs.push_back(leg.path);
    return legs;
}

} // namespace waymark
