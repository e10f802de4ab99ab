#include "cli.h"
#include "cli_support.h"
#include "commands.h"

#include "io/live/live_link.h"
#include "io/project_file.h"

#include <QEventLoop>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTimer>

namespace waymark::cli {

namespace {

std::optional<std::pair<QString, int>> hostPort(const QString& text) {
    const int colon = int(text.lastIndexOf(QLatin1Char(':')));
    bool ok = false;
    const int port = colon > 0 ? text.mid(colon + 1).toInt(&ok) : 0;
    if (!ok || port <= 0 || port > 65535)
        return std::nullopt;
    return std::make_pair(text.left(colon), port);
}

QJsonObject robotJson(const FleetModel& fleet, const RobotStatus& r) {
    QJsonArray errors;
    for (const RobotError& e : r.errors)
        errors.append(
            QJsonObject{{QStringLiteral("errorType"), e.type},
                        {QStringLiteral("errorLevel"),
                         e.level == ErrorLevel::Fatal ? QStringLiteral("FATAL") : QStringLiteral("WARNING")},
                        {QStringLiteral("errorDescription"), e.description}});
    const auto json = [](const std::optional<double>& v) { return v ? QJsonValue(*v) : QJsonValue(); };
    QJsonObject o{{QStringLiteral("manufacturer"), r.key.manufacturer},
                  {QStringLiteral("serialNumber"), r.key.serialNumber},
                  {QStringLiteral("connectionState"), r.connection ? toString(*r.connection) : QJsonValue()},
                  {QStringLiteral("mapId"), r.position ? QJsonValue(r.position->mapId) : QJsonValue()},
                  {QStringLiteral("x"), r.position ? QJsonValue(r.position->x) : QJsonValue()},
                  {QStringLiteral("y"), r.position ? QJsonValue(r.position->y) : QJsonValue()},
                  {QStringLiteral("theta"), r.position ? QJsonValue(r.position->theta) : QJsonValue()},
                  {QStringLiteral("batteryCharge"), json(r.batteryCharge)},
                  {QStringLiteral("driving"), r.driving},
                  {QStringLiteral("errors"), errors},
                  {QStringLiteral("lastSeen"),
                   QDateTime::fromMSecsSinceEpoch(r.lastMessageMs, Qt::UTC).toString(Qt::ISODateWithMs)},
                  {QStringLiteral("stale"), fleet.liveness(r) != Liveness::Live},
                  {QStringLiteral("messages"), r.messages}};
    if (r.position) {
        o.insert(QStringLiteral("floor"),
                 fleet.floorOf(r).isEmpty() ? QJsonValue() : QJsonValue(fleet.floorOf(r)));
        o.insert(QStringLiteral("unknownMap"), fleet.isUnknownMap(r.position->mapId));
    }
    return o;
}

} // namespace

int runMonitor(const QStringList& args) {
    QCommandLineParser parser;
    const QCommandLineOption mqtt(QStringLiteral("mqtt"), QStringLiteral("Subscribe on this MQTT broker."),
                                  QStringLiteral("host:port"));
    const QCommandLineOption listen(QStringLiteral("listen"),
                                    QStringLiteral("Listen for the embedded socket link on this port."),
                                    QStringLiteral("port"));
    const QCommandLineOption address(QStringLiteral("address"),
                                     QStringLiteral("Address to listen on (default 127.0.0.1)."),
                                     QStringLiteral("ip"), QStringLiteral("127.0.0.1"));
    const QCommandLineOption token(QStringLiteral("token"),
                                   QStringLiteral("Token robots must present (required off loopback)."),
                                   QStringLiteral("token"));
    const QCommandLineOption duration(QStringLiteral("duration"), QStringLiteral("Seconds to watch."),
                                      QStringLiteral("s"));
    const QCommandLineOption project(QStringLiteral("project"),
                                     QStringLiteral("A project: robots' floors and unknown maps."),
                                     QStringLiteral("project"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON."));
    const QCommandLineOption interfaceName(QStringLiteral("interface"),
                                           QStringLiteral("Topic interface name."), QStringLiteral("name"),
                                           QStringLiteral("uagv"));
    const QCommandLineOption username(QStringLiteral("username"), QStringLiteral("MQTT user name."),
                                      QStringLiteral("user"));
    const QCommandLineOption password(QStringLiteral("password"), QStringLiteral("MQTT password."),
                                      QStringLiteral("password"));
    const QCommandLineOption caFile(QStringLiteral("ca-file"),
                                    QStringLiteral("CA certificate: connect with TLS."),
                                    QStringLiteral("file"));
    const QCommandLineOption clientId(QStringLiteral("client-id"), QStringLiteral("MQTT client id."),
                                      QStringLiteral("id"));
    const QCommandLineOption staleAfter(QStringLiteral("stale-after"),
                                        QStringLiteral("Seconds of silence before a robot is stale."),
                                        QStringLiteral("s"), QStringLiteral("2"));
    parser.addOptions({mqtt, listen, address, token, duration, project, json, interfaceName, username,
                       password, caFile, clientId, staleAfter});
    if (auto code = parseArguments(
            parser, "monitor",
            QStringLiteral("Watches a fleet over VDA 5050 for a while and prints every robot seen with "
                           "its last state, and the counts of messages received, rejected and dropped."),
            args, 0))
        return *code;
    bool ok = false;
    const double seconds = parser.value(duration).toDouble(&ok);
    if (!parser.isSet(duration) || !ok || seconds <= 0) {
        err() << "waymark monitor: --duration <seconds> is required\n";
        return UsageOrIo;
    }
    if (parser.isSet(mqtt) == parser.isSet(listen)) {
        err() << "waymark monitor: give either --mqtt HOST:PORT or --listen PORT\n";
        return UsageOrIo;
    }

    FleetModel fleet;
    fleet.setStaleAfterMs(qint64(parser.value(staleAfter).toDouble() * 1000));
    if (parser.isSet(project)) {
        int exitCode = Success;
        auto loaded = loadProject("monitor", parser.value(project), exitCode);
        if (!loaded)
            return exitCode;
        QHash<QString, QString> floors;
        for (const LocalMap& m : loaded->project.maps)
            floors.insert(m.id, m.floorId);
        fleet.setMapFloors(floors);
    }
    IngestOptions options;
    options.scheme.interfaceName = parser.value(interfaceName);
    LiveLink link(fleet);
    if (parser.isSet(mqtt)) {
        const auto endpoint = hostPort(parser.value(mqtt));
        if (!endpoint) {
            err() << "waymark monitor: --mqtt expects host:port, got '" << parser.value(mqtt) << "'\n";
            return UsageOrIo;
        }
        MqttSettings settings;
        settings.host = endpoint->first;
        settings.port = endpoint->second;
        settings.username = parser.value(username);
        settings.password = parser.value(password);
        settings.caFile = parser.value(caFile);
        settings.clientId = parser.value(clientId);
        // A monitor only listens in: no persistent session left behind on the broker.
        settings.persistentSession = false;
        if (Status s = link.connectMqtt(settings, options)) {
            printError("monitor", *s);
            return UsageOrIo;
        }
    } else {
        LinkServerSettings settings;
        settings.port = quint16(parser.value(listen).toUInt(&ok));
        settings.address = QHostAddress(parser.value(address));
        settings.token = parser.value(token);
        if (!ok || settings.address.isNull()) {
            err() << "waymark monitor: --listen expects a port and --address an IP address\n";
            return UsageOrIo;
        }
        if (Status s = link.listen(settings, options)) {
            printError("monitor", *s);
            return UsageOrIo;
        }
    }

    bool everConnected = false;
    QEventLoop loop;
    QTimer poll;
    poll.setInterval(100);
    QObject::connect(&poll, &QTimer::timeout, [&] {
        for (LinkStatus* s : link.statuses())
            everConnected = everConnected || s->state() == LinkStatus::State::Connected;
    });
    poll.start();
    QTimer::singleShot(int(seconds * 1000), &loop, &QEventLoop::quit);
    loop.exec();
    for (LinkStatus* s : link.statuses())
        everConnected = everConnected || s->state() == LinkStatus::State::Connected;

    const std::vector<RobotStatus> robots = fleet.snapshot();
    const MessageCounts counts = fleet.counts();
    QJsonArray problems;
    for (LinkStatus* s : link.statuses())
        for (const LinkStatus::Problem& p : s->problems())
            problems.append(QJsonObject{{QStringLiteral("message"), p.message},
                                        {QStringLiteral("hint"), p.hint},
                                        {QStringLiteral("count"), p.count}});
    if (parser.isSet(json)) {
        QJsonArray list;
        for (const RobotStatus& r : robots)
            list.append(robotJson(fleet, r));
        out() << QJsonDocument(QJsonObject{{QStringLiteral("robots"), list},
                                           {QStringLiteral("messages"),
                                            QJsonObject{{QStringLiteral("received"), counts.received},
                                                        {QStringLiteral("rejected"), counts.rejected},
                                                        {QStringLiteral("dropped"), counts.dropped},
                                                        {QStringLiteral("excess"), counts.excess}}},
                                           {QStringLiteral("problems"), problems}})
                     .toJson(QJsonDocument::Indented);
    } else {
        for (const RobotStatus& r : robots) {
            out() << r.key.toString() << ": "
                  << (r.connection ? toString(*r.connection) : QStringLiteral("?"));
            if (r.position)
                out() << ", " << r.position->mapId << " (" << QString::number(r.position->x, 'f', 2) << ", "
                      << QString::number(r.position->y, 'f', 2) << ")";
            if (r.batteryCharge)
                out() << ", battery " << QString::number(*r.batteryCharge, 'f', 0) << " %";
            out() << (r.driving ? ", driving" : "") << (fleet.liveness(r) != Liveness::Live ? ", stale" : "")
                  << '\n';
        }
        out() << robots.size() << " robot(s); messages received " << counts.received << ", rejected "
              << counts.rejected << ", dropped " << counts.dropped << ", from robots over the limits "
              << counts.excess << '\n';
        for (const QJsonValue& p : problems)
            out() << "problem: " << p.toObject().value(QStringLiteral("message")).toString() << '\n';
    }
    if (!everConnected) {
        for (LinkStatus* s : link.statuses())
            err() << "waymark monitor: " << s->name() << " never connected: " << s->detail() << '\n';
        return UsageOrIo;
    }
    return Success;
}

} // namespace waymark::cli
