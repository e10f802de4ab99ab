#pragma once

#include "vda5050_codec.h"

#include <QList>

namespace waymark {

/// Where an order node is: on a local map; with a heading only where the robot must face one.
struct NodePosition {
    double x = 0.0;
    double y = 0.0;
    std::optional<double> theta;
    QString mapId;
};

struct OrderNode {
    QString nodeId;
    qint64 sequenceId = 0;
    bool released = true;
    std::optional<NodePosition> position;
};

struct OrderEdge {
    QString edgeId;
    qint64 sequenceId = 0;
    bool released = true;
    QString startNodeId;
    QString endNodeId;
};

/// A VDA 5050 order: nodes at even sequence ids, the edges between them at odd ones.
struct Order {
    MessageHeader header;
    QString orderId;
    qint64 orderUpdateId = 0;
    QList<OrderNode> nodes;
    QList<OrderEdge> edges;
};

/// An order that drives through `nodes` in turn (edges between consecutive nodes), all released.
Order makeOrder(const RobotKey& robot, const QString& orderId, const QList<OrderNode>& nodes);

QJsonObject encodeOrder(const Order& order);
/// Reads an order as a robot receives it (validated against the official 2.1 order schema).
std::variant<Order, DecodeFailure> decodeOrder(const QString& topic, const QJsonObject& message,
                                               const TopicScheme& scheme = {});

} // namespace waymark
