// The embedded socket link end to end in one process: a LinkClient (the robot's side) talks to the
// LiveLink's server thread over a real loopback WebSocket.
#include "io/live/link_client.h"
#include "io/live/live_link.h"

#include <QJsonDocument>
#include <QSignalSpy>
#include <QTest>
#include <QWebSocket>

#include <gtest/gtest.h>

using namespace waymark;

namespace {

bool waitFor(const std::function<bool()>& condition, int timeoutMs = 5000) {
    QElapsedTimer timer;
    timer.start();
    while (!condition() && timer.elapsed() < timeoutMs)
        QTest::qWait(10);
    return condition();
}

StateReport stateOf(const QString& serial) {
    StateReport s;
    s.header.robot = {QStringLiteral("sim"), serial};
    s.header.timestamp = QDateTime::currentDateTimeUtc();
    s.position = AgvPosition{2, 3, 0.5, QStringLiteral("icu"), true};
    s.batteryCharge = 77;
    return s;
}

class LinkTest : public ::testing::Test {
protected:
    void SetUp() override {
        LinkServerSettings settings;
        settings.port = 0;
        ASSERT_FALSE(link.listen(settings));
        ASSERT_GT(link.listeningPort(), 0);
    }
    QUrl url() const { return QUrl(QStringLiteral("ws://127.0.0.1:%1").arg(link.listeningPort())); }

    FleetModel fleet;
    LiveLink link{fleet};
};

} // namespace

TEST_F(LinkTest, FramesReachTheFleetModel) {
    LinkClient robot(url());
    QSignalSpy connected(&robot, &LinkClient::connected);
    robot.open();
    ASSERT_TRUE(waitFor([&] { return robot.isConnected(); }));
    ASSERT_TRUE(
        robot.send(QStringLiteral("uagv/v2/sim/r1/state"), encodeState(stateOf(QStringLiteral("r1")))));
    ASSERT_TRUE(waitFor([&] {
        return fleet.robot({QStringLiteral("sim"), QStringLiteral("r1")}).has_value();
    }));
    const RobotStatus r = *fleet.robot({QStringLiteral("sim"), QStringLiteral("r1")});
    EXPECT_DOUBLE_EQ(r.position->x, 2.0);
    EXPECT_EQ(*r.connection, ConnectionState::Online);
    EXPECT_EQ(link.statuses().front()->state(), LinkStatus::State::Connected);
}

TEST_F(LinkTest, BadFramesAreCountedAndTheLinkStaysUp) {
    QWebSocket raw;
    raw.open(url());
    ASSERT_TRUE(waitFor([&] { return raw.state() == QAbstractSocket::ConnectedState; }));
    raw.sendTextMessage(QStringLiteral("not json at all"));
    raw.sendTextMessage(QStringLiteral("{\"topic\": 5}"));
    raw.sendTextMessage(
        QStringLiteral("{\"topic\": \"uagv/v2/sim/r9/state\", \"message\": {\"headerId\": \"x\"}}"));
    ASSERT_TRUE(waitFor([&] { return fleet.counts().rejected == 3; }));
    EXPECT_EQ(raw.state(), QAbstractSocket::ConnectedState); // still connected
    // Two envelope problems of one peer share a key: two kinds of problem in all.
    const auto problems = link.statuses().front()->problems();
    EXPECT_EQ(problems.size(), 2);
    // And a good frame on the same connection still gets through.
    raw.sendTextMessage(QString::fromUtf8(
        QJsonDocument(QJsonObject{{QStringLiteral("topic"), QStringLiteral("uagv/v2/sim/r2/state")},
                                  {QStringLiteral("message"), encodeState(stateOf(QStringLiteral("r2")))}})
            .toJson(QJsonDocument::Compact)));
    EXPECT_TRUE(waitFor([&] {
        return fleet.robot({QStringLiteral("sim"), QStringLiteral("r2")}).has_value();
    }));
    // A frame over the 1 MiB limit is not a bad message but a client to stop listening to (issue 15).
    raw.sendTextMessage(QString(2 << 20, QLatin1Char(' ')));
    EXPECT_TRUE(waitFor([&] { return raw.state() == QAbstractSocket::UnconnectedState; }));
    EXPECT_EQ(raw.closeCode(), QWebSocketProtocol::CloseCodeTooMuchData);
    EXPECT_EQ(fleet.counts().rejected, 4);
}

