// VDA 5050 messages: decoded and checked against the official schemas, encoded so that an independent
// validator (python3-jsonschema) accepts them.
#include "io/live/vda5050_codec.h"
#include "io/live/vda5050_order.h"

#include "support/test_files.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace waymark;

namespace {

const QString kStateTopic = QStringLiteral("uagv/v2/acme-robotics/amr-007/state");

QJsonObject recordedState() {
    return QJsonDocument::fromJson(
               test::readFile(test::dataPath(QStringLiteral("vda5050/state_amr_2.0.json"))))
        .object();
}

/// The failure for a message, or "" when it decodes.
std::string failureOf(const QString& topic, const QJsonObject& message) {
    const auto result = decodeVda5050(topic, message);
    if (const auto* f = std::get_if<DecodeFailure>(&result))
        return f->toString().toStdString();
    return {};
}

QJsonObject with(QJsonObject o, const QString& key, const QJsonValue& value) {
    if (value.isUndefined())
        o.remove(key);
    else
        o.insert(key, value);
    return o;
}

/// Runs the independent validator on messages written one per line.
bool validatesIndependently(const QString& schema, const QList<QJsonObject>& messages, QString* output) {
    QTemporaryDir dir;
    QByteArray lines;
    for (const QJsonObject& m : messages)
        lines += QJsonDocument(m).toJson(QJsonDocument::Compact) + '\n';
    test::writeFile(dir.filePath(QStringLiteral("m.jsonl")), lines);
    QProcess p;
    p.start(QStringLiteral("/usr/bin/python3"),
            {test::sourcePath(QStringLiteral("tests/live/validate_vda5050.py")),
             test::sourcePath(QStringLiteral("resources/vda5050/") + schema),
             dir.filePath(QStringLiteral("m.jsonl"))});
    p.waitForFinished(60000);
    *output = QString::fromUtf8(p.readAllStandardOutput() + p.readAllStandardError());
    return p.exitStatus() == QProcess::NormalExit && p.exitCode() == 0;
}

StateReport sampleState() {
    StateReport s;
    s.header = {42,
                QDateTime::currentDateTimeUtc(),
                QStringLiteral("2.0.0"),
                {QStringLiteral("sim"), QStringLiteral("r1")}};
    s.orderId = QStringLiteral("o-1");
    s.lastNodeId = QStringLiteral("sn-1");
    s.nodeStates = {{QStringLiteral("sn-2"), 2, true}};
    s.driving = true;
    s.position = AgvPosition{1.5, -2.25, 0.3, QStringLiteral("icu"), true};
    s.velocity = Velocity{0.8, 0, 0.1};
    s.batteryCharge = 81.5;
    s.errors = {{QStringLiteral("emergencyStop"), ErrorLevel::Fatal, QStringLiteral("bumper")}};
    s.pressureHpa = 1009.42;
    return s;
}

} // namespace

TEST(Vda5050Codec, DecodesARecordedStateMessage) {
    const auto result = decodeVda5050(kStateTopic, recordedState());
    ASSERT_TRUE(std::holds_alternative<Vda5050Report>(result))
        << std::get<DecodeFailure>(result).toString().toStdString();
    const auto& s = std::get<StateReport>(std::get<Vda5050Report>(result));
    EXPECT_EQ(s.header.robot, (RobotKey{QStringLiteral("acme-robotics"), QStringLiteral("amr-007")}));
    EXPECT_EQ(s.header.headerId, 81234);
    EXPECT_TRUE(s.header.timestamp.isValid());
    ASSERT_TRUE(s.position);
    EXPECT_DOUBLE_EQ(s.position->x, 3.905);
    EXPECT_EQ(s.position->mapId, QStringLiteral("offices"));
    EXPECT_DOUBLE_EQ(s.batteryCharge, 67.5);
    EXPECT_TRUE(s.driving);
    EXPECT_EQ(s.orderId, QStringLiteral("order-7781"));
    EXPECT_EQ(s.lastNodeId, QStringLiteral("sn-2"));
    ASSERT_EQ(s.errors.size(), 1);
    EXPECT_EQ(s.errors[0].level, ErrorLevel::Warning);
    EXPECT_EQ(s.nodeStates.size(), 2);
    ASSERT_TRUE(s.pressureHpa);
    EXPECT_DOUBLE_EQ(*s.pressureHpa, 1009.31);
}

