// The fleet simulator in process, on the demo hospital: determinism, map switches at switching nodes,
// elevator rides, battery and charging, errors, rates, and orders.
#include "sim_test_support.h"

#include "io/live/route_order.h"
#include "io/live/vda5050_order.h"

#include <QJsonArray>
#include <QSet>

#include <gtest/gtest.h>

#include <map>

using namespace waymark;
using namespace waymark::sim;
using test::Sent;
using test::SimRecorder;

namespace {

std::unique_ptr<FleetSimulator> makeSimulator(FleetSimOptions options) {
    if (options.start == 0.0)
        options.start = weekTime(2, 11, 0); // a Tuesday late morning: no tunnel rush
    auto created = FleetSimulator::create(test::loadDemoProject(), options);
    EXPECT_TRUE(created) << created.error().toString().toStdString();
    auto simulator = created ? std::move(created).value() : nullptr;
    if (simulator)
        simulator->setTimestampClock([] { return qint64(1700000000000); });
    return simulator;
}

void run(FleetSimulator& simulator, double seconds) {
    const qint64 ticks = qint64(std::llround(seconds * FleetSimulator::kTicksPerSecond));
    for (qint64 i = 0; i < ticks; ++i)
        simulator.tick();
}

struct Pose {
    QString mapId;
    double x = 0, y = 0, theta = 0;
    qint64 simMs = 0;
};

Pose poseOf(const Sent& s) {
    const QJsonObject p = s.message.value(QStringLiteral("agvPosition")).toObject();
    return {p.value(QStringLiteral("mapId")).toString(), p.value(QStringLiteral("x")).toDouble(),
            p.value(QStringLiteral("y")).toDouble(), p.value(QStringLiteral("theta")).toDouble(), s.simMs};
}

/// Per robot, the poses of its visualization messages in order.
std::map<int, std::vector<Pose>> trails(const SimRecorder& r) {
    std::map<int, std::vector<Pose>> out;
    for (const Sent& s : r.sent)
        if (s.topic == Vda5050Topic::Visualization)
            out[s.robot].push_back(poseOf(s));
    return out;
}

std::vector<const Sent*> statesOf(const SimRecorder& r, int robot) {
    std::vector<const Sent*> out;
    for (const Sent& s : r.sent)
        if (s.topic == Vda5050Topic::State && s.robot == robot)
            out.push_back(&s);
    return out;
}

double distanceTo(const Pose& p, const Pose2D& q) {
    return std::hypot(p.x - q.x, p.y - q.y);
}

QStringList errorTypes(const Sent& state) {
    QStringList types;
    for (const QJsonValue& e : state.message.value(QStringLiteral("errors")).toArray())
        types << e.toObject().value(QStringLiteral("errorType")).toString();
    return types;
}

/// The order the editor's "send to POI" sends (orderForRoute): the robot's position, then the route's
/// nodes with their positions and map ids, each switching node once per map it joins.
Order orderAlong(const FleetSimulator& simulator, int robot, const QString& orderId, const Route& route,
                 double goalHeading) {
    const SimRobot& r = simulator.robot(robot);
    const AgvPosition from{r.position().x, r.position().y, 0.0, r.mapId(), true};
    return orderForRoute(r.key(), from, route, goalHeading, orderId);
}

} // namespace

TEST(FleetSimulator, TheSameSeedGivesTheSameMessages) {
    FleetSimOptions options;
    options.robots = 4;
    options.seed = 5;
    auto a = makeSimulator(options), b = makeSimulator(options);
    options.seed = 6;
    auto c = makeSimulator(options);
    SimRecorder ra(*a), rb(*b), rc(*c);
    a->announceAll(ConnectionState::Online);
    b->announceAll(ConnectionState::Online);
    c->announceAll(ConnectionState::Online);
    run(*a, 60);
    run(*b, 60);
    run(*c, 60);
    ASSERT_GT(ra.payloads.size(), 2000u);
    EXPECT_EQ(ra.payloads, rb.payloads);
    EXPECT_NE(ra.payloads, rc.payloads);

    // What one robot does does not depend on how many others there are.
    options.seed = 5;
    options.robots = 9;
    auto d = makeSimulator(options);
    SimRecorder rd(*d);
    run(*d, 60);
    const auto first = trails(ra)[0], again = trails(rd)[0];
    ASSERT_EQ(first.size(), again.size());
    for (std::size_t i = 0; i < first.size(); ++i) {
        EXPECT_EQ(first[i].mapId, again[i].mapId);
        EXPECT_EQ(first[i].x, again[i].x);
        EXPECT_EQ(first[i].y, again[i].y);
    }
}

