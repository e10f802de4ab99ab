// waymark-sim: a fleet of simulated robots that drive between the POIs of a project and speak VDA 5050
// over MQTT or the embedded socket link.
#include "sim_runner.h"

#include "io/project_file.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QDateTime>
#include <QFileInfo>
#include <QRegularExpression>
#include <QTimer>
#include <QUrl>

#include <atomic>
#include <csignal>
#include <cstdio>

using namespace waymark;
using namespace waymark::sim;

namespace {

enum ExitCode { Success = 0, Failed = 1, UsageOrIo = 2 };

std::atomic<bool> g_stopRequested{false};

extern "C" void onStopSignal(int) {
    g_stopRequested = true;
}

void say(const QString& message) {
    std::fprintf(stderr, "waymark-sim: %s\n", qPrintable(message));
}

int usage(const QString& message) {
    say(message + QStringLiteral("\n(see waymark-sim --help)"));
    return UsageOrIo;
}

std::optional<std::pair<QString, int>> hostPort(const QString& text) {
    const int colon = int(text.lastIndexOf(QLatin1Char(':')));
    bool ok = false;
    const int port = colon > 0 ? text.mid(colon + 1).toInt(&ok) : 0;
    if (!ok || port <= 0 || port > 65535)
        return std::nullopt;
    return std::make_pair(text.left(colon), port);
}

/// A number option within [min, max]; nullopt (after saying why) when it is not.
std::optional<double> number(const QCommandLineParser& parser, const QCommandLineOption& option, double min,
                             double max) {
    bool ok = false;
    const double v = parser.value(option).toDouble(&ok);
    if (!ok || !(v >= min && v <= max)) {
        say(QStringLiteral("--%1: expected a number from %2 to %3, got '%4'")
                .arg(option.names().first())
                .arg(min)
                .arg(max)
                .arg(parser.value(option)));
        return std::nullopt;
    }
    return v;
}

} // namespace

