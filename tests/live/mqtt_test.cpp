// MQTT against a real Mosquitto broker (Debian's), published to with mosquitto_pub.
#include "io/live/live_link.h"

#include "support/mosquitto_broker.h"

#include <QJsonDocument>
#include <QTest>

#include <gtest/gtest.h>

using namespace waymark;
using waymark::test::MosquittoBroker;

namespace {

bool waitFor(const std::function<bool()>& condition, int timeoutMs = 10000) {
    QElapsedTimer timer;
    timer.start();
    while (!condition() && timer.elapsed() < timeoutMs)
        QTest::qWait(20);
    return condition();
}

QByteArray stateJson(const QString& serial, qint64 headerId, double x) {
    StateReport s;
    s.header = {
        headerId, QDateTime::currentDateTimeUtc(), QStringLiteral("2.0.0"), {QStringLiteral("acme"), serial}};
    s.position = AgvPosition{x, 0, 0, QStringLiteral("icu"), true};
    s.orderId = QStringLiteral("h%1").arg(headerId); // the last one applied tells which arrived
    return QJsonDocument(encodeState(s)).toJson(QJsonDocument::Compact);
}

MqttSettings settingsFor(const MosquittoBroker& broker, const char* clientId) {
    MqttSettings s;
    s.host = QStringLiteral("127.0.0.1");
    s.port = broker.port();
    s.clientId = QString::fromLatin1(clientId);
    s.reconnectMinS = 1;
    s.reconnectMaxS = 2;
    return s;
}

} // namespace

TEST(Mqtt, ReceivesWhatMosquittoPubPublishes) {
    MosquittoBroker broker;
    ASSERT_TRUE(broker.start());
    // A retained connection message published before Waymark subscribes is honoured.
    ConnectionReport online;
    online.header.robot = {QStringLiteral("acme"), QStringLiteral("r1")};
    online.header.timestamp = QDateTime::currentDateTimeUtc();
    ASSERT_TRUE(broker.publish(QStringLiteral("uagv/v2/acme/r1/connection"),
                               QJsonDocument(encodeConnection(online)).toJson(), true));

    FleetModel fleet;
    LiveLink link(fleet);
    ASSERT_FALSE(link.connectMqtt(settingsFor(broker, "waymark-test-1")));
    ASSERT_TRUE(waitFor([&] { return link.statuses().front()->state() == LinkStatus::State::Connected; }));
    ASSERT_TRUE(waitFor([&] {
        return fleet.robot({QStringLiteral("acme"), QStringLiteral("r1")}).has_value();
    }));
    EXPECT_EQ(*fleet.robot({QStringLiteral("acme"), QStringLiteral("r1")})->connection,
              ConnectionState::Online);

    ASSERT_TRUE(
        broker.publish(QStringLiteral("uagv/v2/acme/r1/state"), stateJson(QStringLiteral("r1"), 1, 4.5)));
    ASSERT_TRUE(waitFor([&] {
        return fleet.robot({QStringLiteral("acme"), QStringLiteral("r1")})->position.has_value();
    }));
    EXPECT_DOUBLE_EQ(fleet.robot({QStringLiteral("acme"), QStringLiteral("r1")})->position->x, 4.5);

    ASSERT_TRUE(broker.publish(QStringLiteral("uagv/v2/acme/r1/state"), QByteArray("{\"broken\": ")));
    ASSERT_TRUE(waitFor([&] { return fleet.counts().rejected == 1; }));
    EXPECT_FALSE(link.statuses().front()->problems().isEmpty());
}