TEST(FleetSimulator, RatesAndHeaderIds) {
    FleetSimOptions options;
    options.robots = 7;
    options.visualizationHz = 10;
    auto simulator = makeSimulator(options);
    SimRecorder r(*simulator);
    simulator->announceAll(ConnectionState::Online);
    run(*simulator, 60);
    for (int robot = 0; robot < options.robots; ++robot) {
        std::map<Vda5050Topic, std::vector<qint64>> ids;
        for (const Sent& s : r.sent)
            if (s.robot == robot)
                ids[s.topic].push_back(qint64(s.message.value(QStringLiteral("headerId")).toDouble()));
        EXPECT_EQ(ids[Vda5050Topic::Visualization].size(), 600u); // 10 Hz for 60 s, staggered
        // 1 Hz, the one after ONLINE, and one on each event (nodes, maps, errors, errands).
        EXPECT_GE(ids[Vda5050Topic::State].size(), 61u);
        EXPECT_LE(ids[Vda5050Topic::State].size(), 150u);
        for (const auto& [topic, list] : ids)
            for (std::size_t i = 0; i < list.size(); ++i)
                EXPECT_EQ(list[i], qint64(i) + 1) << "headerIds count up per topic";
    }
    // Staggered: the robots' visualization messages do not all fall on the same ticks.
    QSet<qint64> ticks;
    for (const Sent& s : r.sent)
        if (s.topic == Vda5050Topic::Visualization && s.simMs < 1000)
            ticks.insert(s.simMs);
    EXPECT_GE(ticks.size(), 7 * 10 - 5);
}

TEST(FleetSimulator, RobotsSwitchMapsAtSwitchingNodesAndRideTheElevator) {
    FleetSimOptions options;
    options.robots = 6;
    options.speedMps = 1.5;
    options.behaviour.errorRate = 0;
    auto simulator = makeSimulator(options);
    SimRecorder r(*simulator);
    run(*simulator, 20 * 60);
    const Project& project = simulator->world().project();
    QSet<QString> mapIds;
    for (const LocalMap& m : project.maps)
        mapIds.insert(m.id);

    int switches = 0, rides = 0;
    QSet<QString> visited;
    const double step = options.speedMps / options.visualizationHz + 1e-3; // a message's worth of driving
    for (const auto& [robot, poses] : trails(r)) {
        for (std::size_t i = 0; i < poses.size(); ++i) {
            ASSERT_TRUE(mapIds.contains(poses[i].mapId)) << poses[i].mapId.toStdString();
            visited.insert(poses[i].mapId);
            if (i == 0 || poses[i].mapId == poses[i - 1].mapId)
                continue;
            const Pose &before = poses[i - 1], &after = poses[i];
            // A switch: the same tag's placements on both maps, the robot at the one and then at the other.
            bool explained = false;
            for (const SwitchingNode& sn : project.switchingNodes) {
                const auto from = sn.placements.find(before.mapId), to = sn.placements.find(after.mapId);
                if (from != sn.placements.end() && to != sn.placements.end() &&
                    distanceTo(before, *from) <= step && distanceTo(after, *to) <= step) {
                    ++switches;
                    explained = true;
                }
            }
            // A ride: out at a connector's node on the other floor, after standing still in the cabin for
            // the travel time.
            for (const Connector& c : project.connectors)
                for (const QString& a : c.nodeIds)
                    for (const QString& b : c.nodeIds) {
                        const SwitchingNode* in = project.find<SwitchingNode>(a);
                        const SwitchingNode* out = project.find<SwitchingNode>(b);
                        if (a == b || explained || !in->placements.contains(before.mapId) ||
                            !out->placements.contains(after.mapId) ||
                            distanceTo(before, in->placements.value(before.mapId)) > 1e-3 ||
                            distanceTo(after, out->placements.value(after.mapId)) > step)
                            continue;
                        std::size_t still = i - 1;
                        while (still > 0 && poses[still - 1].mapId == before.mapId &&
                               poses[still - 1].x == before.x && poses[still - 1].y == before.y)
                            --still;
                        EXPECT_GE(double(after.simMs - poses[still].simMs) / 1000.0, c.travelTimeS - 0.2);
                        ++rides;
                        explained = true;
                    }
            EXPECT_TRUE(explained) << "robot " << robot << " jumped from " << before.mapId.toStdString()
                                   << " (" << before.x << ", " << before.y << ") to "
                                   << after.mapId.toStdString() << " (" << after.x << ", " << after.y << ")";
        }
    }
    EXPECT_GE(switches, 10);
    EXPECT_GE(rides, 1);
    EXPECT_GE(visited.size(), 6);
    // A robot on the move never jumps on its map: steps of at most a message's worth of driving.
    for (const auto& [robot, poses] : trails(r))
        for (std::size_t i = 1; i < poses.size(); ++i)
            if (poses[i].mapId == poses[i - 1].mapId) {
                EXPECT_LE(std::hypot(poses[i].x - poses[i - 1].x, poses[i].y - poses[i - 1].y), step)
                    << "robot " << robot << " at " << poses[i].simMs << " ms";
            }
}

