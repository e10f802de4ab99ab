#pragma once

#include "vda5050_order.h"

#include "model/router.h"

namespace waymark {

/// The order that drives a robot along a route, as self-describing as VDA 5050 allows: the robot's
/// current position first, then the nodes the route passes with their positions and map ids. Where the
/// route changes map at a switching node, that node appears twice — its placement on the map the robot
/// arrives on, then on the map it leaves on (the edge between the two is the map switch); a connector
/// ride is the edge between the switching nodes of two floors. Only the goal carries a heading (the
/// POI's), which the robot takes on arrival.
Order orderForRoute(const RobotKey& robot, const AgvPosition& from, const Route& route, double goalHeading,
                    const QString& orderId);

} // namespace waymark
