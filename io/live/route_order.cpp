#include "route_order.h"

namespace waymark {

Order orderForRoute(const RobotKey& robot, const AgvPosition& from, const Route& route, double goalHeading,
                    const QString& orderId) {
    QList<OrderNode> nodes;
    nodes << OrderNode{QStringLiteral("start"), 0, true,
                       NodePosition{from.x, from.y, std::nullopt, from.mapId}};
    const auto add = [&](const QString& id, const QString& mapId, const Point2D& p) {
        const OrderNode& last = nodes.back();
        if (last.nodeId == id && last.position && last.position->mapId == mapId)
            return;
        nodes << OrderNode{id, 0, true, NodePosition{p.x, p.y, std::nullopt, mapId}};
    };
    bool first = true;
    for (const RouteLeg& leg : route.legs) {
        if (leg.kind != RouteLeg::Kind::Local || leg.path.empty())
            continue;
        // The first leg starts where the route starts, which the robot's own position stands for.
        if (!first)
            add(leg.fromId, leg.mapId, leg.path.front());
        first = false;
        add(leg.toId, leg.mapId, leg.path.back());
    }
    if (nodes.size() > 1)
        nodes.back().position->theta = goalHeading;
    return makeOrder(robot, orderId, nodes);
}

} // namespace waymark
