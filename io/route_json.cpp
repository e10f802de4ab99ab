#include "route_json.h"

#include <QJsonArray>

#include <cmath>

namespace waymark {

namespace {

double rounded(double value, double unit) {
    return std::round(value / unit) * unit;
}

} // namespace

QJsonObject routeToJson(const Route& route) {
    QJsonArray nodes;
    for (const RouteNode& n : route.nodes)
        nodes.append(QJsonObject{{QStringLiteral("id"), n.id},
                                 {QStringLiteral("name"), n.name},
                                 {QStringLiteral("kind"), n.kind == TopologyNode::Kind::Poi
                                                              ? QStringLiteral("poi")
                                                              : QStringLiteral("switching")},
                                 {QStringLiteral("map"), n.mapId}});
    QJsonArray legs;
    for (const RouteLeg& leg : route.legs) {
        const bool local = leg.kind == RouteLeg::Kind::Local;
        QJsonArray path;
        for (const Point2D& p : leg.path)
            path.append(QJsonArray{rounded(p.x, 0.001), rounded(p.y, 0.001)});
        QJsonObject o{{QStringLiteral("kind"), local ? QStringLiteral("local") : QStringLiteral("connector")},
                      {QStringLiteral("map"), local ? QJsonValue(leg.mapId) : QJsonValue()},
                      {QStringLiteral("from"), leg.fromId},
                      {QStringLiteral("to"), leg.toId},
                      {QStringLiteral("length_m"), rounded(leg.lengthM, 0.001)},
                      {QStringLiteral("depart_s"), rounded(leg.departS, 0.01)},
                      {QStringLiteral("duration_s"), rounded(leg.durationS, 0.01)},
                      {QStringLiteral("path"), path}};
        if (!local)
            o.insert(QStringLiteral("connector"), leg.connectorId);
        legs.append(o);
    }
    return QJsonObject{{QStringLiteral("departure"), formatWeekTime(route.departure)},
                       {QStringLiteral("nodes"), nodes},
                       {QStringLiteral("legs"), legs},
                       {QStringLiteral("length_m"), rounded(route.lengthM, 0.001)},
                       {QStringLiteral("duration_s"), rounded(route.durationS, 0.01)}};
}

} // namespace waymark