TEST_F(LinkTest, ADroppedConnectionMarksItsRobotsBroken) {
    auto robot = std::make_unique<LinkClient>(url());
    robot->open();
    ASSERT_TRUE(waitFor([&] { return robot->isConnected(); }));
    robot->send(QStringLiteral("uagv/v2/sim/r1/state"), encodeState(stateOf(QStringLiteral("r1"))));
    ASSERT_TRUE(waitFor([&] {
        return fleet.robot({QStringLiteral("sim"), QStringLiteral("r1")}).has_value();
    }));
    robot.reset(); // the robot vanishes without signing off
    EXPECT_TRUE(waitFor([&] {
        const auto r = fleet.robot({QStringLiteral("sim"), QStringLiteral("r1")});
        return r && r->connection == ConnectionState::ConnectionBroken;
    }));
}

TEST_F(LinkTest, OrdersGoToTheRobotsConnection) {
    LinkClient robot(url());
    QSignalSpy frames(&robot, &LinkClient::frameReceived);
    robot.open();
    ASSERT_TRUE(waitFor([&] { return robot.isConnected(); }));
    robot.send(QStringLiteral("uagv/v2/sim/r1/state"), encodeState(stateOf(QStringLiteral("r1"))));
    ASSERT_TRUE(waitFor([&] {
        return fleet.robot({QStringLiteral("sim"), QStringLiteral("r1")}).has_value();
    }));
    const Order order =
        makeOrder({QStringLiteral("sim"), QStringLiteral("r1")}, QStringLiteral("o-1"),
                  {{QStringLiteral("a"), 0, true, NodePosition{1, 1, 0, QStringLiteral("icu")}},
                   {QStringLiteral("b"), 0, true, NodePosition{5, 1, 0, QStringLiteral("icu")}}});
    ASSERT_TRUE(link.sendOrder(order));
    ASSERT_TRUE(waitFor([&] { return frames.count() == 1; }));
    EXPECT_EQ(frames.at(0).at(0).toString(), QStringLiteral("uagv/v2/sim/r1/order"));
    const auto decoded = decodeOrder(frames.at(0).at(0).toString(), frames.at(0).at(1).toJsonObject());
    ASSERT_TRUE(std::holds_alternative<Order>(decoded));
    EXPECT_EQ(std::get<Order>(decoded).nodes.size(), 2);
    EXPECT_FALSE(link.sendOrder(
        makeOrder({QStringLiteral("sim"), QStringLiteral("nobody")}, QStringLiteral("o-2"), {})));
}

TEST(LinkServer, NotOnLoopbackATokenIsRequired) {
    FleetModel fleet;
    LiveLink link(fleet);
    LinkServerSettings open;
    open.address = QHostAddress::AnyIPv4;
    open.port = 0;
    EXPECT_TRUE(link.listen(open)); // refused: no token
    LiveLink guarded(fleet);
    open.token = QStringLiteral("s3cret");
    ASSERT_FALSE(guarded.listen(open));
    const QString base = QStringLiteral("ws://127.0.0.1:%1").arg(guarded.listeningPort());

    // Without the token the upgrade itself is refused: the intruder never gets a WebSocket.
    QWebSocket intruder;
    bool intruderConnected = false;
    QObject::connect(&intruder, &QWebSocket::connected, [&] { intruderConnected = true; });
    QSignalSpy gone(&intruder, &QWebSocket::disconnected);
    intruder.open(QUrl(base));
    EXPECT_TRUE(
        waitFor([&] { return gone.count() > 0 || intruder.error() != QAbstractSocket::UnknownSocketError; }));
    EXPECT_FALSE(intruderConnected);
    ASSERT_EQ(guarded.statuses().front()->problems().size(), 1);
    EXPECT_TRUE(guarded.statuses().front()->problems().front().message.contains(
        QStringLiteral("no valid link token")));

    LinkClient robot(QUrl(base + QStringLiteral("/?token=s3cret")));
    robot.open();
    ASSERT_TRUE(waitFor([&] { return robot.isConnected(); }));
    robot.send(QStringLiteral("uagv/v2/sim/y/state"), encodeState(stateOf(QStringLiteral("y"))));
    EXPECT_TRUE(waitFor([&] {
        return fleet.robot({QStringLiteral("sim"), QStringLiteral("y")}).has_value();
    }));
}

TEST(LinkServer, APortInUseIsAClearError) {
    FleetModel fleet;
    LiveLink first(fleet);
    LinkServerSettings settings;
    settings.port = 0;
    ASSERT_FALSE(first.listen(settings));
    LiveLink second(fleet);
    settings.port = first.listeningPort();
    const auto error = second.listen(settings);
    ASSERT_TRUE(error);
    EXPECT_TRUE(error->message.contains(QStringLiteral("cannot listen")));
    EXPECT_EQ(second.statuses().front()->state(), LinkStatus::State::Error);
}
