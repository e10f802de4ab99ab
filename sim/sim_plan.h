#pragma once

#include "sim_world.h"

#include "io/live/vda5050_order.h"

#include <optional>

namespace waymark::sim {

/// Where a robot is: its local map, its pose in that map's frame, and the node (POI or switching node)
/// it stands at, when it stands at one.
struct Whereabouts {
    QString mapId;
    Point2D position;
    double theta = 0.0;
    QString nodeId;
};

/// One stretch of a robot's way.
struct PlanStep {
    enum class Kind {
        Drive,  ///< along `path` on `mapId`
        Switch, ///< at a switching node, onto the same tag's placement on `mapId` (instant)
        Ride,   ///< a connector's cabin: `nominalS` (times its schedule), then out on `mapId`
    };
    Kind kind = Kind::Drive;
    QString mapId;
    Path path;                        ///< Drive
    Point2D to;                       ///< Switch, Ride: where the robot appears
    double theta = 0.0;               ///< Switch: the heading's turn between the frames; Ride: heading out
    std::optional<double> finalTheta; ///< Drive: the heading on arrival (a POI's, an order node's)
    int profile = -1;                 ///< Drive: the map's schedule; Ride: the connector's (-1: none)
    double nominalS = 0.0;            ///< Ride
    int reaches = -1;                 ///< the index in Plan::nodes of the node reached at the step's end
};

struct PlanNode {
    QString id;
    qint64 sequenceId = 0;
};

/// A robot's way ahead: an errand of its own to a POI, or an order from master control.
struct Plan {
    QString orderId;
    qint64 orderUpdateId = 0;
    bool ordered = false;
    QString goalPoi; ///< the POI it ends at, for errands
    bool charge = false;
    std::vector<PlanNode> nodes;
    /// The robot stands at nodes[0] when the plan starts (otherwise a step reaches it).
    bool startsAtFirstNode = false;
    std::vector<PlanStep> steps;
};

/// An errand from where the robot is to a POI, along the router's fastest route leaving at `departure`:
/// from its POI, or from the nearest node of its map it has a grid path to.
Result<Plan> planErrand(SimWorld& world, const Whereabouts& from, const Poi& goal, WeekTime departure);

/// Why an order was refused, as a VDA 5050 error type and description.
struct OrderRefusal {
    QString errorType; ///< "noRouteError", "validationError"
    QString description;
};

/// The released nodes of an order in turn: consecutive nodes on one map along grid paths; a node on
/// another map through a switching node placed on both (switching maps when it is reached), or a
/// connector between the node the robot is at and the next. Positions come from the nodes'
/// nodePosition, or from the project for POIs and switching nodes without one.
std::variant<Plan, OrderRefusal> planOrder(SimWorld& world, const Whereabouts& from, const Order& order);

} // namespace waymark::sim
