#include "vda5050_codec.h"

#include <QJsonArray>
#include <QJsonDocument>

namespace waymark {

namespace {

QString headerHint() {
    return QStringLiteral(
        "every VDA 5050 message carries headerId, timestamp, version, manufacturer and serialNumber");
}

MessageHeader decodeHeader(const QJsonObject& o) {
    MessageHeader h;
    h.headerId = qint64(o.value(QStringLiteral("headerId")).toDouble());
    h.timestamp = QDateTime::fromString(o.value(QStringLiteral("timestamp")).toString(), Qt::ISODateWithMs);
    h.version = o.value(QStringLiteral("version")).toString();
    h.robot = {o.value(QStringLiteral("manufacturer")).toString(),
               o.value(QStringLiteral("serialNumber")).toString()};
    return h;
}

std::optional<AgvPosition> decodePosition(const QJsonObject& o) {
    const QJsonValue v = o.value(QStringLiteral("agvPosition"));
    if (!v.isObject())
        return std::nullopt;
    const QJsonObject p = v.toObject();
    return AgvPosition{p.value(QStringLiteral("x")).toDouble(), p.value(QStringLiteral("y")).toDouble(),
                       p.value(QStringLiteral("theta")).toDouble(),
                       p.value(QStringLiteral("mapId")).toString(),
                       p.value(QStringLiteral("positionInitialized")).toBool()};
}

std::optional<Velocity> decodeVelocity(const QJsonObject& o) {
    const QJsonValue v = o.value(QStringLiteral("velocity"));
    if (!v.isObject())
        return std::nullopt;
    const QJsonObject p = v.toObject();
    return Velocity{p.value(QStringLiteral("vx")).toDouble(), p.value(QStringLiteral("vy")).toDouble(),
                    p.value(QStringLiteral("omega")).toDouble()};
}

StateReport decodeState(const QJsonObject& o) {
    StateReport s;
    s.header = decodeHeader(o);
    s.orderId = o.value(QStringLiteral("orderId")).toString();
    s.orderUpdateId = qint64(o.value(QStringLiteral("orderUpdateId")).toDouble());
    s.lastNodeId = o.value(QStringLiteral("lastNodeId")).toString();
    s.lastNodeSequenceId = qint64(o.value(QStringLiteral("lastNodeSequenceId")).toDouble());
    for (const QJsonValue& n : o.value(QStringLiteral("nodeStates")).toArray()) {
        const QJsonObject node = n.toObject();
        s.nodeStates.push_back({node.value(QStringLiteral("nodeId")).toString(),
                                qint64(node.value(QStringLiteral("sequenceId")).toDouble()),
                                node.value(QStringLiteral("released")).toBool()});
    }
    s.driving = o.value(QStringLiteral("driving")).toBool();
    s.paused = o.value(QStringLiteral("paused")).toBool();
    s.operatingMode = o.value(QStringLiteral("operatingMode")).toString();
    s.position = decodePosition(o);
    s.velocity = decodeVelocity(o);
    const QJsonObject battery = o.value(QStringLiteral("batteryState")).toObject();
    s.batteryCharge = battery.value(QStringLiteral("batteryCharge")).toDouble();
    s.charging = battery.value(QStringLiteral("charging")).toBool();
    for (const QJsonValue& e : o.value(QStringLiteral("errors")).toArray()) {
        const QJsonObject error = e.toObject();
        s.errors.push_back({error.value(QStringLiteral("errorType")).toString(),
                            error.value(QStringLiteral("errorLevel")).toString() == QLatin1String("FATAL")
                                ? ErrorLevel::Fatal
                                : ErrorLevel::Warning,
                            error.value(QStringLiteral("errorDescription")).toString()});
    }
    const QJsonObject safety = o.value(QStringLiteral("safetyState")).toObject();
    s.eStop = safety.value(QStringLiteral("eStop")).toString();
    s.fieldViolation = safety.value(QStringLiteral("fieldViolation")).toBool();
    for (const QJsonValue& i : o.value(QStringLiteral("information")).toArray()) {
        const QJsonObject info = i.toObject();
        if (info.value(QStringLiteral("infoType")).toString() != QLatin1String("BAROMETRIC_PRESSURE"))
            continue;
        bool ok = false;
        const double hpa = info.value(QStringLiteral("infoDescription")).toString().toDouble(&ok);
        if (ok && hpa > 0)
            s.pressureHpa = hpa;
    }
    return s;
}

QJsonObject encodeHeader(const MessageHeader& h) {
    return QJsonObject{{QStringLiteral("headerId"), h.headerId},
                       {QStringLiteral("timestamp"), vda5050Timestamp(h.timestamp)},
                       {QStringLiteral("version"), h.version},
                       {QStringLiteral("manufacturer"), h.robot.manufacturer},
                       {QStringLiteral("serialNumber"), h.robot.serialNumber}};
}

QJsonObject encodePosition(const AgvPosition& p) {
    return QJsonObject{{QStringLiteral("x"), p.x},
                       {QStringLiteral("y"), p.y},
                       {QStringLiteral("theta"), p.theta},
                       {QStringLiteral("mapId"), p.mapId},
                       {QStringLiteral("positionInitialized"), p.positionInitialized}};
}

QJsonObject encodeVelocity(const Velocity& v) {
    return QJsonObject{
        {QStringLiteral("vx"), v.vx}, {QStringLiteral("vy"), v.vy}, {QStringLiteral("omega"), v.omega}};
}

DecodeFailure failure(const RobotKey& robot, Vda5050Topic topic, QString field, QString message,
                      QString hint) {
    return DecodeFailure{robot, toString(topic), std::move(field), std::move(message), std::move(hint)};
}

} // namespace

QString TopicScheme::topic(const RobotKey& robot, Vda5050Topic t) const {
    return QStringLiteral("%1/%2/%3/%4/%5")
        .arg(interfaceName, majorVersion, robot.manufacturer, robot.serialNumber, toString(t));
}

QString TopicScheme::filter(Vda5050Topic t) const {
    return QStringLiteral("%1/%2/+/+/%3").arg(interfaceName, majorVersion, toString(t));
}

std::optional<ParsedTopic> parseTopic(const QString& topic, const TopicScheme& scheme) {
    const QStringList parts = topic.split(QLatin1Char('/'));
    if (parts.size() != 5 || parts[0] != scheme.interfaceName || parts[1] != scheme.majorVersion ||
        parts[2].isEmpty() || parts[3].isEmpty())
        return std::nullopt;
    const auto t = vda5050TopicFromString(parts[4]);
    if (!t)
        return std::nullopt;
    return ParsedTopic{{parts[2], parts[3]}, *t};
}

QString DecodeFailure::toString() const {
    QString who = robot.isEmpty() ? QStringLiteral("unknown robot") : robot.toString();
    QString text = QStringLiteral("%1, %2: ").arg(who, topic.isEmpty() ? QStringLiteral("?") : topic);
    if (!field.isEmpty())
        text += field + QStringLiteral(": ");
    return text + message;
}

std::variant<Vda5050Report, DecodeFailure> decodeVda5050(const QString& topic, const QByteArray& payload,
                                                         const TopicScheme& scheme) {
    const auto parsed = parseTopic(topic, scheme);
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(payload, &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject()) {
        const RobotKey robot = parsed ? parsed->robot : RobotKey{};
        return DecodeFailure{
            robot, parsed ? toString(parsed->topic) : topic, QString(),
            error.error != QJsonParseError::NoError
                ? QStringLiteral("not JSON: %1 at byte %2").arg(error.errorString()).arg(error.offset)
                : QStringLiteral("not a JSON object"),
            QStringLiteral("the payload must be one UTF-8 JSON object")};
    }
    return decodeVda5050(topic, doc.object(), scheme);
}

std::variant<Vda5050Report, DecodeFailure> decodeVda5050(const QString& topic, const QJsonObject& message,
                                                         const TopicScheme& scheme) {
    const auto parsed = parseTopic(topic, scheme);
    if (!parsed)
        return DecodeFailure{
            {},
            topic,
            QString(),
            QStringLiteral("not a VDA 5050 topic Waymark reads"),
            QStringLiteral("expected %1/%2/<manufacturer>/<serialNumber>/connection|state|visualization")
                .arg(scheme.interfaceName, scheme.majorVersion)};
    if (parsed->topic != Vda5050Topic::Connection && parsed->topic != Vda5050Topic::State &&
        parsed->topic != Vda5050Topic::Visualization)
        return failure(parsed->robot, parsed->topic, QString(),
                       QStringLiteral("robots do not send this topic"),
                       QStringLiteral("order and instantActions go to the robot, not from it"));

    const QJsonValue version = message.value(QStringLiteral("version"));
    const JsonSchema* schema =
        version.isString() ? vda5050Schema(parsed->topic, version.toString()) : nullptr;
    if (!version.isString())
        return failure(parsed->robot, parsed->topic, QStringLiteral("version"),
                       QStringLiteral("missing or not a string"), headerHint());
    if (!schema)
        return failure(parsed->robot, parsed->topic, QStringLiteral("version"),
                       QStringLiteral("protocol version %1 is not supported").arg(version.toString()),
                       QStringLiteral("Waymark speaks VDA 5050 2.0 and 2.1"));
    if (const auto violation = schema->validate(message))
        return failure(parsed->robot, parsed->topic, violation->path, violation->message,
                       QStringLiteral("see the official %1 schema for VDA 5050 %2")
                           .arg(toString(parsed->topic), vda5050SchemaVersion(version.toString())));

    const MessageHeader header = decodeHeader(message);
    // Visualization has no required header fields in the schema; the topic names the robot then.
    const bool headerNamesRobot =
        !header.robot.manufacturer.isEmpty() || !header.robot.serialNumber.isEmpty();
    if (headerNamesRobot && !(header.robot == parsed->robot))
        return failure(parsed->robot, parsed->topic, QStringLiteral("manufacturer/serialNumber"),
                       QStringLiteral("the message is from %1 but arrived on the topic of %2")
                           .arg(header.robot.toString(), parsed->robot.toString()),
                       QStringLiteral("a robot publishes on its own topics only"));
    switch (parsed->topic) {
    case Vda5050Topic::Connection: {
        ConnectionReport c;
        c.header = header;
        const QString state = message.value(QStringLiteral("connectionState")).toString();
        c.state = state == QLatin1String("ONLINE")    ? ConnectionState::Online
                  : state == QLatin1String("OFFLINE") ? ConnectionState::Offline
                                                      : ConnectionState::ConnectionBroken;
        return Vda5050Report{c};
    }
    case Vda5050Topic::State:
        return Vda5050Report{decodeState(message)};
    default: {
        VisualizationReport v;
        v.header = header;
        v.header.robot = parsed->robot;
        v.position = decodePosition(message);
        v.velocity = decodeVelocity(message);
        return Vda5050Report{v};
    }
    }
}

QString toString(ConnectionState state) {
    switch (state) {
    case ConnectionState::Online:
        return QStringLiteral("ONLINE");
    case ConnectionState::Offline:
        return QStringLiteral("OFFLINE");
    case ConnectionState::ConnectionBroken:
        return QStringLiteral("CONNECTIONBROKEN");
    }
    return {};
}

QString vda5050Timestamp(const QDateTime& time) {
    return (time.isValid() ? time : QDateTime::currentDateTimeUtc()).toUTC().toString(Qt::ISODateWithMs);
}

QJsonObject encodeConnection(const ConnectionReport& report) {
    QJsonObject o = encodeHeader(report.header);
    o.insert(QStringLiteral("connectionState"), toString(report.state));
    return o;
}

QJsonObject encodeState(const StateReport& s) {
    QJsonObject o = encodeHeader(s.header);
    o.insert(QStringLiteral("orderId"), s.orderId);
    o.insert(QStringLiteral("orderUpdateId"), s.orderUpdateId);
    o.insert(QStringLiteral("lastNodeId"), s.lastNodeId);
    o.insert(QStringLiteral("lastNodeSequenceId"), s.lastNodeSequenceId);
    QJsonArray nodes;
    for (const NodeStateReport& n : s.nodeStates)
        nodes.append(QJsonObject{{QStringLiteral("nodeId"), n.nodeId},
                                 {QStringLiteral("sequenceId"), n.sequenceId},
                                 {QStringLiteral("released"), n.released}});
    o.insert(QStringLiteral("nodeStates"), nodes);
    o.insert(QStringLiteral("edgeStates"), QJsonArray());
    o.insert(QStringLiteral("actionStates"), QJsonArray());
    o.insert(QStringLiteral("driving"), s.driving);
    o.insert(QStringLiteral("paused"), s.paused);
    o.insert(QStringLiteral("operatingMode"), s.operatingMode);
    if (s.position)
        o.insert(QStringLiteral("agvPosition"), encodePosition(*s.position));
    if (s.velocity)
        o.insert(QStringLiteral("velocity"), encodeVelocity(*s.velocity));
    o.insert(QStringLiteral("batteryState"), QJsonObject{{QStringLiteral("batteryCharge"), s.batteryCharge},
                                                         {QStringLiteral("charging"), s.charging}});
    QJsonArray errors;
    for (const RobotError& e : s.errors) {
        QJsonObject error{{QStringLiteral("errorType"), e.type},
                          {QStringLiteral("errorLevel"), e.level == ErrorLevel::Fatal
                                                             ? QStringLiteral("FATAL")
                                                             : QStringLiteral("WARNING")}};
        if (!e.description.isEmpty())
            error.insert(QStringLiteral("errorDescription"), e.description);
        errors.append(error);
    }
    o.insert(QStringLiteral("errors"), errors);
    QJsonArray information;
    if (s.pressureHpa)
        information.append(
            QJsonObject{{QStringLiteral("infoType"), QStringLiteral("BAROMETRIC_PRESSURE")},
                        {QStringLiteral("infoLevel"), QStringLiteral("INFO")},
                        {QStringLiteral("infoDescription"), QString::number(*s.pressureHpa, 'f', 2)}});
    o.insert(QStringLiteral("information"), information);
    o.insert(QStringLiteral("safetyState"),
             QJsonObject{{QStringLiteral("eStop"), s.eStop},
                         {QStringLiteral("fieldViolation"), s.fieldViolation}});
    return o;
}

QJsonObject encodeVisualization(const VisualizationReport& v) {
    QJsonObject o = encodeHeader(v.header);
    if (v.position)
        o.insert(QStringLiteral("agvPosition"), encodePosition(*v.position));
    if (v.velocity)
        o.insert(QStringLiteral("velocity"), encodeVelocity(*v.velocity));
    return o;
}

} // namespace waymark