int main(int argc, char** argv) {
    // From the start: a stop asked for while the project loads ends the run as soon as it begins.
    std::signal(SIGINT, onStopSignal);
    std::signal(SIGTERM, onStopSignal);
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("waymark-sim"));
    QCoreApplication::setApplicationVersion(QStringLiteral(WAYMARK_VERSION));
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Simulates a fleet of robots that drive between random POIs of a Waymark project along the grid "
        "paths of its topology (switching maps at switching nodes, changing floors by connectors), with "
        "battery drain, charging and the occasional error, and publishes VDA 5050 2.0 connection, state and "
        "visualization messages over MQTT or the embedded socket link. The robots accept orders.\n"
        "Exit codes: 0 success, 1 the project gives the robots nowhere to go, 2 usage or I/O error (also a "
        "transport that never connected)."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption project(
        QStringLiteral("project"), QStringLiteral("The Waymark project (.waymark)."), QStringLiteral("file"));
    const QCommandLineOption robots(QStringLiteral("robots"), QStringLiteral("How many robots (default 3)."),
                                    QStringLiteral("n"), QStringLiteral("3"));
    const QCommandLineOption speed(QStringLiteral("speed"), QStringLiteral("Driving speed (default 0.8)."),
                                   QStringLiteral("m/s"), QStringLiteral("0.8"));
    const QCommandLineOption rate(QStringLiteral("rate"),
                                  QStringLiteral("visualization messages per second and robot (default 10)."),
                                  QStringLiteral("hz"), QStringLiteral("10"));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Random seed (default 1)."),
                                  QStringLiteral("n"), QStringLiteral("1"));
    const QCommandLineOption manufacturer(QStringLiteral("manufacturer"),
                                          QStringLiteral("The robots' manufacturer (default waymark-sim)."),
                                          QStringLiteral("name"), QStringLiteral("waymark-sim"));
    const QCommandLineOption interfaceName(QStringLiteral("interface"),
                                           QStringLiteral("Topic interface name (default uagv)."),
                                           QStringLiteral("name"), QStringLiteral("uagv"));
    const QCommandLineOption mqtt(QStringLiteral("mqtt"), QStringLiteral("Publish to this MQTT broker."),
                                  QStringLiteral("host:port"));
    const QCommandLineOption gateway(
        QStringLiteral("gateway"),
        QStringLiteral("MQTT: one connection for all robots (a fleet gateway) instead of one per robot; for "
                       "large fleets. Its last will is the gateway's own CONNECTIONBROKEN."));
    const QCommandLineOption username(QStringLiteral("username"), QStringLiteral("MQTT user name."),
                                      QStringLiteral("user"));
    const QCommandLineOption password(QStringLiteral("password"), QStringLiteral("MQTT password."),
                                      QStringLiteral("password"));
    const QCommandLineOption caFile(QStringLiteral("ca-file"),
                                    QStringLiteral("CA certificate: MQTT over TLS."), QStringLiteral("file"));
    const QCommandLineOption clientId(QStringLiteral("client-id"),
                                      QStringLiteral("MQTT client id prefix (default: the manufacturer)."),
                                      QStringLiteral("id"));
    const QCommandLineOption link(QStringLiteral("link"),
                                  QStringLiteral("Connect to Waymark's embedded socket link."),
                                  QStringLiteral("ws://host:port[/?token=...]"));
    const QCommandLineOption duration(QStringLiteral("duration"),
                                      QStringLiteral("Stop after this many simulated seconds (default: run "
                                                     "until interrupted)."),
                                      QStringLiteral("s"));
    const QCommandLineOption record(
        QStringLiteral("record"),
        QStringLiteral("Write every message as a JSON line {t_ms, topic, message}."), QStringLiteral("file"));
    const QCommandLineOption timeScale(QStringLiteral("time-scale"),
                                       QStringLiteral("Simulated seconds per real second (default 1)."),
                                       QStringLiteral("x"), QStringLiteral("1"));
    const QCommandLineOption day(
        QStringLiteral("day"), QStringLiteral("Simulated weekday at the start: mon ... sun (default today)."),
        QStringLiteral("day"));
    const QCommandLineOption at(QStringLiteral("at"),
                                QStringLiteral("Simulated time of day at the start (default now)."),
                                QStringLiteral("HH:MM"));
    const QCommandLineOption errorRate(
        QStringLiteral("error-rate"),
        QStringLiteral("How often errors occur, 0 = never (default 1: a WARNING "
                       "every 2.5 min, a FATAL every 30 min per robot)."),
        QStringLiteral("x"), QStringLiteral("1"));
    const QCommandLineOption drain(QStringLiteral("battery-drain"),
                                   QStringLiteral("Battery percent per minute of driving (default 0.5)."),
                                   QStringLiteral("pct"), QStringLiteral("0.5"));
    parser.addOptions({project,  robots,  speed,     rate,     seed,   manufacturer, interfaceName,
                       mqtt,     gateway, username,  password, caFile, clientId,     link,
                       duration, record,  timeScale, day,      at,     errorRate,    drain});
    if (!parser.parse(app.arguments()))
        return usage(parser.errorText());
    if (parser.isSet(QStringLiteral("help"))) {
        std::fputs(qPrintable(parser.helpText()), stdout);
        return Success;
    }
    if (parser.isSet(QStringLiteral("version"))) {
        std::printf("waymark-sim %s\n", WAYMARK_VERSION);
        return Success;
    }
    if (!parser.positionalArguments().isEmpty())
        return usage(QStringLiteral("unexpected argument '%1'").arg(parser.positionalArguments().first()));
    if (!parser.isSet(project))
        return usage(QStringLiteral("--project <file> is required"));
    if (parser.isSet(mqtt) && parser.isSet(link))
        return usage(QStringLiteral("give --mqtt or --link, not both"));
    if (!parser.isSet(mqtt) && !parser.isSet(link) && !parser.isSet(record))
        return usage(
            QStringLiteral("give --mqtt HOST:PORT or --link ws://HOST:PORT (or --record FILE alone)"));
    if (parser.isSet(gateway) && !parser.isSet(mqtt))
        return usage(QStringLiteral("--gateway is about MQTT connections; it needs --mqtt"));

    FleetSimOptions options;
    const auto n = number(parser, robots, 1, 100000);
    const auto v = number(parser, speed, 0.05, 5);
    const auto hz = number(parser, rate, 0.1, 100);
    const auto scale = number(parser, timeScale, 0.01, 1000);
    const auto errors = number(parser, errorRate, 0, 1000);
    const auto drainRate = number(parser, drain, 0, 100);
    const auto seconds =
        parser.isSet(duration) ? number(parser, duration, 0.01, 1e9) : std::optional<double>(0);
    bool seedOk = false;
    options.seed = parser.value(seed).toULongLong(&seedOk);
    if (!n || !v || !hz || !scale || !errors || !drainRate || !seconds)
        return UsageOrIo;
    if (!seedOk)
        return usage(QStringLiteral("--seed: expected a whole number, got '%1'").arg(parser.value(seed)));
    if (parser.value(manufacturer).isEmpty() ||
        parser.value(manufacturer).contains(QRegularExpression(QStringLiteral("[/+#]"))))
        return usage(QStringLiteral("--manufacturer: a name without '/', '+' or '#' is needed"));
    options.robots = int(*n);
    options.speedMps = *v;
    options.visualizationHz = *hz;
    options.manufacturer = parser.value(manufacturer);
    options.scheme.interfaceName = parser.value(interfaceName);
    options.behaviour.errorRate = *errors;
    options.behaviour.drainDrivingPerMin = *drainRate;
    options.behaviour.drainIdlePerMin = *drainRate / 5.0;

    const QDateTime now = QDateTime::currentDateTime();
    int startDay = now.date().dayOfWeek(), hour = now.time().hour(), minute = now.time().minute();
    if (parser.isSet(day)) {
        const auto d = dayFromString(parser.value(day));
        if (!d)
            return usage(QStringLiteral("--day: expected mon, tue, wed, thu, fri, sat or sun, got '%1'")
                             .arg(parser.value(day)));
        startDay = *d;
    }
    if (parser.isSet(at)) {
        static const QRegularExpression pattern(QStringLiteral("^(\\d{1,2}):(\\d{2})$"));
        const auto match = pattern.match(parser.value(at));
        hour = match.captured(1).toInt();
        minute = match.captured(2).toInt();
        if (!match.hasMatch() || hour > 23 || minute > 59)
            return usage(
                QStringLiteral("--at: expected a time of day HH:MM, got '%1'").arg(parser.value(at)));
    }
    options.start = weekTime(startDay, hour, minute);

    std::optional<MqttSettings> mqttSettings;
    if (parser.isSet(mqtt)) {
        const auto endpoint = hostPort(parser.value(mqtt));
        if (!endpoint || endpoint->first.isEmpty())
            return usage(QStringLiteral("--mqtt expects host:port, got '%1'").arg(parser.value(mqtt)));
        MqttSettings settings;
        settings.host = endpoint->first;
        settings.port = endpoint->second;
        settings.username = parser.value(username);
        settings.password = parser.value(password);
        settings.caFile = parser.value(caFile);
        settings.clientId = parser.value(clientId);
        settings.reconnectMaxS = 10;
        mqttSettings = settings;
    }
    const QUrl linkUrl(parser.value(link));
    if (parser.isSet(link) && (!linkUrl.isValid() || linkUrl.scheme() != QLatin1String("ws") ||
                               linkUrl.host().isEmpty() || linkUrl.port() <= 0))
        return usage(
            QStringLiteral("--link expects ws://HOST:PORT[/?token=...], got '%1'").arg(parser.value(link)));

    const QString projectPath = parser.value(project);
    if (!QFileInfo(projectPath).isFile()) {
        say(QStringLiteral("%1: no such file").arg(projectPath));
        return UsageOrIo;
    }
    auto read = readProjectFile(projectPath);
    if (!read) {
        say(read.error().toString());
        return read.error().ioFailure ? UsageOrIo : Failed;
    }
    Project p = std::move(read).value();
    for (const Error& e : loadProjectMaps(p, projectPath))
        say(QStringLiteral("warning: %1 (the robots stay off that map)").arg(e.toString()));
    const QString projectName = p.name;
    const std::size_t maps = p.maps.size();
    auto created = FleetSimulator::create(std::move(p), options);
    if (!created) {
        say(QStringLiteral("%1: %2").arg(projectPath, created.error().toString()));
        return Failed;
    }
    FleetSimulator& simulator = *created.value();

    SimRunner runner(simulator);
    runner.setTimeScale(*scale);
    if (parser.isSet(duration))
        runner.setDuration(*seconds);
    if (mqttSettings)
        runner.setTransport(
            std::make_unique<MqttSimTransport>(simulator, *mqttSettings, parser.isSet(gateway)));
    else if (parser.isSet(link))
        runner.setTransport(std::make_unique<LinkSimTransport>(simulator, linkUrl));
    if (parser.isSet(record))
        if (Status s = runner.setRecording(parser.value(record))) {
            say(s->toString());
            return UsageOrIo;
        }
    QObject::connect(&runner, &SimRunner::problem, [](const QString& text) { say(text); });
    QObject::connect(&runner, &SimRunner::finished, &app, &QCoreApplication::quit, Qt::QueuedConnection);

    QTimer signalPoll;
    QObject::connect(&signalPoll, &QTimer::timeout, [&] {
        if (g_stopRequested)
            runner.stop();
    });
    signalPoll.start(50);

    say(QStringLiteral("%1 robot(s) of %2 on the %3 map(s) of “%4”, %5, starting %6%7")
            .arg(options.robots)
            .arg(options.manufacturer)
            .arg(maps)
            .arg(projectName,
                 runner.transport() ? runner.transport()->describe() : QStringLiteral("recording only"),
                 formatWeekTime(options.start),
                 *scale != 1.0 ? QStringLiteral(", %1× real time").arg(*scale) : QString()));
    if (Status s = runner.start()) {
        say(s->toString());
        return UsageOrIo;
    }
    app.exec();

    const FleetSimulator::Counts& counts = simulator.counts();
    std::printf("waymark-sim: %.1f s simulated; %lld connection, %lld state, %lld visualization message(s)",
                simulator.simSeconds(), counts.connection, counts.state, counts.visualization);
    if (runner.transport())
        std::printf(", %lld of them not sent while disconnected", runner.notHandedOn());
    std::printf("; %lld order(s) received\n", counts.ordersReceived);
    if (runner.transport() && !runner.transport()->everConnected()) {
        say(QStringLiteral("%1 never connected").arg(runner.transport()->describe()));
        return UsageOrIo;
    }
    return Success;
}