TEST(Mqtt, ReconnectsAfterTheBrokerDiesAndLosesNothingSentAfterItIsBack) {
    MosquittoBroker broker;
    ASSERT_TRUE(broker.start());
    FleetModel fleet;
    LiveLink link(fleet);
    ASSERT_FALSE(link.connectMqtt(settingsFor(broker, "waymark-test-2")));
    LinkStatus* status = link.statuses().front();
    ASSERT_TRUE(waitFor([&] { return status->state() == LinkStatus::State::Connected; }));
    ASSERT_TRUE(
        broker.publish(QStringLiteral("uagv/v2/acme/r2/state"), stateJson(QStringLiteral("r2"), 1, 1.0)));
    ASSERT_TRUE(waitFor([&] {
        return fleet.robot({QStringLiteral("acme"), QStringLiteral("r2")}).has_value();
    }));
    QTest::qWait(1500); // the broker's persistence saves the session (autosave_interval 1)

    broker.kill();
    ASSERT_TRUE(waitFor([&] { return status->state() == LinkStatus::State::Reconnecting; }));
    ASSERT_TRUE(broker.start());
    // Published as soon as the broker is back, possibly before Waymark has reconnected: the persistent
    // session queues them (QoS 1).
    for (int i = 2; i <= 40; ++i)
        ASSERT_TRUE(broker.publish(QStringLiteral("uagv/v2/acme/r2/state"),
                                   stateJson(QStringLiteral("r2"), i, double(i))));
    ASSERT_TRUE(waitFor([&] { return status->state() == LinkStatus::State::Connected; }, 20000))
        << toString(status->state()).toStdString() << ": " << status->detail().toStdString();
    ASSERT_TRUE(waitFor(
        [&] {
            return fleet.robot({QStringLiteral("acme"), QStringLiteral("r2")})->messages == 40;
        },
        20000))
        << fleet.robot({QStringLiteral("acme"), QStringLiteral("r2")})->messages;
    EXPECT_EQ(fleet.robot({QStringLiteral("acme"), QStringLiteral("r2")})->orderId, QStringLiteral("h40"));
}

TEST(Mqtt, ABrokerThatIsNotThereIsReportedAndRetriedWithBackOff) {
    MosquittoBroker broker; // not started yet
    FleetModel fleet;
    LiveLink link(fleet);
    ASSERT_FALSE(link.connectMqtt(settingsFor(broker, "waymark-test-3")));
    LinkStatus* status = link.statuses().front();
    // The refused connection is reported with the broker's address and the wait, which doubles from
    // reconnectMinS (1 s) up to reconnectMaxS (2 s).
    const QString address = QStringLiteral("127.0.0.1:%1").arg(broker.port());
    ASSERT_TRUE(waitFor([&] { return status->state() == LinkStatus::State::Reconnecting; }))
        << toString(status->state()).toStdString();
    EXPECT_TRUE(status->detail().contains(address)) << status->detail().toStdString();
    EXPECT_TRUE(status->detail().contains(QStringLiteral("retrying in 1 s")))
        << status->detail().toStdString();
    EXPECT_TRUE(waitFor([&] { return status->detail().contains(QStringLiteral("retrying in 2 s")); }, 5000))
        << status->detail().toStdString();
    EXPECT_EQ(status->state(), LinkStatus::State::Reconnecting);
    ASSERT_TRUE(broker.start());
    EXPECT_TRUE(waitFor([&] { return status->state() == LinkStatus::State::Connected; }, 20000));
}

TEST(Mqtt, AfterABrokerRestartTheMonitorIsBackBeforeTheRobotsAre) {
    // Issue 15, fault 7: the broker is down for 2.5 s, then a robot publishes 1 s after it is back. The
    // monitor's settings (no persistent session: nothing is queued for it while it is away) and the
    // default reconnect timing: a monitor that waits out a back-off misses that state.
    MosquittoBroker broker(false);
    ASSERT_TRUE(broker.start());
    FleetModel fleet;
    LiveLink link(fleet);
    MqttSettings settings;
    settings.host = QStringLiteral("127.0.0.1");
    settings.port = broker.port();
    settings.clientId = QStringLiteral("waymark-test-restart");
    settings.persistentSession = false;
    ASSERT_FALSE(link.connectMqtt(settings));
    LinkStatus* status = link.statuses().front();
    ASSERT_TRUE(waitFor([&] { return status->state() == LinkStatus::State::Connected; }));

    broker.kill();
    ASSERT_TRUE(waitFor([&] { return status->state() == LinkStatus::State::Reconnecting; }));
    QTest::qWait(2500);
    ASSERT_TRUE(broker.start());
    QTest::qWait(1000);
    ASSERT_TRUE(
        broker.publish(QStringLiteral("uagv/v2/acme/r7/state"), stateJson(QStringLiteral("r7"), 1, 7.0)));
    EXPECT_TRUE(waitFor(
        [&] {
            return fleet.robot({QStringLiteral("acme"), QStringLiteral("r7")}).has_value();
        },
        3000))
        << toString(status->state()).toStdString() << ": " << status->detail().toStdString();
}