TEST(FleetSimulator, BatteriesDrainAndLowRobotsCharge) {
    FleetSimOptions options;
    options.robots = 3;
    options.speedMps = 1.5;
    options.behaviour.drainDrivingPerMin = 8;
    options.behaviour.drainIdlePerMin = 2;
    options.behaviour.chargePerMin = 20;
    options.behaviour.errorRate = 0;
    auto simulator = makeSimulator(options);
    SimRecorder r(*simulator);
    run(*simulator, 25 * 60);
    const Poi* charger = simulator->world().project().poiByName(QStringLiteral("Robot Charging Station"));
    ASSERT_TRUE(charger);
    int charged = 0;
    for (int robot = 0; robot < options.robots; ++robot) {
        const auto states = statesOf(r, robot);
        double lastCharge = 101;
        bool wasCharging = false, drained = false;
        for (const Sent* s : states) {
            const QJsonObject battery = s->message.value(QStringLiteral("batteryState")).toObject();
            const double charge = battery.value(QStringLiteral("batteryCharge")).toDouble();
            const bool charging = battery.value(QStringLiteral("charging")).toBool();
            if (charging) {
                const Pose p = poseOf(*s);
                EXPECT_EQ(p.mapId, charger->mapId);
                EXPECT_LT(distanceTo(p, charger->pose), 1e-3);
                if (wasCharging) {
                    EXPECT_GE(charge, lastCharge);
                }
                ++charged;
            } else if (!wasCharging) {
                EXPECT_LE(charge, lastCharge) << "robot " << robot << " at " << s->simMs << " ms";
                drained = drained || charge < lastCharge;
            }
            lastCharge = charge;
            wasCharging = charging;
        }
        EXPECT_TRUE(drained);
    }
    EXPECT_GT(charged, 0);
}