TEST(Vda5050Codec, ToleratesUnknownExtraFieldsAndVersion21) {
    QJsonObject state = with(recordedState(), QStringLiteral("version"), QStringLiteral("2.1.0"));
    state.insert(QStringLiteral("maps"),
                 QJsonArray{QJsonObject{{QStringLiteral("mapId"), QStringLiteral("offices")},
                                        {QStringLiteral("mapVersion"), QStringLiteral("3")},
                                        {QStringLiteral("mapStatus"), QStringLiteral("ENABLED")}}});
    EXPECT_EQ(failureOf(kStateTopic, state), "");
}

TEST(Vda5050Codec, MissingRequiredFieldsNameTheField) {
    const std::string e =
        failureOf(kStateTopic, with(recordedState(), QStringLiteral("batteryState"), QJsonValue::Undefined));
    EXPECT_NE(e.find("acme-robotics/amr-007, state: batteryState: missing"), std::string::npos) << e;
    QJsonObject position = recordedState().value(QStringLiteral("agvPosition")).toObject();
    position.remove(QStringLiteral("mapId"));
    const std::string p =
        failureOf(kStateTopic, with(recordedState(), QStringLiteral("agvPosition"), position));
    EXPECT_NE(p.find("agvPosition.mapId: missing"), std::string::npos) << p;
}

TEST(Vda5050Codec, WrongTypesAndEnumsAreRefused) {
    EXPECT_NE(failureOf(kStateTopic, with(recordedState(), QStringLiteral("driving"), QStringLiteral("yes")))
                  .find("driving: expected boolean"),
              std::string::npos);
    EXPECT_NE(failureOf(kStateTopic, with(recordedState(), QStringLiteral("headerId"), 1.5))
                  .find("headerId: expected integer"),
              std::string::npos);
    EXPECT_NE(failureOf(kStateTopic,
                        with(recordedState(), QStringLiteral("operatingMode"), QStringLiteral("TURBO")))
                  .find("not one of"),
              std::string::npos);
    QJsonArray errors{QJsonObject{{QStringLiteral("errorType"), QStringLiteral("x")},
                                  {QStringLiteral("errorLevel"), QStringLiteral("BAD")}}};
    EXPECT_NE(failureOf(kStateTopic, with(recordedState(), QStringLiteral("errors"), errors))
                  .find("errors[0].errorLevel"),
              std::string::npos);
    EXPECT_NE(failureOf(kStateTopic,
                        with(recordedState(), QStringLiteral("timestamp"), QStringLiteral("yesterday")))
                  .find("ISO 8601"),
              std::string::npos);
    QJsonObject position = recordedState().value(QStringLiteral("agvPosition")).toObject();
    position.insert(QStringLiteral("localizationScore"), 1.5);
    EXPECT_NE(failureOf(kStateTopic, with(recordedState(), QStringLiteral("agvPosition"), position))
                  .find("above the maximum"),
              std::string::npos);
}

TEST(Vda5050Codec, TopicVersionAndRobotMustAgree) {
    EXPECT_NE(failureOf(QStringLiteral("uagv/v2/other/robot/state"), recordedState())
                  .find("arrived on the topic of other/robot"),
              std::string::npos);
    EXPECT_NE(
        failureOf(QStringLiteral("uagv/v2/acme-robotics/amr-007/order"), recordedState()).find("do not send"),
        std::string::npos);
    EXPECT_NE(failureOf(QStringLiteral("factory/robot"), recordedState()).find("not a VDA 5050 topic"),
              std::string::npos);
    EXPECT_NE(
        failureOf(kStateTopic, with(recordedState(), QStringLiteral("version"), QStringLiteral("1.1.0")))
            .find("not supported"),
        std::string::npos);
}

TEST(Vda5050Codec, MalformedJsonIsReported) {
    const auto result = decodeVda5050(kStateTopic, QByteArray("{\"headerId\": 1,"));
    ASSERT_TRUE(std::holds_alternative<DecodeFailure>(result));
    EXPECT_TRUE(std::get<DecodeFailure>(result).message.startsWith(QStringLiteral("not JSON")));
    EXPECT_EQ(std::get<DecodeFailure>(result).robot.serialNumber, QStringLiteral("amr-007"));
}

