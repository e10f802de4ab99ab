// The simulator's own JSON writer against the codec's QJsonObject encoders: the same messages, byte for
// byte parsed back, for awkward values too (escapes, negative zero, long ids, errors, pressure).
#include "sim/vda5050_writer.h"

#include "io/live/vda5050_codec.h"

#include <QJsonDocument>

#include <gtest/gtest.h>

#include <random>

using namespace waymark;

namespace {

QJsonObject parsed(const QByteArray& json) {
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &error);
    EXPECT_EQ(error.error, QJsonParseError::NoError) << json.toStdString();
    return doc.object();
}

MessageHeader header(qint64 id, qint64 epochMs) {
    return {id,
            QDateTime::fromMSecsSinceEpoch(epochMs, Qt::UTC),
            QStringLiteral("2.0.0"),
            {QStringLiteral("acme \"quoted\" \\ co"), QStringLiteral("r\t1/ü")}};
}

} // namespace

TEST(Vda5050Writer, TimestampsAsTheCodecWritesThem) {
    for (const qint64 ms : {0LL, 951782400123LL /* 2000-02-29 */, 1700000000999LL, 4102444799000LL}) {
        QByteArray out;
        sim::appendTimestamp(out, ms);
        EXPECT_EQ(QString::fromLatin1(out), vda5050Timestamp(QDateTime::fromMSecsSinceEpoch(ms, Qt::UTC)))
            << ms;
    }
    std::mt19937_64 random(7);
    for (int i = 0; i < 2000; ++i) { // also within one second, where the date part is cached
        const qint64 ms = qint64(random() % 4000000000000ULL);
        QByteArray out;
        sim::appendTimestamp(out, ms);
        sim::appendTimestamp(out, ms + 1);
        EXPECT_EQ(QString::fromLatin1(out),
                  vda5050Timestamp(QDateTime::fromMSecsSinceEpoch(ms, Qt::UTC)) +
                      vda5050Timestamp(QDateTime::fromMSecsSinceEpoch(ms + 1, Qt::UTC)));
    }
}

TEST(Vda5050Writer, NumbersReadBackExactly) {
    std::mt19937_64 random(3);
    std::uniform_real_distribution<double> any(-1e6, 1e6);
    for (int i = 0; i < 5000; ++i) {
        const double v = i % 3 ? any(random) : std::round(any(random) * 1e4) / 1e4;
        QByteArray out;
        sim::appendJsonNumber(out, v);
        EXPECT_EQ(out.toDouble(), v) << out.toStdString();
    }
    QByteArray out;
    sim::appendJsonNumber(out, std::nan(""));
    EXPECT_EQ(out, QByteArray("0")); // never a NaN in JSON
}

TEST(Vda5050Writer, ConnectionAndVisualizationEqualTheCodecs) {
    for (const ConnectionState s :
         {ConnectionState::Online, ConnectionState::Offline, ConnectionState::ConnectionBroken}) {
        ConnectionReport c{header(42, 1700000000123), s};
        EXPECT_EQ(parsed(sim::writeConnection(c)), encodeConnection(c));
    }
    VisualizationReport v;
    v.header = header(9007199254740000LL, 1700000000001);
    EXPECT_EQ(parsed(sim::writeVisualization(v)), encodeVisualization(v)); // no position, no velocity
    v.position = AgvPosition{-0.0, 12.3456, -3.1416, QStringLiteral("map \"7\""), false};
    v.velocity = Velocity{0.8, 0.0, -0.25};
    EXPECT_EQ(parsed(sim::writeVisualization(v)), encodeVisualization(v));
}

TEST(Vda5050Writer, StateEqualsTheCodecs) {
    StateReport s;
    s.header = header(7, 1700000000555);
    EXPECT_EQ(parsed(sim::writeState(s)), encodeState(s));
    s.orderId = QStringLiteral("order\n1");
    s.orderUpdateId = 3;
    s.lastNodeId = QStringLiteral("sn-4");
    s.lastNodeSequenceId = 6;
    s.nodeStates = {{QStringLiteral("sn-11"), 8, true}, {QStringLiteral("poi-9"), 10, false}};
    s.driving = true;
    s.paused = true;
    s.operatingMode = QStringLiteral("SEMIAUTOMATIC");
    s.position = AgvPosition{1.5, -2.25, 0.5, QStringLiteral("entrance"), true};
    s.velocity = Velocity{0.8, 0, 0};
    s.batteryCharge = 37.25;
    s.charging = true;
    s.errors = {{QStringLiteral("laserScannerFault"), ErrorLevel::Fatal, QStringLiteral("scanner “front”")},
                {QStringLiteral("obstacleDetected"), ErrorLevel::Warning, QString()}};
    s.eStop = QStringLiteral("AUTOACK");
    s.fieldViolation = true;
    s.pressureHpa = 1009.55;
    EXPECT_EQ(parsed(sim::writeState(s)), encodeState(s));
}