TEST(FleetSimulator, ErrorsComeAndGoAndAFatalOneStopsTheRobot) {
    FleetSimOptions options;
    options.robots = 3;
    options.behaviour.errorRate = 15;
    auto simulator = makeSimulator(options);
    SimRecorder r(*simulator);
    int stoppedTicks = 0;
    for (int tick = 0; tick < 10 * 60 * FleetSimulator::kTicksPerSecond; ++tick) {
        const auto fatal = [](const SimRobot& robot) {
            const QList<RobotError> errors = robot.errors();
            return std::any_of(errors.begin(), errors.end(),
                               [](const RobotError& e) { return e.level == ErrorLevel::Fatal; });
        };
        std::vector<std::pair<Point2D, bool>> before;
        for (int i = 0; i < options.robots; ++i) {
            const SimRobot& robot = simulator->robot(i);
            before.push_back({robot.position(), fatal(robot) && !robot.isRiding()});
        }
        simulator->tick();
        for (int i = 0; i < options.robots; ++i) {
            const SimRobot& robot = simulator->robot(i);
            if (before[std::size_t(i)].second && fatal(robot) && !robot.isRiding()) {
                EXPECT_EQ(robot.position(), before[std::size_t(i)].first);
                ++stoppedTicks;
            }
        }
    }
    EXPECT_GT(stoppedTicks, 1000);
    QSet<QString> seen;
    bool cleared = false;
    for (int robot = 0; robot < options.robots; ++robot) {
        bool hadError = false;
        for (const Sent* s : statesOf(r, robot)) {
            for (const QJsonValue& e : s->message.value(QStringLiteral("errors")).toArray())
                seen.insert(e.toObject().value(QStringLiteral("errorLevel")).toString() + QLatin1Char(' ') +
                            e.toObject().value(QStringLiteral("errorType")).toString());
            const bool hasError = !s->message.value(QStringLiteral("errors")).toArray().isEmpty();
            cleared = cleared || (hadError && !hasError);
            hadError = hasError;
        }
    }
    EXPECT_TRUE(seen.contains(QStringLiteral("WARNING obstacleDetected")));
    EXPECT_TRUE(seen.contains(QStringLiteral("WARNING localizationDegraded")));
    EXPECT_TRUE(seen.contains(QStringLiteral("FATAL laserScannerFault")));
    EXPECT_TRUE(cleared);

    // No errors at rate 0.
    options.behaviour.errorRate = 0;
    auto calm = makeSimulator(options);
    SimRecorder rc(*calm);
    run(*calm, 10 * 60);
    for (const Sent& s : rc.sent)
        if (s.topic == Vda5050Topic::State) {
            ASSERT_TRUE(errorTypes(s).isEmpty());
        }
}

TEST(FleetSimulator, AnOrderIsDrivenNodeByNodeAcrossMapsAndFloors) {
    FleetSimOptions options;
    options.robots = 2;
    options.speedMps = 1.5;
    options.behaviour.errorRate = 0;
    auto simulator = makeSimulator(options);
    SimRecorder r(*simulator);
    run(*simulator, 0.5); // still at its first POI
    const SimRobot& robot = simulator->robot(0);
    const QString start = robot.lastNodeId();
    const Project& project = simulator->world().project();
    // To the other floor: down to the goods reception, or up to the ICU.
    const bool upstairs = project.find<LocalMap>(robot.mapId())->floorId == QLatin1String("first");
    const Poi* goal = project.poiByName(upstairs ? QStringLiteral("Goods Reception")
                                                 : QStringLiteral("Intensive Care Station"));
    const auto route = simulator->world().router().route(start, goal->id, options.start);
    ASSERT_TRUE(route) << route.error().message.toStdString();
    ASSERT_GE(route.value().nodes.size(), 3u);
    const Order order =
        orderAlong(*simulator, 0, QStringLiteral("order-77"), route.value(), goal->pose.theta);
    simulator->receiveOrder(simulator->topic(0, Vda5050Topic::Order), encodeOrder(order));
    run(*simulator, 0.02);
    EXPECT_EQ(robot.orderId(), QStringLiteral("order-77"));

    run(*simulator, 30 * 60);
    // Its states: the order id, the last node following the order's nodes in turn, the node states
    // shrinking to nothing; then it resumes errands of its own.
    QStringList reached;
    qint64 lastSequence = -1;
    int lastRemaining = int(order.nodes.size()) + 1;
    bool finished = false;
    for (const Sent* s : statesOf(r, 0)) {
        if (s->message.value(QStringLiteral("orderId")).toString() != QLatin1String("order-77"))
            continue;
        const QString last = s->message.value(QStringLiteral("lastNodeId")).toString();
        const qint64 sequence = qint64(s->message.value(QStringLiteral("lastNodeSequenceId")).toDouble());
        const int remaining = int(s->message.value(QStringLiteral("nodeStates")).toArray().size());
        EXPECT_GE(sequence, lastSequence);
        EXPECT_LE(remaining, lastRemaining);
        if (reached.isEmpty() || reached.back() != last)
            reached << last;
        lastSequence = sequence;
        lastRemaining = remaining;
        finished = remaining == 0;
    }
    QStringList expected; // a switching node is one node to the state, whichever map it is listed on
    for (const OrderNode& n : order.nodes)
        if (expected.isEmpty() || expected.back() != n.nodeId)
            expected << n.nodeId;
    EXPECT_EQ(expected.front(), QStringLiteral("start"));
    EXPECT_EQ(reached, expected);
    EXPECT_TRUE(finished);
    EXPECT_EQ(lastSequence, order.nodes.back().sequenceId);
    // It stood at the goal (on its map) before it went on.
    bool atGoal = false;
    const auto poses = trails(r); // held: a range-for over a temporary's element would dangle
    for (const auto& p : poses.at(0))
        atGoal = atGoal || (p.mapId == goal->mapId && distanceTo(p, goal->pose) < 1e-3);
    EXPECT_TRUE(atGoal);
    EXPECT_NE(robot.orderId(), QStringLiteral("order-77")); // back to errands of its own
}

