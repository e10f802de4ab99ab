#pragma once

#include "vda5050_schemas.h"

#include "model/robot_report.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include <variant>

namespace waymark {

/// How topics are named: `<interface>/<major version>/<manufacturer>/<serialNumber>/<topic>`.
struct TopicScheme {
    QString interfaceName = QStringLiteral("uagv");
    QString majorVersion = QStringLiteral("v2");

    QString topic(const RobotKey& robot, Vda5050Topic topic) const;
    /// The subscription filter for one topic of every robot: "uagv/v2/+/+/state".
    QString filter(Vda5050Topic topic) const;
};

struct ParsedTopic {
    RobotKey robot;
    Vda5050Topic topic;
};
/// Splits a topic; nullopt when it is not one of `scheme`'s.
std::optional<ParsedTopic> parseTopic(const QString& topic, const TopicScheme& scheme);

using Vda5050Report = std::variant<ConnectionReport, StateReport, VisualizationReport>;

/// Why a message was refused: which robot and topic (as far as known), which field, what was wrong, and a
/// hint for whoever runs that robot.
struct DecodeFailure {
    RobotKey robot;
    QString topic;
    QString field;
    QString message;
    QString hint;
    QString toString() const;
};

/// Decodes and validates a message received on `topic` against the official schema of the version it
/// declares; unknown extra fields are tolerated. The header's robot must be the topic's robot.
std::variant<Vda5050Report, DecodeFailure> decodeVda5050(const QString& topic, const QByteArray& payload,
                                                         const TopicScheme& scheme = {});
std::variant<Vda5050Report, DecodeFailure> decodeVda5050(const QString& topic, const QJsonObject& message,
                                                         const TopicScheme& scheme = {});

/// Messages as a robot (the simulator) sends them; they validate against the official schemas.
QJsonObject encodeConnection(const ConnectionReport& report);
QJsonObject encodeState(const StateReport& report);
QJsonObject encodeVisualization(const VisualizationReport& report);

QString toString(ConnectionState state);
QString vda5050Timestamp(const QDateTime& time);

} // namespace waymark
