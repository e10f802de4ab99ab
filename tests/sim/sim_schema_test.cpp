// Every message the simulator emits validates against the official VDA 5050 schemas, checked by an
// independent validator (Debian's python3-jsonschema): a simulated quarter of an hour of six robots
// with errors, map switches, elevator rides, charging, an order and refused orders included.
#include "sim_test_support.h"

#include "io/live/vda5050_order.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSet>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace waymark;
using namespace waymark::sim;

TEST(SimulatorMessages, ValidateAgainstTheOfficialSchemas) {
    FleetSimOptions options;
    options.robots = 6;
    options.speedMps = 1.5;
    options.start = weekTime(3, 9, 20); // Wednesday, in the tunnel's rush hour
    options.behaviour.errorRate = 8;
    options.behaviour.drainDrivingPerMin = 6;
    auto created = FleetSimulator::create(test::loadDemoProject(), options);
    ASSERT_TRUE(created) << created.error().toString().toStdString();
    FleetSimulator& simulator = *created.value();
    test::SimRecorder recorder(simulator);

    simulator.announceGateway(ConnectionState::Online);
    simulator.announceAll(ConnectionState::Online);
    QByteArray will = simulator.lastWill(0);
    std::vector<QJsonObject> orders;
    for (int tick = 1; tick <= 15 * 60 * FleetSimulator::kTicksPerSecond; ++tick) {
        simulator.tick();
        if (tick == 100) { // robot 1: across the hospital, then a refused order and a broken one
            const SimRobot& robot = simulator.robot(1);
            const Project& p = simulator.world().project();
            const bool upstairs = p.find<LocalMap>(robot.mapId())->floorId == QLatin1String("first");
            const Poi* goal = p.poiByName(upstairs ? QStringLiteral("Goods Reception")
                                                   : QStringLiteral("Intensive Care Station"));
            const auto route = simulator.world().router().route(robot.lastNodeId(), goal->id, options.start);
            ASSERT_TRUE(route);
            QList<OrderNode> nodes;
            for (const RouteNode& n : route.value().nodes)
                nodes << OrderNode{n.id, 0, true,
                                   NodePosition{n.position.x, n.position.y, std::nullopt, n.mapId}};
            orders.push_back(encodeOrder(makeOrder(robot.key(), QStringLiteral("order-1"), nodes)));
            simulator.receiveOrder(simulator.topic(1, Vda5050Topic::Order), orders.back());
        }
        if (tick == 200) {
            const Poi& somewhere = simulator.world().project().pois.back();
            orders.push_back(
                encodeOrder(makeOrder(simulator.robot(2).key(), QStringLiteral("order-2"),
                                      {OrderNode{QStringLiteral("nowhere"), 0, true,
                                                 NodePosition{1e4, 1e4, std::nullopt, somewhere.mapId}}})));
            simulator.receiveOrder(simulator.topic(2, Vda5050Topic::Order), orders.back());
            simulator.receiveOrder(simulator.topic(3, Vda5050Topic::Order),
                                   QJsonObject{{QStringLiteral("orderId"), 5}});
        }
    }
    simulator.announceAll(ConnectionState::Offline);

    // What the recording holds: enough variety to make the validation mean something.
    QSet<QString> errorKinds, maps;
    int mapChanges = 0, charging = 0, withNodes = 0, ridePressures = 0;
    QHash<int, QString> lastMap;
    for (const test::Sent& s : recorder.sent) {
        const QJsonObject position = s.message.value(QStringLiteral("agvPosition")).toObject();
        if (!position.isEmpty()) {
            const QString map = position.value(QStringLiteral("mapId")).toString();
            maps.insert(map);
            mapChanges += lastMap.contains(s.robot) && lastMap.value(s.robot) != map;
            lastMap.insert(s.robot, map);
        }
        if (s.topic != Vda5050Topic::State)
            continue;
        for (const QJsonValue& e : s.message.value(QStringLiteral("errors")).toArray())
            errorKinds.insert(e.toObject().value(QStringLiteral("errorType")).toString() + QLatin1Char('/') +
                              e.toObject().value(QStringLiteral("errorLevel")).toString());
        charging += s.message.value(QStringLiteral("batteryState"))
                        .toObject()
                        .value(QStringLiteral("charging"))
                        .toBool();
        withNodes += !s.message.value(QStringLiteral("nodeStates")).toArray().isEmpty();
        const QJsonArray info = s.message.value(QStringLiteral("information")).toArray();
        if (!info.isEmpty()) {
            const double hpa =
                info.first().toObject().value(QStringLiteral("infoDescription")).toString().toDouble();
            ridePressures += hpa > 1009.31 && hpa < 1009.79; // between the two floors: in the elevator
        }
    }
    EXPECT_GE(mapChanges, 20);
    EXPECT_GE(maps.size(), 7);
    EXPECT_GT(charging, 0);
    EXPECT_GT(withNodes, 100);
    EXPECT_GT(ridePressures, 0);
    for (const char* kind : {"obstacleDetected/WARNING", "localizationDegraded/WARNING",
                             "laserScannerFault/FATAL", "noRouteError/WARNING", "validationError/WARNING"})
        EXPECT_TRUE(errorKinds.contains(QLatin1String(kind))) << kind;

    QTemporaryDir dir;
    QHash<QString, QByteArray> files;
    for (std::size_t i = 0; i < recorder.sent.size(); ++i)
        files[toString(recorder.sent[i].topic)] += recorder.payloads[i] + '\n';
    files[QStringLiteral("connection")] += will + '\n';
    for (const QJsonObject& o : orders)
        files[QStringLiteral("order")] += QJsonDocument(o).toJson(QJsonDocument::Compact) + '\n';
    ASSERT_EQ(files.size(), 4);
    for (auto it = files.begin(); it != files.end(); ++it) {
        const QString path = dir.filePath(it.key() + QStringLiteral(".jsonl"));
        QFile f(path);
        ASSERT_TRUE(f.open(QIODevice::WriteOnly));
        f.write(it.value());
        f.close();
        const QString version =
            it.key() == QLatin1String("order") ? QStringLiteral("v2.1.0") : QStringLiteral("v2.0.0");
        const QString problem = test::validateWithJsonSchema(version, it.key(), path);
        EXPECT_TRUE(problem.isEmpty()) << it.key().toStdString() << ": " << problem.toStdString();
    }
    EXPECT_GT(files.value(QStringLiteral("visualization")).count('\n'), 50000);
}
