#include "vda5050_order.h"

#include <QJsonArray>

namespace waymark {

Order makeOrder(const RobotKey& robot, const QString& orderId, const QList<OrderNode>& nodes) {
    Order order;
    order.header.robot = robot;
    order.header.timestamp = QDateTime::currentDateTimeUtc();
    order.orderId = orderId;
    for (int i = 0; i < nodes.size(); ++i) {
        OrderNode node = nodes[i];
        node.sequenceId = 2 * i;
        node.released = true;
        order.nodes << node;
        if (i > 0)
            order.edges << OrderEdge{QStringLiteral("%1-%2").arg(nodes[i - 1].nodeId, nodes[i].nodeId),
                                     2 * i - 1, true, nodes[i - 1].nodeId, nodes[i].nodeId};
    }
    return order;
}

QJsonObject encodeOrder(const Order& order) {
    QJsonObject o{{QStringLiteral("headerId"), order.header.headerId},
                  {QStringLiteral("timestamp"), vda5050Timestamp(order.header.timestamp)},
                  {QStringLiteral("version"), QStringLiteral("2.1.0")},
                  {QStringLiteral("manufacturer"), order.header.robot.manufacturer},
                  {QStringLiteral("serialNumber"), order.header.robot.serialNumber},
                  {QStringLiteral("orderId"), order.orderId},
                  {QStringLiteral("orderUpdateId"), order.orderUpdateId}};
    QJsonArray nodes;
    for (const OrderNode& n : order.nodes) {
        QJsonObject node{{QStringLiteral("nodeId"), n.nodeId},
                         {QStringLiteral("sequenceId"), n.sequenceId},
                         {QStringLiteral("released"), n.released},
                         {QStringLiteral("actions"), QJsonArray()}};
        if (n.position) {
            QJsonObject p{{QStringLiteral("x"), n.position->x},
                          {QStringLiteral("y"), n.position->y},
                          {QStringLiteral("mapId"), n.position->mapId}};
            if (n.position->theta)
                p.insert(QStringLiteral("theta"), *n.position->theta);
            node.insert(QStringLiteral("nodePosition"), p);
        }
        nodes.append(node);
    }
    QJsonArray edges;
    for (const OrderEdge& e : order.edges)
        edges.append(QJsonObject{{QStringLiteral("edgeId"), e.edgeId},
                                 {QStringLiteral("sequenceId"), e.sequenceId},
                                 {QStringLiteral("released"), e.released},
                                 {QStringLiteral("startNodeId"), e.startNodeId},
                                 {QStringLiteral("endNodeId"), e.endNodeId},
                                 {QStringLiteral("actions"), QJsonArray()}});
    o.insert(QStringLiteral("nodes"), nodes);
    o.insert(QStringLiteral("edges"), edges);
    return o;
}

std::variant<Order, DecodeFailure> decodeOrder(const QString& topic, const QJsonObject& message,
                                               const TopicScheme& scheme) {
    const auto parsed = parseTopic(topic, scheme);
    if (!parsed || parsed->topic != Vda5050Topic::Order)
        return DecodeFailure{{}, topic, QString(), QStringLiteral("not an order topic"), QString()};
    const JsonSchema* schema =
        vda5050Schema(Vda5050Topic::Order, message.value(QStringLiteral("version")).toString());
    if (!schema)
        return DecodeFailure{parsed->robot, QStringLiteral("order"), QStringLiteral("version"),
                             QStringLiteral("unsupported protocol version"), QString()};
    if (const auto v = schema->validate(message))
        return DecodeFailure{parsed->robot, QStringLiteral("order"), v->path, v->message, QString()};
    Order order;
    order.header.headerId = qint64(message.value(QStringLiteral("headerId")).toDouble());
    order.header.robot = parsed->robot;
    order.orderId = message.value(QStringLiteral("orderId")).toString();
    order.orderUpdateId = qint64(message.value(QStringLiteral("orderUpdateId")).toDouble());
    for (const QJsonValue& v : message.value(QStringLiteral("nodes")).toArray()) {
        const QJsonObject n = v.toObject();
        OrderNode node{n.value(QStringLiteral("nodeId")).toString(),
                       qint64(n.value(QStringLiteral("sequenceId")).toDouble()),
                       n.value(QStringLiteral("released")).toBool(), std::nullopt};
        if (const QJsonObject p = n.value(QStringLiteral("nodePosition")).toObject(); !p.isEmpty()) {
            node.position =
                NodePosition{p.value(QStringLiteral("x")).toDouble(), p.value(QStringLiteral("y")).toDouble(),
                             std::nullopt, p.value(QStringLiteral("mapId")).toString()};
            if (p.value(QStringLiteral("theta")).isDouble())
                node.position->theta = p.value(QStringLiteral("theta")).toDouble();
        }
        order.nodes << node;
    }
    for (const QJsonValue& v : message.value(QStringLiteral("edges")).toArray()) {
        const QJsonObject e = v.toObject();
        order.edges << OrderEdge{e.value(QStringLiteral("edgeId")).toString(),
                                 qint64(e.value(QStringLiteral("sequenceId")).toDouble()),
                                 e.value(QStringLiteral("released")).toBool(),
                                 e.value(QStringLiteral("startNodeId")).toString(),
                                 e.value(QStringLiteral("endNodeId")).toString()};
    }
    return order;
}

} // namespace waymark
