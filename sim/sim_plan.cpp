#include "sim_plan.h"

#include <algorithm>

namespace waymark::sim {

namespace {

// An order node counts as where the robot stands within this distance.
constexpr double kAtNodeM = 0.05;
// Nodes of its map an off-node robot tries, nearest first, for a grid path to start an errand from.
constexpr int kStartCandidates = 4;

/// A heading in the first map's frame plus this is the same direction in the second's: the two
/// placements of one tag relate the frames.
double frameTurn(const SimWorld& world, const QString& nodeId, const QString& fromMap, const QString& toMap) {
    const auto a = world.placement(nodeId, fromMap), b = world.placement(nodeId, toMap);
    return a && b ? normalizeAngle(b->theta - a->theta) : 0.0;
}

PlanStep drive(const SimWorld& world, const QString& mapId, Path path, int reaches) {
    PlanStep s;
    s.kind = PlanStep::Kind::Drive;
    s.mapId = mapId;
    s.path = std::move(path);
    s.profile = world.mapProfile(mapId);
    s.reaches = reaches;
    return s;
}

PlanStep switchTo(const SimWorld& world, const QString& nodeId, const QString& fromMap, const QString& toMap,
                  const Point2D& to) {
    PlanStep s;
    s.kind = PlanStep::Kind::Switch;
    s.mapId = toMap;
    s.to = to;
    s.theta = frameTurn(world, nodeId, fromMap, toMap);
    return s;
}

PlanStep ride(const SimWorld& world, const Connector& connector, const QString& nodeId, const QString& toMap,
              const Point2D& to, int reaches) {
    PlanStep s;
    s.kind = PlanStep::Kind::Ride;
    s.mapId = toMap;
    s.to = to;
    const auto out = world.placement(nodeId, toMap);
    s.theta = out ? out->theta : 0.0;
    s.profile = world.connectorProfile(connector);
    s.nominalS = connector.travelTimeS;
    s.reaches = reaches;
    return s;
}

/// Where an order node without nodePosition is: a POI's pose, or a switching node's placement (on the
/// robot's map when it has one there).
std::optional<NodePosition> projectPosition(const SimWorld& world, const QString& nodeId,
                                            const QString& map) {
    if (const Poi* p = world.poi(nodeId))
        return NodePosition{p->pose.x, p->pose.y, p->pose.theta, p->mapId};
    const SwitchingNode* s = world.project().find<SwitchingNode>(nodeId);
    if (!s || s->placements.isEmpty())
        return std::nullopt;
    const auto it = s->placements.contains(map) ? s->placements.find(map) : s->placements.begin();
    return NodePosition{it->x, it->y, it->theta, it.key()};
}

OrderRefusal refusal(const QString& type, const QString& description) {
    return OrderRefusal{type, description};
}

QString point(const Point2D& p) {
    return QStringLiteral("(%1, %2)").arg(p.x, 0, 'f', 2).arg(p.y, 0, 'f', 2);
}

} // namespace

Result<Plan> planErrand(SimWorld& world, const Whereabouts& from, const Poi& goal, WeekTime departure) {
    const Topology& t = world.topology();
    const int goalNode = t.findNode(goal.id, {});
    if (goalNode < 0)
        return Error{{}, {}, QStringLiteral("POI “%1” is not in the topology").arg(goal.name), {}};
    Plan plan;
    plan.goalPoi = goal.id;
    plan.charge = goal.category == PoiCategory::Charger;

    int start = from.nodeId.isEmpty() ? -1 : t.findNode(from.nodeId, from.mapId);
    Path prefix;
    if (start < 0) {
        const int m = t.findMap(from.mapId);
        if (m < 0)
            return Error{{}, {}, QStringLiteral("map “%1” is not in the topology").arg(from.mapId), {}};
        std::vector<int> candidates = t.maps[std::size_t(m)].nodes;
        std::sort(candidates.begin(), candidates.end(), [&](int a, int b) {
            return distance(t.nodes[std::size_t(a)].position, from.position) <
                   distance(t.nodes[std::size_t(b)].position, from.position);
        });
        for (std::size_t i = 0; i < candidates.size() && i < std::size_t(kStartCandidates) && start < 0; ++i)
            if ((prefix =
                     world.gridPath(from.mapId, from.position, t.nodes[std::size_t(candidates[i])].position)))
                start = candidates[i];
        if (start < 0)
            return Error{{},
                         {},
                         QStringLiteral("no grid path from %1 on map “%2” to a node of that map")
                             .arg(point(from.position), from.mapId),
                         {}};
    }
    double prefixS = 0.0;
    if (prefix)
        for (std::size_t i = 1; i < prefix->size(); ++i)
            prefixS += distance((*prefix)[i - 1], (*prefix)[i]) / world.speedMps();
    auto routed = world.router().route(start, goalNode, departure + prefixS);
    if (!routed)
        return routed.error();
    Route& route = routed.value();

    QString map = from.mapId;
    plan.nodes.push_back({t.nodes[std::size_t(start)].id, 0});
    if (prefix)
        plan.steps.push_back(drive(world, map, prefix, 0));
    else
        plan.startsAtFirstNode = true;
    if (route.nodes.front().mapId != map) { // the route leaves from the tag's placement on another map
        plan.steps.push_back(switchTo(world, route.nodes.front().id, map, route.nodes.front().mapId,
                                      route.nodes.front().position));
        map = route.nodes.front().mapId;
    }
    for (std::size_t i = 0; i < route.legs.size(); ++i) {
        RouteLeg& leg = route.legs[i];
        const RouteNode& node = route.nodes[i + 1];
        plan.nodes.push_back({node.id, qint64(2 * (i + 1))});
        const int reached = int(plan.nodes.size()) - 1;
        if (leg.kind == RouteLeg::Kind::Local) {
            plan.steps.push_back(drive(world, leg.mapId,
                                       std::make_shared<const std::vector<Point2D>>(std::move(leg.path)),
                                       reached));
            map = leg.mapId;
            if (node.mapId != map) {
                plan.steps.push_back(switchTo(world, node.id, map, node.mapId, node.position));
                map = node.mapId;
            }
        } else {
            const Connector* connector = world.project().find<Connector>(leg.connectorId);
            if (!connector)
                return Error{
                    {}, {}, QStringLiteral("connector “%1” is not in the project").arg(leg.connectorId), {}};
            plan.steps.push_back(ride(world, *connector, node.id, node.mapId, node.position, reached));
            map = node.mapId;
        }
    }
    if (!plan.steps.empty() && plan.steps.back().kind == PlanStep::Kind::Drive)
        plan.steps.back().finalTheta = goal.pose.theta;
    return plan;
}

std::variant<Plan, OrderRefusal> planOrder(SimWorld& world, const Whereabouts& from, const Order& order) {
    Plan plan;
    plan.ordered = true;
    plan.orderId = order.orderId;
    plan.orderUpdateId = order.orderUpdateId;
    std::vector<OrderNode> nodes;
    for (const OrderNode& n : order.nodes)
        if (n.released)
            nodes.push_back(n);
    std::stable_sort(nodes.begin(), nodes.end(),
                     [](const OrderNode& a, const OrderNode& b) { return a.sequenceId < b.sequenceId; });
    if (nodes.empty())
        return refusal(QStringLiteral("validationError"),
                       QStringLiteral("order “%1” has no released node").arg(order.orderId));

    QString map = from.mapId, atNode = from.nodeId;
    Point2D at = from.position;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
        const OrderNode& n = nodes[k];
        const std::optional<NodePosition> target =
            n.position ? n.position : projectPosition(world, n.nodeId, map);
        if (!target)
            return refusal(QStringLiteral("validationError"),
                           QStringLiteral("node “%1” has no nodePosition and is no POI or switching node of "
                                          "the project")
                               .arg(n.nodeId));
        const Point2D goal{target->x, target->y};
        plan.nodes.push_back({n.nodeId, n.sequenceId});
        const int reached = int(k);
        const bool standingHere =
            atNode == n.nodeId || (target->mapId == map && distance(at, goal) < kAtNodeM);
        if (k == 0 && standingHere) {
            plan.startsAtFirstNode = true;
            if (target->mapId != map) // at the switching node; the order goes on from its other placement
                plan.steps.push_back(switchTo(world, n.nodeId, map, target->mapId, goal));
        } else if (atNode == n.nodeId && target->mapId != map) {
            // The switching node again, on the next map (as Waymark's route orders list it): the switch.
            plan.steps.push_back(switchTo(world, n.nodeId, map, target->mapId, goal));
            plan.steps.back().reaches = reached;
        } else if (target->mapId == map) {
            Path path = world.gridPath(map, at, goal);
            if (!path)
                return refusal(QStringLiteral("noRouteError"),
                               QStringLiteral("no grid path on map “%1” from %2 to node “%3” at %4")
                                   .arg(map, point(at), n.nodeId, point(goal)));
            plan.steps.push_back(drive(world, map, std::move(path), reached));
        } else if (const auto tag = world.placement(n.nodeId, map)) {
            Path path = world.gridPath(map, at, {tag->x, tag->y});
            if (!path)
                return refusal(QStringLiteral("noRouteError"),
                               QStringLiteral("no grid path on map “%1” from %2 to switching node “%3”")
                                   .arg(map, point(at), n.nodeId));
            plan.steps.push_back(drive(world, map, std::move(path), reached));
            plan.steps.push_back(switchTo(world, n.nodeId, map, target->mapId, goal));
        } else if (const Connector* connector = world.connectorJoining(atNode, n.nodeId)) {
            plan.steps.push_back(ride(world, *connector, n.nodeId, target->mapId, goal, reached));
        } else {
            return refusal(QStringLiteral("noRouteError"),
                           QStringLiteral("node “%1” is on map “%2”; no switching node placed on map “%3” "
                                          "and no connector from %4 leads there")
                               .arg(n.nodeId, target->mapId, map,
                                    atNode.isEmpty() ? QStringLiteral("where the robot is")
                                                     : QStringLiteral("“%1”").arg(atNode)));
        }
        map = target->mapId;
        at = goal;
        atNode = n.nodeId;
    }
    return plan;
}

} // namespace waymark::sim
