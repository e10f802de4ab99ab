#pragma once

#include "model/router.h"
#include "model/topology.h"

#include <utility>
#include <vector>

namespace waymark {

/// The local topology of one map as lines to draw: the grid path of every pair of its nodes that has
/// one, and the pairs that have none.
struct LocalTopologyLines {
    std::vector<std::vector<Point2D>> reachable;
    std::vector<std::pair<Point2D, Point2D>> unreachable;
};
LocalTopologyLines localTopologyLines(const Topology& topology, const QString& mapId);

/// The paths of the route's legs that run on `mapId` (map frame).
std::vector<std::vector<Point2D>> routeLegsOn(const Route& route, const QString& mapId);

} // namespace waymark
