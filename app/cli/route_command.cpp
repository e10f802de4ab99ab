#include "cli.h"
#include "cli_support.h"
#include "commands.h"
#include "topology_options.h"

#include "io/route_image.h"
#include "io/route_json.h"
#include "model/router.h"
#include "model/topology_builder.h"

#include <QDateTime>
#include <QDir>
#include <QJsonDocument>
#include <QRegularExpression>
#include <QSaveFile>

#include <cmath>

namespace waymark::cli {

namespace {

const Poi* findPoi(const Project& project, const QString& nameOrId) {
    if (const Poi* p = project.poiByName(nameOrId))
        return p;
    return project.find<Poi>(nameOrId);
}

QString duration(double seconds) {
    const long long s = std::llround(seconds);
    if (s < 60)
        return QStringLiteral("%1 s").arg(s);
    return QStringLiteral("%1 min %2 s").arg(s / 60).arg(s % 60, 2, 10, QLatin1Char('0'));
}

QString nodeName(const Project& project, const QString& id) {
    if (const Poi* p = project.find<Poi>(id))
        return p->name;
    if (const SwitchingNode* s = project.find<SwitchingNode>(id))
        return s->name.isEmpty() ? QStringLiteral("tag %1").arg(s->tagId) : s->name;
    return id;
}

} // namespace

int runRoute(const QStringList& args) {
    QCommandLineParser parser;
    const QCommandLineOption from(QStringLiteral("from"), QStringLiteral("Start POI (name or id)."),
                                  QStringLiteral("POI"));
    const QCommandLineOption to(QStringLiteral("to"), QStringLiteral("Goal POI (name or id)."),
                                QStringLiteral("POI"));
    const QCommandLineOption at(QStringLiteral("at"), QStringLiteral("Departure time of day (default: now)."),
                                QStringLiteral("HH:MM"));
    const QCommandLineOption day(QStringLiteral("day"),
                                 QStringLiteral("Departure weekday: mon, tue, ... sun (default: today)."),
                                 QStringLiteral("day"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print the route as JSON."));
    const QCommandLineOption images(
        QStringLiteral("images"),
        QStringLiteral("Also write <dir>/leg-<n>-<map>.png: each local leg's map with "
                       "its path drawn."),
        QStringLiteral("dir"));
    const TopologyOptions topologyOptions;
    parser.addOptions({from, to, at, day, json, images});
    topologyOptions.addTo(parser);
    parser.addPositionalArgument(QStringLiteral("project"),
                                 QStringLiteral("A Waymark project file (.waymark)."));
    if (auto code = parseArguments(
            parser, "route",
            QStringLiteral(
                "Plans the fastest route between two POIs over the global topology: the nodes it "
                "passes (start, switching nodes, goal), the local map of each leg with its grid path, "
                "the total length and the expected duration at the departure time (edge-cost "
                "schedules apply). Exit 0 with a route, 1 when there is none (the reason is printed)."),
            args, 1))
        return *code;
    if (!parser.isSet(from) || !parser.isSet(to)) {
        err() << "waymark route: --from <POI> and --to <POI> are required\n";
        return UsageOrIo;
    }
    const auto options = topologyOptions.read(parser, "route");
    if (!options)
        return UsageOrIo;

    const QDateTime now = QDateTime::currentDateTime();
    int departureDay = now.date().dayOfWeek();
    if (parser.isSet(day)) {
        const auto d = dayFromString(parser.value(day));
        if (!d) {
            err() << "waymark route: --day: expected mon, tue, wed, thu, fri, sat or sun, got '"
                  << parser.value(day) << "'\n";
            return UsageOrIo;
        }
        departureDay = *d;
    }
    int hour = now.time().hour(), minute = now.time().minute();
    if (parser.isSet(at)) {
        static const QRegularExpression pattern(QStringLiteral("^(\\d{1,2}):(\\d{2})$"));
        const auto match = pattern.match(parser.value(at));
        hour = match.captured(1).toInt();
        minute = match.captured(2).toInt();
        if (!match.hasMatch() || hour > 23 || minute > 59) {
            err() << "waymark route: --at: expected a time of day HH:MM, got '" << parser.value(at) << "'\n";
            return UsageOrIo;
        }
    }
    const WeekTime departure = weekTime(departureDay, hour, minute);

    int exitCode = Success;
    auto loaded = loadProject("route", parser.positionalArguments().first(), exitCode);
    if (!loaded)
        return exitCode;
    for (const Error& e : loaded->mapErrors)
        err() << "waymark route: warning: " << e.toString() << '\n';
    const Project& project = loaded->project;
    const Poi* start = findPoi(project, parser.value(from));
    const Poi* goal = findPoi(project, parser.value(to));
    for (const auto& [poi, name] : {std::pair{start, parser.value(from)}, std::pair{goal, parser.value(to)}})
        if (!poi) {
            err() << "waymark route: the project has no POI named or with id “" << name << "”\n";
            return Failed;
        }

    TopologyBuilder builder(options->first);
    const Topology topology = builder.build(project);
    const Router router(topology, project.schedules, options->second);
    const auto route = router.route(start->id, goal->id, departure);
    if (!route) {
        err() << "waymark route: " << route.error().message << '\n';
        return Failed;
    }
    const Route& r = route.value();
    if (parser.isSet(images)) {
        const QDir dir(parser.value(images));
        if (!QDir().mkpath(dir.path())) {
            err() << "waymark route: cannot create " << dir.path() << '\n';
            return UsageOrIo;
        }
        for (std::size_t i = 0; i < r.legs.size(); ++i) {
            const RouteLeg& leg = r.legs[i];
            const LocalMap* map = project.find<LocalMap>(leg.mapId);
            if (leg.kind != RouteLeg::Kind::Local || !map || !map->grid)
                continue;
            const QString file = dir.filePath(QStringLiteral("leg-%1-%2.png").arg(i + 1).arg(leg.mapId));
            QSaveFile out(file);
            if (!out.open(QIODevice::WriteOnly) || !renderRouteLeg(project, *map, leg).save(&out, "PNG") ||
                !out.commit()) {
                err() << "waymark route: cannot write " << file << '\n';
                return UsageOrIo;
            }
        }
    }
    if (parser.isSet(json)) {
        out() << QJsonDocument(routeToJson(r)).toJson(QJsonDocument::Indented);
        return Success;
    }
    out() << start->name << " → " << goal->name << ", leaving " << formatWeekTime(r.departure) << '\n';
    int step = 0, maps = 0, switches = 0;
    for (const RouteLeg& leg : r.legs) {
        QString where;
        if (leg.kind == RouteLeg::Kind::Local) {
            const LocalMap* m = project.find<LocalMap>(leg.mapId);
            where = QStringLiteral("%1 (%2)").arg(m ? m->name : leg.mapId, leg.mapId);
            ++maps;
        } else {
            const Connector* c = project.find<Connector>(leg.connectorId);
            where = QStringLiteral("%1 (%2)").arg(c ? c->name : leg.connectorId, leg.connectorId);
        }
        out() << QStringLiteral("  %1. %2: %3 → %4, %5, %6\n")
                     .arg(++step)
                     .arg(where, nodeName(project, leg.fromId), nodeName(project, leg.toId),
                          QStringLiteral("%1 m").arg(leg.lengthM, 0, 'f', 1), duration(leg.durationS));
    }
    for (const RouteNode& n : r.nodes)
        switches += n.kind == TopologyNode::Kind::SwitchingNode;
    out() << QStringLiteral("total %1 m, %2 (arrives %3); %4 switching node(s), %5 local map leg(s)\n")
                 .arg(r.lengthM, 0, 'f', 1)
                 .arg(duration(r.durationS), formatWeekTime(r.departure + r.durationS))
                 .arg(switches)
                 .arg(maps);
    return Success;
}

} // namespace waymark::cli
