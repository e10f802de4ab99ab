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
};

/// The path every received message takes, whatever the transport: size limit, JSON, schema, robot,
/// then into the fleet model. Called from transport threads; a bad message is counted, reported in the
/// link's problems and dropped, and nothing else is affected.
class MessageIngest {
public:
    enum class Outcome { Applied, Rejected, Dropped };

    MessageIngest(FleetModel& fleet, LinkStatus& status, IngestOptions options = {});

    Outcome ingest(const QString& topic, const QByteArray& payload);
    Outcome ingest(const QString& topic, const QJsonObject& message);
    /// A message refused before decoding (by a transport: oversized frame, bad envelope).
    void reject(const QString& key, const QString& message, const QString& hint);

    const IngestOptions& options() const { return m_options; }

private:
    Outcome apply(std::variant<Vda5050Report, DecodeFailure> decoded);

    FleetModel& m_fleet;
    LinkStatus& m_status;
    IngestOptions m_options;
    struct Bucket {
        double tokens = 0.0;
        qint64 lastMs = 0;
    };
    std::mutex m_rateMutex;
    QHash<RobotKey, Bucket> m_buckets;
};

} // namespace waymark
