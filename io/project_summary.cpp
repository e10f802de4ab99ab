#include "project_summary.h"

#include "json_fields.h"

#include <QJsonArray>

namespace waymark {

QJsonObject projectSummary(const Project& project) {
    QJsonArray floors;
    for (const Floor* f : project.floorsByOrder()) {
        QJsonArray maps;
        for (const LocalMap* m : project.mapsOnFloor(f->id))
            maps.append(m->id);
        QJsonObject o{{QStringLiteral("id"), f->id},
                      {QStringLiteral("name"), f->name},
                      {QStringLiteral("order"), f->order},
                      {QStringLiteral("elevation_m"), f->elevationM},
                      {QStringLiteral("maps"), maps}};
        if (f->meanPressureHpa)
            o.insert(QStringLiteral("mean_pressure_hpa"), *f->meanPressureHpa);
        floors.append(o);
    }

    QJsonArray maps;
    for (const LocalMap& m : project.maps) {
        QJsonObject o{{QStringLiteral("id"), m.id},
                      {QStringLiteral("name"), m.name},
                      {QStringLiteral("floor"), m.floorId.isEmpty() ? QJsonValue() : QJsonValue(m.floorId)},
                      {QStringLiteral("file"), m.sourcePath},
                      {QStringLiteral("image"), QStringLiteral("maps/%1.png").arg(m.id)}};
        if (m.grid) {
            o.insert(QStringLiteral("width"), m.grid->width());
            o.insert(QStringLiteral("height"), m.grid->height());
            o.insert(QStringLiteral("resolution"), m.grid->resolution());
            o.insert(QStringLiteral("origin"), poseToJson(m.grid->origin()));
        }
        if (m.floorPlacement)
            o.insert(QStringLiteral("placement"), poseToJson(*m.floorPlacement));
        maps.append(o);
    }

    QJsonArray pois;
    for (const Poi& p : project.pois)
        pois.append(QJsonObject{{QStringLiteral("id"), p.id},
                                {QStringLiteral("name"), p.name},
                                {QStringLiteral("map"), p.mapId},
                                {QStringLiteral("x"), p.pose.x},
                                {QStringLiteral("y"), p.pose.y},
                                {QStringLiteral("theta"), p.pose.theta},
                                {QStringLiteral("category"), toString(p.category)},
                                {QStringLiteral("department"), p.department},
                                {QStringLiteral("room"), p.room}});

    QJsonArray nodes;
    for (const SwitchingNode& s : project.switchingNodes) {
        QJsonArray placements;
        for (auto it = s.placements.begin(); it != s.placements.end(); ++it)
            placements.append(QJsonObject{{QStringLiteral("map"), it.key()},
                                          {QStringLiteral("x"), it->x},
                                          {QStringLiteral("y"), it->y},
                                          {QStringLiteral("theta"), it->theta}});
        nodes.append(QJsonObject{{QStringLiteral("id"), s.id},
                                 {QStringLiteral("name"), s.name},
                                 {QStringLiteral("tag"), s.tagId},
                                 {QStringLiteral("placements"), placements}});
    }

    QJsonArray connectors;
    for (const Connector& c : project.connectors)
        connectors.append(QJsonObject{{QStringLiteral("id"), c.id},
                                      {QStringLiteral("name"), c.name},
                                      {QStringLiteral("kind"), toString(c.kind)},
                                      {QStringLiteral("nodes"), QJsonArray::fromStringList(c.nodeIds)},
                                      {QStringLiteral("travel_time_s"), c.travelTimeS}});

    return QJsonObject{{QStringLiteral("project"), project.name},
                       {QStringLiteral("floors"), floors},
                       {QStringLiteral("maps"), maps},
                       {QStringLiteral("pois"), pois},
                       {QStringLiteral("switching_nodes"), nodes},
                       {QStringLiteral("connectors"), connectors}};
}

} // namespace waymark
