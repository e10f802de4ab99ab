#pragma once

#include "link_status.h"
#include "vda5050_codec.h"

#include "model/fleet_model.h"

#include <QHash>

#include <mutex>

namespace waymark {

struct IngestOptions {
    TopicScheme scheme;
    qint64 maxMessageBytes = qint64(1) << 20;
    /// Visualization beyond this rate per robot is shed (and counted); state and connection never are.
    double maxVisualizationHz = 25.0;
    /// Robots not seen before: at most newRobotBurst at once, then newRobotsPerSecond, per manufacturer
    /// and per connection (of the socket link), and never beyond maxRobots in the fleet. Messages of robots
    /// over these limits are dropped and counted as excess: a publisher making up serial numbers cannot
    /// grow the fleet without bound. A gateway bringing a large fleet at once fits in the burst.
    int maxRobots = 5000;
    double newRobotsPerSecond = 20.0;
    double newRobotBurst = 2000.0;
};

/// A token bucket of robots not seen before, for one connection or one manufacturer.
struct NewRobotBudget {
    double tokens = -1.0; ///< negative: not used yet (a full burst)
    qint64 lastMs = 0;
    /// Takes one robot's worth; false when none is left.
    bool take(qint64 nowMs, double perSecond, double burst);
};

/// The path every received message takes, whatever the transport: size limit, JSON, schema, robot,
/// then into the fleet model. Called from transport threads; a bad message is counted, reported in the
/// link's problems and dropped, and nothing else is affected.
class MessageIngest {
public:
    enum class Outcome { Applied, Rejected, Dropped };

    MessageIngest(FleetModel& fleet, LinkStatus& status, IngestOptions options = {});

    /// `connection` is the budget of new robots of the connection the message came on (none for MQTT,
    /// which has one connection to the broker). Excess robots are Dropped.
    Outcome ingest(const QString& topic, const QByteArray& payload, NewRobotBudget* connection = nullptr);
    Outcome ingest(const QString& topic, const QJsonObject& message, NewRobotBudget* connection = nullptr);
    /// A message refused before decoding (by a transport: oversized frame, bad envelope).
    void reject(const QString& key, const QString& message, const QString& hint);

    const IngestOptions& options() const { return m_options; }

private:
    Outcome apply(std::variant<Vda5050Report, DecodeFailure> decoded, NewRobotBudget* connection);
    /// Whether a robot may be added to the fleet (true for one it has); reports the excess.
    bool admit(const RobotKey& robot, NewRobotBudget* connection);

    FleetModel& m_fleet;
    LinkStatus& m_status;
    IngestOptions m_options;
    struct Bucket {
        double tokens = 0.0;
        qint64 lastMs = 0;
    };
    std::mutex m_rateMutex;
    QHash<RobotKey, Bucket> m_buckets;
    /// One per manufacturer of a robot admitted: bounded by the fleet's limit.
    QHash<QString, NewRobotBudget> m_newRobots;
};

} // namespace waymark
