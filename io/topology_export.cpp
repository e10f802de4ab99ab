#include "topology_export.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTextStream>

#include <algorithm>
#include <cmath>

namespace waymark {

namespace {

QString nodeKey(const Topology& t, int n) {
    const TopologyNode& node = t.nodes[std::size_t(n)];
    return t.maps[std::size_t(node.map)].id + QLatin1Char('/') + node.id;
}

QString kindName(TopologyNode::Kind kind) {
    return kind == TopologyNode::Kind::Poi ? QStringLiteral("poi") : QStringLiteral("switching");
}

QString kindName(TopologyEdge::Kind kind) {
    switch (kind) {
    case TopologyEdge::Kind::Local:
        return QStringLiteral("local");
    case TopologyEdge::Kind::Link:
        return QStringLiteral("link");
    case TopologyEdge::Kind::Connector:
        return QStringLiteral("connector");
    }
    return {};
}

// Millimetres are what a map can tell; more digits are noise in a diff.
double mm(double metres) {
    return std::round(metres * 1000.0) / 1000.0;
}

QJsonArray pointJson(const Point2D& p) {
    return QJsonArray{mm(p.x), mm(p.y)};
}

QJsonArray pathJson(const std::vector<Point2D>& path) {
    QJsonArray a;
    for (const Point2D& p : path)
        a.append(pointJson(p));
    return a;
}

QString dotQuoted(const QString& text) {
    QString escaped = text;
    escaped.replace(QLatin1Char('\\'), QStringLiteral("\\\\"))
        .replace(QLatin1Char('"'), QStringLiteral("\\\""));
    return QLatin1Char('"') + escaped + QLatin1Char('"');
}

} // namespace

QByteArray topologyToJson(const Topology& t, const Project& project) {
    QJsonArray maps;
    for (const TopologyMap& m : t.maps) {
        QJsonObject o{{QStringLiteral("id"), m.id}, {QStringLiteral("name"), m.name}};
        if (!m.floorId.isEmpty())
            o.insert(QStringLiteral("floor"), m.floorId);
        if (!m.scheduleId.isEmpty())
            o.insert(QStringLiteral("schedule"), m.scheduleId);
        maps.append(o);
    }
    QJsonArray nodes;
    for (int n = 0; n < int(t.nodes.size()); ++n) {
        const TopologyNode& node = t.nodes[std::size_t(n)];
        nodes.append(QJsonObject{{QStringLiteral("key"), nodeKey(t, n)},
                                 {QStringLiteral("id"), node.id},
                                 {QStringLiteral("name"), node.name},
                                 {QStringLiteral("kind"), kindName(node.kind)},
                                 {QStringLiteral("map"), t.maps[std::size_t(node.map)].id},
                                 {QStringLiteral("x"), mm(node.position.x)},
                                 {QStringLiteral("y"), mm(node.position.y)}});
    }
    QJsonArray edges;
    for (const TopologyEdge& e : t.edges) {
        QJsonObject o{{QStringLiteral("kind"), kindName(e.kind)},
                      {QStringLiteral("from"), nodeKey(t, e.a)},
                      {QStringLiteral("to"), nodeKey(t, e.b)}};
        if (e.kind == TopologyEdge::Kind::Local) {
            o.insert(QStringLiteral("map"), t.maps[std::size_t(e.map)].id);
            o.insert(QStringLiteral("length_m"), mm(e.lengthM));
            if (e.path)
                o.insert(QStringLiteral("path"), pathJson(*e.path));
        } else if (e.kind == TopologyEdge::Kind::Connector) {
            const TopologyConnector& c = t.connectors[std::size_t(e.connector)];
            o.insert(QStringLiteral("connector"), c.id);
            o.insert(QStringLiteral("travel_time_s"), c.travelTimeS);
            if (!c.scheduleId.isEmpty())
                o.insert(QStringLiteral("schedule"), c.scheduleId);
        }
        edges.append(o);
    }
    QJsonArray problems;
    for (const Problem& p : t.problems)
        problems.append(QJsonObject{{QStringLiteral("severity"), p.severity == Problem::Severity::Error
                                                                     ? QStringLiteral("error")
                                                                     : QStringLiteral("warning")},
                                    {QStringLiteral("kind"), toString(p.kind)},
                                    {QStringLiteral("id"), p.id},
                                    {QStringLiteral("message"), p.toString(project)}});
    return QJsonDocument(QJsonObject{{QStringLiteral("maps"), maps},
                                     {QStringLiteral("nodes"), nodes},
                                     {QStringLiteral("edges"), edges},
                                     {QStringLiteral("problems"), problems}})
        .toJson(QJsonDocument::Indented);
}

QByteArray topologyToDot(const Topology& t, const Project& project) {
    QString text;
    QTextStream s(&text);
    s << "graph waymark {\n";
    s << "    graph [label=" << dotQuoted(project.name) << ", fontname=\"DejaVu Sans\"];\n";
    s << "    node [fontname=\"DejaVu Sans\", fontsize=10];\n";
    s << "    edge [fontname=\"DejaVu Sans\", fontsize=9];\n";
    for (const TopologyMap& m : t.maps) {
        s << "    subgraph " << dotQuoted(QStringLiteral("cluster_") + m.id) << " {\n";
        s << "        label=" << dotQuoted(QStringLiteral("%1 (%2)").arg(m.name, m.id)) << ";\n";
        for (const int n : m.nodes) {
            const TopologyNode& node = t.nodes[std::size_t(n)];
            s << "        " << dotQuoted(nodeKey(t, n)) << " [label=" << dotQuoted(node.name)
              << ", shape=" << (node.kind == TopologyNode::Kind::Poi ? "box" : "diamond") << "];\n";
        }
        s << "    }\n";
    }
    for (const TopologyEdge& e : t.edges) {
        s << "    " << dotQuoted(nodeKey(t, e.a)) << " -- " << dotQuoted(nodeKey(t, e.b));
        switch (e.kind) {
        case TopologyEdge::Kind::Local:
            s << " [label=" << dotQuoted(QStringLiteral("%1 m").arg(e.lengthM, 0, 'f', 1)) << "]";
            break;
        case TopologyEdge::Kind::Link:
            s << " [style=dashed]";
            break;
        case TopologyEdge::Kind::Connector: {
            const TopologyConnector& c = t.connectors[std::size_t(e.connector)];
            s << " [style=bold, label="
              << dotQuoted(
                     QStringLiteral("%1, %2 s").arg(c.name.isEmpty() ? c.id : c.name).arg(c.travelTimeS))
              << "]";
            break;
        }
        }
        s << ";\n";
    }
    s << "}\n";
    s.flush();
    return text.toUtf8();
}

QByteArray topologyToGeoJson(const Topology& t, const RouterOptions& options) {
    const double speed = options.speedMps > 0 ? options.speedMps : 1.0;
    QJsonArray features;
    for (int n = 0; n < int(t.nodes.size()); ++n) {
        const TopologyNode& node = t.nodes[std::size_t(n)];
        QJsonObject metadata{{QStringLiteral("waymark_id"), node.id},
                             {QStringLiteral("name"), node.name},
                             {QStringLiteral("kind"), kindName(node.kind)}};
        features.append(QJsonObject{{QStringLiteral("type"), QStringLiteral("Feature")},
                                    {QStringLiteral("geometry"),
                                     QJsonObject{{QStringLiteral("type"), QStringLiteral("Point")},
                                                 {QStringLiteral("coordinates"), pointJson(node.position)}}},
                                    {QStringLiteral("properties"),
                                     QJsonObject{{QStringLiteral("id"), n},
                                                 {QStringLiteral("frame"), t.maps[std::size_t(node.map)].id},
                                                 {QStringLiteral("metadata"), metadata}}}});
    }
    int nextId = int(t.nodes.size());
    for (const TopologyEdge& e : t.edges) {
        QJsonObject metadata{{QStringLiteral("kind"), kindName(e.kind)}};
        double cost = 0.0;
        QString schedule;
        if (e.kind == TopologyEdge::Kind::Local) {
            cost = e.lengthM / speed;
            schedule = t.maps[std::size_t(e.map)].scheduleId;
            metadata.insert(QStringLiteral("map"), t.maps[std::size_t(e.map)].id);
            metadata.insert(QStringLiteral("length_m"), mm(e.lengthM));
        } else if (e.kind == TopologyEdge::Kind::Connector) {
            const TopologyConnector& c = t.connectors[std::size_t(e.connector)];
            cost = c.travelTimeS;
            schedule = c.scheduleId;
            metadata.insert(QStringLiteral("connector"), c.id);
        }
        if (!schedule.isEmpty())
            metadata.insert(QStringLiteral("schedule"), schedule);
        for (const bool forward : {true, false}) {
            const int from = forward ? e.a : e.b, to = forward ? e.b : e.a;
            // Local edges follow their grid path; links and connectors join two frames, so their line is
            // only a record of the two positions.
            std::vector<Point2D> line = e.kind == TopologyEdge::Kind::Local && e.path
                                            ? *e.path
                                            : std::vector<Point2D>{t.nodes[std::size_t(e.a)].position,
                                                                   t.nodes[std::size_t(e.b)].position};
            if (!forward)
                std::reverse(line.begin(), line.end());
            const QJsonArray coordinates = pathJson(line);
            features.append(QJsonObject{
                {QStringLiteral("type"), QStringLiteral("Feature")},
                {QStringLiteral("geometry"),
                 QJsonObject{{QStringLiteral("type"), QStringLiteral("LineString")},
                             {QStringLiteral("coordinates"), coordinates}}},
                {QStringLiteral("properties"), QJsonObject{{QStringLiteral("id"), nextId++},
                                                           {QStringLiteral("startid"), from},
                                                           {QStringLiteral("endid"), to},
                                                           {QStringLiteral("cost"), cost},
                                                           {QStringLiteral("overridable"), false},
                                                           {QStringLiteral("metadata"), metadata}}}});
        }
    }
    return QJsonDocument(QJsonObject{{QStringLiteral("type"), QStringLiteral("FeatureCollection")},
                                     {QStringLiteral("name"), QStringLiteral("waymark topology")},
                                     {QStringLiteral("features"), features}})
        .toJson(QJsonDocument::Indented);
}

} // namespace waymark