TEST(Vda5050Codec, EncodedStateRoundTrips) {
    const StateReport s = sampleState();
    const auto result = decodeVda5050(QStringLiteral("uagv/v2/sim/r1/state"), encodeState(s));
    ASSERT_TRUE(std::holds_alternative<Vda5050Report>(result))
        << std::get<DecodeFailure>(result).toString().toStdString();
    const auto& back = std::get<StateReport>(std::get<Vda5050Report>(result));
    EXPECT_EQ(back.position, s.position);
    EXPECT_EQ(back.velocity, s.velocity);
    EXPECT_EQ(back.errors, s.errors);
    EXPECT_EQ(back.nodeStates, s.nodeStates);
    EXPECT_DOUBLE_EQ(back.batteryCharge, s.batteryCharge);
    EXPECT_NEAR(*back.pressureHpa, 1009.42, 1e-9);
}

TEST(Vda5050Codec, EncodedMessagesPassTheIndependentValidator) {
    QString output;
    const StateReport s = sampleState();
    StateReport idle;
    idle.header = s.header;
    EXPECT_TRUE(validatesIndependently(QStringLiteral("v2.0.0/state.schema"),
                                       {encodeState(s), encodeState(idle)}, &output))
        << output.toStdString();
    ConnectionReport c;
    c.header = s.header;
    c.state = ConnectionState::ConnectionBroken;
    EXPECT_TRUE(
        validatesIndependently(QStringLiteral("v2.0.0/connection.schema"), {encodeConnection(c)}, &output))
        << output.toStdString();
    VisualizationReport v;
    v.header = s.header;
    v.position = s.position;
    EXPECT_TRUE(validatesIndependently(QStringLiteral("v2.0.0/visualization.schema"),
                                       {encodeVisualization(v)}, &output))
        << output.toStdString();
    const Order order =
        makeOrder(s.header.robot, QStringLiteral("o-9"),
                  {{QStringLiteral("poi-1"), 0, true, NodePosition{1, 2, 0, QStringLiteral("icu")}},
                   {QStringLiteral("sn-1"), 0, true, NodePosition{3, 4, 0, QStringLiteral("icu")}}});
    EXPECT_TRUE(validatesIndependently(QStringLiteral("v2.1.0/order.schema"), {encodeOrder(order)}, &output))
        << output.toStdString();
    // And the validator is not a rubber stamp: a state without errors fails.
    QJsonObject broken = encodeState(s);
    broken.remove(QStringLiteral("errors"));
    EXPECT_FALSE(validatesIndependently(QStringLiteral("v2.0.0/state.schema"), {broken}, &output));
}

TEST(Vda5050Codec, OrdersRoundTrip) {
    const Order order =
        makeOrder({QStringLiteral("sim"), QStringLiteral("r1")}, QStringLiteral("o-9"),
                  {{QStringLiteral("a"), 0, true, NodePosition{1, 2, 0.5, QStringLiteral("icu")}},
                   {QStringLiteral("b"), 0, true, NodePosition{3, 4, 0, QStringLiteral("waiting")}},
                   {QStringLiteral("c"), 0, true, std::nullopt}});
    ASSERT_EQ(order.edges.size(), 2);
    EXPECT_EQ(order.nodes[2].sequenceId, 4);
    EXPECT_EQ(order.edges[1].sequenceId, 3);
    const auto back = decodeOrder(QStringLiteral("uagv/v2/sim/r1/order"), encodeOrder(order));
    ASSERT_TRUE(std::holds_alternative<Order>(back))
        << std::get<DecodeFailure>(back).toString().toStdString();
    const Order& o = std::get<Order>(back);
    ASSERT_EQ(o.nodes.size(), 3);
    EXPECT_EQ(o.nodes[1].position->mapId, QStringLiteral("waiting"));
    EXPECT_FALSE(o.nodes[2].position);
    EXPECT_EQ(o.edges[0].endNodeId, QStringLiteral("b"));
}
