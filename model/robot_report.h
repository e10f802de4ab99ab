#pragma once

#include <QDateTime>
#include <QList>
#include <QString>

#include <optional>

namespace waymark {

/// A robot, as VDA 5050 names it: manufacturer and serial number.
struct RobotKey {
    QString manufacturer;
    QString serialNumber;

    QString toString() const { return manufacturer + QLatin1Char('/') + serialNumber; }
    bool isEmpty() const { return manufacturer.isEmpty() && serialNumber.isEmpty(); }
    friend bool operator==(const RobotKey&, const RobotKey&) = default;
};

inline size_t qHash(const RobotKey& key, size_t seed = 0) {
    return qHashMulti(seed, key.manufacturer, key.serialNumber);
}

enum class ConnectionState { Online, Offline, ConnectionBroken };
enum class ErrorLevel { Warning, Fatal };

struct RobotError {
    QString type;
    ErrorLevel level = ErrorLevel::Warning;
    QString description;
    friend bool operator==(const RobotError&, const RobotError&) = default;
};

/// Where a robot is: a pose on one local map (mapId is the local map's id).
struct AgvPosition {
    double x = 0.0;
    double y = 0.0;
    double theta = 0.0;
    QString mapId;
    bool positionInitialized = true;
    friend bool operator==(const AgvPosition&, const AgvPosition&) = default;
};

struct Velocity {
    double vx = 0.0;
    double vy = 0.0;
    double omega = 0.0;
    friend bool operator==(const Velocity&, const Velocity&) = default;
};

/// The header every VDA 5050 message carries.
struct MessageHeader {
    qint64 headerId = 0;
    QDateTime timestamp;
    QString version = QStringLiteral("2.0.0");
    RobotKey robot;
};

struct ConnectionReport {
    MessageHeader header;
    ConnectionState state = ConnectionState::Online;
};

struct NodeStateReport {
    QString nodeId;
    qint64 sequenceId = 0;
    bool released = true;
    friend bool operator==(const NodeStateReport&, const NodeStateReport&) = default;
};

/// What a `state` message says about a robot (the fields Waymark uses).
struct StateReport {
    MessageHeader header;
    QString orderId;
    qint64 orderUpdateId = 0;
    QString lastNodeId;
    qint64 lastNodeSequenceId = 0;
    QList<NodeStateReport> nodeStates;
    bool driving = false;
    bool paused = false;
    QString operatingMode = QStringLiteral("AUTOMATIC");
    std::optional<AgvPosition> position;
    std::optional<Velocity> velocity;
    double batteryCharge = 100.0; ///< percent
    bool charging = false;
    QList<RobotError> errors;
    QString eStop = QStringLiteral("NONE");
    bool fieldViolation = false;
    /// Barometric pressure, when the robot reports one (as an `information` entry of type
    /// BAROMETRIC_PRESSURE whose description is the value in hPa).
    std::optional<double> pressureHpa;
};

struct VisualizationReport {
    MessageHeader header;
    std::optional<AgvPosition> position;
    std::optional<Velocity> velocity;
};

} // namespace waymark
