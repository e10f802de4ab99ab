// waymark-sim end to end, the way users run it: through a real Mosquitto broker and through the embedded
// socket link into the fleet model, with `waymark monitor`, orders sent with LiveLink::sendOrder, kills
// and bad input.
#include "sim_test_support.h"

#include "support/mosquitto_broker.h"
#include "support/test_files.h"

#include "io/live/live_link.h"
#include "io/live/route_order.h"
#include "model/router.h"
#include "model/topology_builder.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

#include <csignal>

using namespace waymark;
using waymark::test::MosquittoBroker;

namespace {

bool waitFor(const std::function<bool()>& condition, int timeoutMs = 20000) {
    QElapsedTimer timer;
    timer.start();
    while (!condition() && timer.elapsed() < timeoutMs)
        QTest::qWait(20);
    return condition();
}

/// waymark-sim as a child process.
class Sim {
public:
    explicit Sim(const QStringList& args) {
        m_process.start(QStringLiteral(WAYMARK_SIM), args);
        EXPECT_TRUE(m_process.waitForStarted(5000));
    }
    ~Sim() {
        if (m_process.state() != QProcess::NotRunning) {
            m_process.kill();
            m_process.waitForFinished(5000);
        }
    }
    /// Waits for the exit (serving the event loop meanwhile); the exit code, -1 after a crash or timeout.
    int wait(int timeoutMs = 60000) {
        waitFor([&] { return m_process.state() == QProcess::NotRunning; }, timeoutMs);
        if (m_process.state() != QProcess::NotRunning || m_process.exitStatus() != QProcess::NormalExit)
            return -1;
        return m_process.exitCode();
    }
    void signal(int sig) { ::kill(pid_t(m_process.processId()), sig); }
    QString errors() { return QString::fromUtf8(m_process.readAllStandardError()); }
    QString output() { return QString::fromUtf8(m_process.readAllStandardOutput()); }

private:
    QProcess m_process;
};

struct SimRun {
    int exitCode = -1;
    QString out;
    QString err;
};

SimRun runSim(const QStringList& args) {
    QProcess p;
    p.start(QStringLiteral(WAYMARK_SIM), args);
    if (!p.waitForFinished(60000) || p.exitStatus() != QProcess::NormalExit)
        return {};
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

QStringList simArgs(const QStringList& more) {
    return QStringList{QStringLiteral("--project"), test::demoProjectPath(), QStringLiteral("--day"),
                       QStringLiteral("tue"),       QStringLiteral("--at"),  QStringLiteral("11:00")} +
           more;
}

MqttSettings mqttSettingsFor(const MosquittoBroker& broker, const QString& clientId) {
    MqttSettings s;
    s.host = QStringLiteral("127.0.0.1");
    s.port = broker.port();
    s.clientId = clientId;
    s.persistentSession = false;
    s.reconnectMinS = 1;
    s.reconnectMaxS = 1;
    return s;
}

RobotKey robotKey(int n) {
    return {QStringLiteral("waymark-sim"), QStringLiteral("robot-%1").arg(n)};
}

/// Four fast robots for 150 simulated seconds (15 s of wall time), draining fast enough to see it.
QStringList liveFleetRun() {
    return {QStringLiteral("--robots"),        QStringLiteral("4"),
            QStringLiteral("--speed"),         QStringLiteral("2"),
            QStringLiteral("--rate"),          QStringLiteral("2"),
            QStringLiteral("--time-scale"),    QStringLiteral("10"),
            QStringLiteral("--duration"),      QStringLiteral("150"),
            QStringLiteral("--seed"),          QStringLiteral("3"),
            QStringLiteral("--battery-drain"), QStringLiteral("2")};
}

/// Listens on a free loopback port: the URL for `waymark-sim --link`, empty when it cannot listen.
QString listenOnAnyPort(LiveLink& link) {
    LinkServerSettings settings;
    settings.port = 0;
    return link.listen(settings) ? QString() : QStringLiteral("ws://127.0.0.1:%1").arg(link.listeningPort());
}

/// What the fleet model saw of the simulated robots while they ran: they all appear, on the project's
/// maps only, change maps only at switching nodes (or through the elevator), and their batteries drain.
void expectLiveFleet(FleetModel& fleet, Sim& sim, int robots) {
    const Project project = test::loadDemoProject();
    QSet<QString> mapIds;
    for (const LocalMap& m : project.maps)
        mapIds.insert(m.id);
    std::map<QString, double> firstCharge, lastCharge;
    std::map<QString, std::vector<TrailPoint>> trails;
    ASSERT_TRUE(waitFor([&] { return int(fleet.snapshot().size()) == robots; }));
    QElapsedTimer running;
    running.start();
    while (sim.wait(50) < 0 && running.elapsed() < 60000)
        for (const RobotStatus& r : fleet.snapshot()) {
            if (r.batteryCharge) {
                firstCharge.try_emplace(r.key.serialNumber, *r.batteryCharge);
                lastCharge[r.key.serialNumber] = *r.batteryCharge;
            }
            trails[r.key.serialNumber] = {r.trail.begin(), r.trail.end()};
        }
    EXPECT_EQ(sim.wait(), 0) << sim.errors().toStdString();
    // The sign-offs were handed to the transport before the simulator exited; they arrive a little later.
    EXPECT_TRUE(waitFor([&] {
        const auto robots = fleet.snapshot(0);
        return std::all_of(robots.begin(), robots.end(),
                           [](const RobotStatus& r) { return r.connection == ConnectionState::Offline; });
    }));
    const auto robotsSeen = fleet.snapshot();
    ASSERT_EQ(int(robotsSeen.size()), robots);
    int mapChanges = 0;
    for (const RobotStatus& r : robotsSeen) {
        EXPECT_EQ(r.connection, ConnectionState::Offline) << "signed off at the end";
        ASSERT_TRUE(r.position);
        EXPECT_TRUE(mapIds.contains(r.position->mapId));
        EXPECT_LT(lastCharge[r.key.serialNumber], firstCharge[r.key.serialNumber]) << "the battery drains";
        const std::vector<TrailPoint>& trail = trails[r.key.serialNumber];
        ASSERT_GT(trail.size(), 50u);
        for (std::size_t i = 1; i < trail.size(); ++i) {
            EXPECT_TRUE(mapIds.contains(trail[i].mapId)) << trail[i].mapId.toStdString();
            if (trail[i].mapId == trail[i - 1].mapId)
                continue;
            ++mapChanges;
            // At a tag placed on both maps, or from one connector node to another; within a message's
            // worth of driving (2 m/s, a message every half second at the least).
            const auto near = [](const TrailPoint& p, const Pose2D& q) {
                return std::hypot(p.x - q.x, p.y - q.y) < 1.05;
            };
            bool explained = false;
            for (const SwitchingNode& a : project.switchingNodes)
                for (const SwitchingNode& b : project.switchingNodes) {
                    const bool sameTag = a.id == b.id;
                    const bool connector = std::any_of(
                        project.connectors.begin(), project.connectors.end(), [&](const Connector& c) {
                            return c.nodeIds.contains(a.id) && c.nodeIds.contains(b.id) && a.id != b.id;
                        });
                    if ((sameTag || connector) && a.placements.contains(trail[i - 1].mapId) &&
                        b.placements.contains(trail[i].mapId) &&
                        near(trail[i - 1], a.placements.value(trail[i - 1].mapId)) &&
                        near(trail[i], b.placements.value(trail[i].mapId)))
                        explained = true;
                }
            EXPECT_TRUE(explained) << r.key.serialNumber.toStdString() << " jumped from "
                                   << trail[i - 1].mapId.toStdString() << " to "
                                   << trail[i].mapId.toStdString();
        }
    }
    EXPECT_GT(mapChanges, 0);
}

} // namespace

TEST(FleetSimCli, ThroughMosquittoIntoTheFleetModel) {
    MosquittoBroker broker;
    ASSERT_TRUE(broker.start());
    FleetModel fleet;
    LiveLink link(fleet);
    ASSERT_FALSE(link.connectMqtt(mqttSettingsFor(broker, QStringLiteral("sim-test-mqtt"))));
    ASSERT_TRUE(waitFor([&] { return link.statuses().front()->state() == LinkStatus::State::Connected; }));
    Sim sim(simArgs(QStringList{QStringLiteral("--mqtt"), broker.endpoint()} + liveFleetRun()));
    expectLiveFleet(fleet, sim, 4);
    EXPECT_EQ(fleet.counts().rejected, 0);
}

TEST(FleetSimCli, ThroughTheSocketLinkIntoTheFleetModel) {
    FleetModel fleet;
    LiveLink link(fleet);
    const QString url = listenOnAnyPort(link);
    ASSERT_FALSE(url.isEmpty());
    Sim sim(simArgs(QStringList{QStringLiteral("--link"), url} + liveFleetRun()));
    expectLiveFleet(fleet, sim, 4);
    EXPECT_EQ(fleet.counts().rejected, 0);
}

TEST(FleetSimCli, AKilledSimulatorLeavesItsLastWillAStoppedOneSignsOff) {
    MosquittoBroker broker;
    ASSERT_TRUE(broker.start());
    FleetModel fleet;
    LiveLink link(fleet);
    ASSERT_FALSE(link.connectMqtt(mqttSettingsFor(broker, QStringLiteral("sim-test-will"))));
    const auto connectionOf = [&](const RobotKey& key) {
        const auto r = fleet.robot(key);
        return r && r->connection ? std::optional<ConnectionState>(*r->connection) : std::nullopt;
    };
    {
        Sim sim(simArgs(
            {QStringLiteral("--mqtt"), broker.endpoint(), QStringLiteral("--robots"), QStringLiteral("3")}));
        ASSERT_TRUE(waitFor([&] { return connectionOf(robotKey(3)) == ConnectionState::Online; }));
        sim.signal(SIGKILL);
        // One connection per robot, so every robot's own will.
        for (int n = 1; n <= 3; ++n)
            EXPECT_TRUE(waitFor([&] {
                return connectionOf(robotKey(n)) == ConnectionState::ConnectionBroken;
            })) << n;
    }
    {
        Sim sim(simArgs({QStringLiteral("--mqtt"), broker.endpoint(), QStringLiteral("--robots"),
                         QStringLiteral("3"), QStringLiteral("--gateway")}));
        ASSERT_TRUE(waitFor([&] { return connectionOf(robotKey(2)) == ConnectionState::Online; }));
        const RobotKey gateway{QStringLiteral("waymark-sim"), QStringLiteral("gateway")};
        EXPECT_EQ(connectionOf(gateway), ConnectionState::Online);
        sim.signal(SIGKILL);
        EXPECT_TRUE(waitFor([&] { return connectionOf(gateway) == ConnectionState::ConnectionBroken; }));
    }
    {
        const qint64 before = fleet.robot(robotKey(1))->messages;
        Sim sim(simArgs(
            {QStringLiteral("--mqtt"), broker.endpoint(), QStringLiteral("--robots"), QStringLiteral("3")}));
        ASSERT_TRUE(waitFor([&] { return fleet.robot(robotKey(3))->messages > before + 10; }));
        sim.signal(SIGTERM);
        EXPECT_EQ(sim.wait(), 0);
        for (int n = 1; n <= 3; ++n)
            EXPECT_TRUE(waitFor([&] { return connectionOf(robotKey(n)) == ConnectionState::Offline; })) << n;
    }
    // The retained messages tell a newcomer the same.
    FleetModel later;
    LiveLink late(later);
    ASSERT_FALSE(late.connectMqtt(mqttSettingsFor(broker, QStringLiteral("sim-test-later"))));
    EXPECT_TRUE(waitFor([&] {
        const auto r = later.robot(robotKey(2));
        return r && r->connection == ConnectionState::Offline;
    }));
}

TEST(FleetSimCli, KillingTheSocketLinkSimulatorBreaksItsRobots) {
    FleetModel fleet;
    LiveLink link(fleet);
    const QString url = listenOnAnyPort(link);
    ASSERT_FALSE(url.isEmpty());
    Sim sim(simArgs({QStringLiteral("--link"), url, QStringLiteral("--robots"), QStringLiteral("2")}));
    ASSERT_TRUE(waitFor([&] { return fleet.snapshot().size() == 2; }));
    sim.signal(SIGKILL);
    EXPECT_TRUE(waitFor([&] {
        const auto robots = fleet.snapshot();
        return std::all_of(robots.begin(), robots.end(), [](const RobotStatus& r) {
            return r.connection == ConnectionState::ConnectionBroken;
        });
    }));
}

TEST(FleetSimCli, MonitorReportsTheSimulatedFleet) {
    MosquittoBroker broker;
    ASSERT_TRUE(broker.start());
    Sim sim(simArgs({QStringLiteral("--mqtt"), broker.endpoint(), QStringLiteral("--robots"),
                     QStringLiteral("3"), QStringLiteral("--duration"), QStringLiteral("12")}));
    QProcess monitor;
    monitor.start(QStringLiteral(WAYMARK_CLI),
                  {QStringLiteral("monitor"), QStringLiteral("--mqtt"), broker.endpoint(),
                   QStringLiteral("--duration"), QStringLiteral("4"), QStringLiteral("--json"),
                   QStringLiteral("--project"), test::demoProjectPath()});
    ASSERT_TRUE(waitFor([&] { return monitor.state() == QProcess::NotRunning; }, 30000));
    ASSERT_EQ(monitor.exitCode(), 0) << monitor.readAllStandardError().toStdString();
    const QJsonObject o = QJsonDocument::fromJson(monitor.readAllStandardOutput()).object();
    const QJsonArray robots = o.value(QStringLiteral("robots")).toArray();
    ASSERT_EQ(robots.size(), 3);
    const QJsonObject counts = o.value(QStringLiteral("messages")).toObject();
    // 3 robots at 10 Hz for 4 s, and their states.
    EXPECT_GT(counts.value(QStringLiteral("received")).toInt(), 3 * 10 * 3);
    EXPECT_EQ(counts.value(QStringLiteral("rejected")).toInt(), 0);
    EXPECT_EQ(counts.value(QStringLiteral("dropped")).toInt(), 0);
    ASSERT_TRUE(counts.contains(QStringLiteral("excess"))); // robots over the limits on new robots
    EXPECT_EQ(counts.value(QStringLiteral("excess")).toInt(), 0);
    const Project project = test::loadDemoProject();
    for (int i = 0; i < robots.size(); ++i) {
        const QJsonObject r = robots.at(i).toObject();
        for (const char* key : {"manufacturer", "serialNumber", "connectionState", "mapId", "x", "y", "theta",
                                "batteryCharge", "driving", "errors", "lastSeen", "stale"})
            EXPECT_TRUE(r.contains(QLatin1String(key))) << key;
        EXPECT_EQ(r.value(QStringLiteral("manufacturer")).toString(), QStringLiteral("waymark-sim"));
        EXPECT_EQ(r.value(QStringLiteral("serialNumber")).toString(), QStringLiteral("robot-%1").arg(i + 1));
        EXPECT_EQ(r.value(QStringLiteral("connectionState")).toString(), QStringLiteral("ONLINE"));
        EXPECT_TRUE(project.find<LocalMap>(r.value(QStringLiteral("mapId")).toString()));
        EXPECT_GT(r.value(QStringLiteral("batteryCharge")).toDouble(), 0.0);
        EXPECT_FALSE(r.value(QStringLiteral("stale")).toBool());
        EXPECT_TRUE(r.value(QStringLiteral("errors")).isArray());
        EXPECT_TRUE(QDateTime::fromString(r.value(QStringLiteral("lastSeen")).toString(), Qt::ISODateWithMs)
                        .isValid());
    }
    EXPECT_EQ(sim.wait(), 0);
}

namespace {

/// "Send to POI" as the GUI does it: a route from a POI on the robot's map to a POI on the other floor,
/// sent as an order whose nodes are the route's nodes with their positions and map ids.
void expectOrderDriven(FleetModel& fleet, LiveLink& link) {
    const Project project = test::loadDemoProject();
    TopologyBuilder builder;
    const Topology topology = builder.build(project);
    const Router router(topology, project.schedules, RouterOptions{2.0});
    const RobotKey robot = robotKey(1);
    ASSERT_TRUE(waitFor([&] {
        const auto r = fleet.robot(robot);
        return r && r->position && !r->lastNodeId.isEmpty();
    }));
    const RobotStatus status = *fleet.robot(robot);
    const LocalMap* map = project.find<LocalMap>(status.position->mapId);
    ASSERT_TRUE(map);
    const Poi* first = nullptr;
    for (const Poi* p : project.poisOnMap(map->id))
        if (!first || std::hypot(p->pose.x - status.position->x, p->pose.y - status.position->y) <
                          std::hypot(first->pose.x - status.position->x, first->pose.y - status.position->y))
            first = p;
    ASSERT_TRUE(first) << "robot-1 starts at a POI, so on a map with one";
    const Poi* goal =
        project.poiByName(map->floorId == QLatin1String("first") ? QStringLiteral("Goods Reception")
                                                                 : QStringLiteral("Intensive Care Station"));
    const auto route = router.route(first->id, goal->id, weekTime(2, 11, 0));
    ASSERT_TRUE(route) << route.error().message.toStdString();
    // As the editor's "send to POI" does: from where the robot was last seen, along the route.
    const Order order = orderForRoute(robot, *status.position, route.value(), goal->pose.theta,
                                      QStringLiteral("send-to-poi-1"));
    QStringList ids;
    for (const OrderNode& n : order.nodes)
        if (ids.isEmpty() || ids.back() != n.nodeId)
            ids << n.nodeId;
    ASSERT_TRUE(link.sendOrder(order));
    ASSERT_TRUE(
        waitFor([&] { return fleet.robot(robot)->orderId == QLatin1String("send-to-poi-1"); }, 10000));
    QStringList reached;
    ASSERT_TRUE(waitFor(
        [&] {
            const RobotStatus r = *fleet.robot(robot);
            if (r.orderId == QLatin1String("send-to-poi-1") &&
                (reached.isEmpty() || reached.back() != r.lastNodeId))
                reached << r.lastNodeId;
            return r.orderId == QLatin1String("send-to-poi-1") && r.lastNodeId == goal->id;
        },
        60000))
        << reached.join(QLatin1Char(' ')).toStdString();
    // The last node followed the order's nodes in turn (some may pass between two looks).
    int at = 0;
    for (const QString& id : reached) {
        while (at < ids.size() && ids[at] != id)
            ++at;
        EXPECT_LT(at, ids.size()) << id.toStdString() << " is not next among "
                                  << ids.join(QLatin1Char(' ')).toStdString();
    }
    EXPECT_GE(reached.size(), 2);
}

} // namespace

TEST(FleetSimCli, AnOrderSentOverMqttIsDriven) {
    MosquittoBroker broker;
    ASSERT_TRUE(broker.start());
    FleetModel fleet;
    LiveLink link(fleet);
    ASSERT_FALSE(link.connectMqtt(mqttSettingsFor(broker, QStringLiteral("sim-test-order"))));
    ASSERT_TRUE(waitFor([&] { return link.statuses().front()->state() == LinkStatus::State::Connected; }));
    Sim sim(simArgs({QStringLiteral("--mqtt"), broker.endpoint(), QStringLiteral("--robots"),
                     QStringLiteral("2"), QStringLiteral("--speed"), QStringLiteral("2"),
                     QStringLiteral("--rate"), QStringLiteral("2"), QStringLiteral("--time-scale"),
                     QStringLiteral("8"), QStringLiteral("--error-rate"), QStringLiteral("0")}));
    expectOrderDriven(fleet, link);
}

TEST(FleetSimCli, AnOrderSentOverTheSocketLinkIsDriven) {
    FleetModel fleet;
    LiveLink link(fleet);
    const QString url = listenOnAnyPort(link);
    ASSERT_FALSE(url.isEmpty());
    Sim sim(simArgs({QStringLiteral("--link"), url, QStringLiteral("--robots"), QStringLiteral("2"),
                     QStringLiteral("--speed"), QStringLiteral("2"), QStringLiteral("--rate"),
                     QStringLiteral("2"), QStringLiteral("--time-scale"), QStringLiteral("8"),
                     QStringLiteral("--error-rate"), QStringLiteral("0")}));
    expectOrderDriven(fleet, link);
}

TEST(FleetSimCli, TheSameSeedGivesTheSamePositionsAndTheRecordingValidates) {
    QTemporaryDir dir;
    const auto record = [&](const QString& name, const QString& seed) {
        const QString path = dir.filePath(name);
        const SimRun r =
            runSim(simArgs({QStringLiteral("--record"), path, QStringLiteral("--seed"), seed,
                            QStringLiteral("--robots"), QStringLiteral("3"), QStringLiteral("--duration"),
                            QStringLiteral("60"), QStringLiteral("--time-scale"), QStringLiteral("100")}));
        EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
        std::vector<QJsonObject> lines;
        QFile f(path);
        EXPECT_TRUE(f.open(QIODevice::ReadOnly));
        while (!f.atEnd())
            lines.push_back(QJsonDocument::fromJson(f.readLine()).object());
        return lines;
    };
    const auto a = record(QStringLiteral("a.jsonl"), QStringLiteral("11")),
               b = record(QStringLiteral("b.jsonl"), QStringLiteral("11")),
               c = record(QStringLiteral("c.jsonl"), QStringLiteral("12"));
    const auto positions = [](const std::vector<QJsonObject>& lines) {
        QStringList out;
        for (const QJsonObject& l : lines)
            if (l.value(QStringLiteral("topic")).toString().endsWith(QLatin1String("/visualization")))
                out << l.value(QStringLiteral("topic")).toString() + QLatin1Char(' ') +
                           QString::fromUtf8(QJsonDocument(l.value(QStringLiteral("message"))
                                                               .toObject()
                                                               .value(QStringLiteral("agvPosition"))
                                                               .toObject())
                                                 .toJson(QJsonDocument::Compact));
        return out.mid(0, 1000);
    };
    ASSERT_EQ(positions(a).size(), 1000);
    EXPECT_EQ(positions(a), positions(b));
    EXPECT_NE(positions(a), positions(c));

    // The recording: {t_ms, topic, message} per line, in time order, every message valid.
    QHash<QString, QByteArray> byTopic;
    qint64 lastMs = 0;
    for (const QJsonObject& l : a) {
        ASSERT_TRUE(l.value(QStringLiteral("t_ms")).isDouble());
        const qint64 t = qint64(l.value(QStringLiteral("t_ms")).toDouble());
        EXPECT_GE(t, lastMs);
        lastMs = t;
        const QString topic = l.value(QStringLiteral("topic")).toString().section(QLatin1Char('/'), -1);
        byTopic[topic] +=
            QJsonDocument(l.value(QStringLiteral("message")).toObject()).toJson(QJsonDocument::Compact) +
            '\n';
    }
    EXPECT_GE(lastMs, 59990);
    ASSERT_EQ(byTopic.size(), 3);
    for (auto it = byTopic.begin(); it != byTopic.end(); ++it) {
        const QString file = dir.filePath(it.key() + QStringLiteral(".jsonl"));
        test::writeFile(file, it.value());
        EXPECT_EQ(test::validateWithJsonSchema(QStringLiteral("v2.0.0"), it.key(), file), QString());
    }
}

TEST(FleetSimCli, BadInputIsRefusedWithTheUsualExitCodes) {
    QTemporaryDir dir;
    EXPECT_EQ(runSim({QStringLiteral("--help")}).exitCode, 0);
    const SimRun noProject = runSim({QStringLiteral("--record"), dir.filePath(QStringLiteral("x"))});
    EXPECT_EQ(noProject.exitCode, 2);
    EXPECT_TRUE(noProject.err.contains(QStringLiteral("--project"))) << noProject.err.toStdString();
    const SimRun missing = runSim({QStringLiteral("--project"), dir.filePath(QStringLiteral("none.waymark")),
                                   QStringLiteral("--record"), dir.filePath(QStringLiteral("x"))});
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_TRUE(missing.err.contains(QStringLiteral("no such file")));

    test::writeFile(dir.filePath(QStringLiteral("broken.waymark")), "{ not json");
    EXPECT_EQ(runSim({QStringLiteral("--project"), dir.filePath(QStringLiteral("broken.waymark")),
                      QStringLiteral("--record"), dir.filePath(QStringLiteral("x"))})
                  .exitCode,
              1);
    QJsonObject demo = QJsonDocument::fromJson(test::readFile(test::demoProjectPath())).object();
    demo.insert(QStringLiteral("pois"), QJsonArray());
    test::writeFile(dir.filePath(QStringLiteral("empty.waymark")), QJsonDocument(demo).toJson());
    const SimRun empty = runSim({QStringLiteral("--project"), dir.filePath(QStringLiteral("empty.waymark")),
                                 QStringLiteral("--record"), dir.filePath(QStringLiteral("x"))});
    EXPECT_EQ(empty.exitCode, 1);
    EXPECT_TRUE(empty.err.contains(QStringLiteral("no POI"))) << empty.err.toStdString();

    for (const QStringList& args :
         {QStringList{QStringLiteral("--mqtt"), QStringLiteral("nohost")},
          {QStringLiteral("--mqtt"), QStringLiteral("127.0.0.1:0")},
          {QStringLiteral("--mqtt"), QStringLiteral(":1883")},
          {QStringLiteral("--mqtt"), QStringLiteral("127.0.0.1:1883"), QStringLiteral("--link"),
           QStringLiteral("ws://127.0.0.1:7505")},
          {QStringLiteral("--link"), QStringLiteral("http://127.0.0.1:7505")},
          {QStringLiteral("--link"), QStringLiteral("ws://127.0.0.1")},
          {QStringLiteral("--gateway"), QStringLiteral("--record"), QStringLiteral("x")},
          {QStringLiteral("--robots"), QStringLiteral("0"), QStringLiteral("--record"), QStringLiteral("x")},
          {QStringLiteral("--rate"), QStringLiteral("500"), QStringLiteral("--record"), QStringLiteral("x")},
          {QStringLiteral("--speed"), QStringLiteral("fast"), QStringLiteral("--record"),
           QStringLiteral("x")},
          {QStringLiteral("--at"), QStringLiteral("25:00"), QStringLiteral("--record"), QStringLiteral("x")},
          {QStringLiteral("--bogus")},
          {}}) {
        const SimRun r = runSim(QStringList{QStringLiteral("--project"), test::demoProjectPath()} + args);
        EXPECT_EQ(r.exitCode, 2) << args.join(QLatin1Char(' ')).toStdString() << ": " << r.err.toStdString();
        EXPECT_FALSE(r.err.isEmpty());
    }
    const SimRun unwritable =
        runSim(simArgs({QStringLiteral("--record"), dir.filePath(QStringLiteral("no/such/dir/x.jsonl"))}));
    EXPECT_EQ(unwritable.exitCode, 2);
}

TEST(FleetSimCli, ABrokerThatIsNotThereIsRetriedNotFatal) {
    MosquittoBroker broker; // its port, not started
    const SimRun alone = runSim(simArgs(
        {QStringLiteral("--mqtt"), broker.endpoint(), QStringLiteral("--duration"), QStringLiteral("3")}));
    EXPECT_EQ(alone.exitCode, 2); // ran its course, never connected
    EXPECT_TRUE(alone.err.contains(QStringLiteral("retrying"))) << alone.err.toStdString();
    EXPECT_TRUE(alone.err.contains(QStringLiteral("never connected")));

    // A broker that comes up late is found.
    Sim sim(simArgs(
        {QStringLiteral("--mqtt"), broker.endpoint(), QStringLiteral("--duration"), QStringLiteral("8")}));
    QTest::qWait(2500);
    ASSERT_TRUE(broker.start());
    FleetModel fleet;
    LiveLink link(fleet);
    ASSERT_FALSE(link.connectMqtt(mqttSettingsFor(broker, QStringLiteral("sim-test-late"))));
    EXPECT_TRUE(waitFor([&] { return fleet.snapshot().size() == 3; }));
    EXPECT_EQ(sim.wait(), 0) << sim.errors().toStdString();
}