TEST(FleetSimulator, OrdersItCannotDriveAreRefusedWithAnError) {
    FleetSimOptions options;
    options.robots = 1;
    options.behaviour.errorRate = 0;
    auto simulator = makeSimulator(options);
    SimRecorder r(*simulator);
    run(*simulator, 0.5);
    const SimRobot& robot = simulator->robot(0);
    const QString errand = robot.orderId();
    const Project& project = simulator->world().project();
    // A POI on another map with no switching node or connector to it in the order.
    const Poi* far = nullptr;
    for (const Poi& p : project.pois)
        if (p.mapId != robot.mapId())
            far = &p;
    ASSERT_TRUE(far);
    const Order unreachable = makeOrder(
        robot.key(), QStringLiteral("too-far"),
        {OrderNode{far->id, 0, true, NodePosition{far->pose.x, far->pose.y, std::nullopt, far->mapId}}});
    simulator->receiveOrder(simulator->topic(0, Vda5050Topic::Order), encodeOrder(unreachable));
    run(*simulator, 0.02);
    ASSERT_FALSE(r.sent.empty());
    EXPECT_TRUE(errorTypes(r.sent.back()).contains(QStringLiteral("noRouteError")));
    EXPECT_EQ(robot.orderId(), errand);

    QJsonObject broken = encodeOrder(unreachable);
    broken.remove(QStringLiteral("nodes"));
    simulator->receiveOrder(simulator->topic(0, Vda5050Topic::Order), broken);
    run(*simulator, 0.02);
    EXPECT_TRUE(errorTypes(r.sent.back()).contains(QStringLiteral("validationError")));
    run(*simulator, 6);
    EXPECT_TRUE(errorTypes(r.sent.back()).isEmpty()); // refusals are reported for a few seconds
    EXPECT_EQ(simulator->counts().ordersReceived, 2);

    // Orders for robots it does not simulate are none of its business.
    simulator->receiveOrder(QStringLiteral("uagv/v2/waymark-sim/robot-99/order"), encodeOrder(unreachable));
    simulator->receiveOrder(QStringLiteral("uagv/v2/acme/robot-1/order"), encodeOrder(unreachable));
    EXPECT_EQ(simulator->counts().ordersReceived, 2);
}

TEST(FleetSimulator, AProjectWithoutPoisOrRoutesIsRefused) {
    Project empty = test::loadDemoProject();
    empty.pois.clear();
    auto none = FleetSimulator::create(empty, {});
    ASSERT_FALSE(none);
    EXPECT_TRUE(none.error().message.contains(QStringLiteral("no POI")));

    Project cut = test::loadDemoProject();
    cut.switchingNodes.clear(); // no way between maps: POIs are reached only on their own map
    cut.connectors.clear();
    cut.pois.erase(std::remove_if(cut.pois.begin(), cut.pois.end(),
                                  [&](const Poi& p) {
                                      return p.mapId != QLatin1String("icu") &&
                                             p.mapId != QLatin1String("ama");
                                  }),
                   cut.pois.end());
    // The ICU has one POI, the AMA two: a route still joins the AMA's.
    EXPECT_TRUE(FleetSimulator::create(cut, {}));
    cut.pois.erase(std::remove_if(cut.pois.begin(), cut.pois.end(),
                                  [](const Poi& p) { return p.mapId == QLatin1String("ama"); }),
                   cut.pois.end());
    const auto lonely = FleetSimulator::create(cut, {});
    ASSERT_FALSE(lonely);
    EXPECT_TRUE(lonely.error().message.contains(QStringLiteral("no route joins two POIs")));
}
