#include "message_ingest.h"

namespace waymark {

MessageIngest::MessageIngest(FleetModel& fleet, LinkStatus& status, IngestOptions options)
    : m_fleet(fleet)
    , m_status(status)
    , m_options(std::move(options)) {}

void MessageIngest::reject(const QString& key, const QString& message, const QString& hint) {
    m_fleet.countRejected();
    m_status.report(key, message, hint);
}

MessageIngest::Outcome MessageIngest::ingest(const QString& topic, const QByteArray& payload) {
    if (payload.size() > m_options.maxMessageBytes) {
        const auto parsed = parseTopic(topic, m_options.scheme);
        reject(QStringLiteral("oversized:") + (parsed ? parsed->robot.toString() : topic),
               QStringLiteral("%1: a message of %2 bytes exceeds the limit of %3 bytes")
                   .arg(parsed ? parsed->robot.toString() : topic)
                   .arg(payload.size())
                   .arg(m_options.maxMessageBytes),
               QStringLiteral("VDA 5050 messages are a few kilobytes; check what the robot publishes"));
        return Outcome::Rejected;
    }
    return apply(decodeVda5050(topic, payload, m_options.scheme));
}

MessageIngest::Outcome MessageIngest::ingest(const QString& topic, const QJsonObject& message) {
    return apply(decodeVda5050(topic, message, m_options.scheme));
}

MessageIngest::Outcome MessageIngest::apply(std::variant<Vda5050Report, DecodeFailure> decoded) {
    if (const auto* failure = std::get_if<DecodeFailure>(&decoded)) {
        reject(QStringLiteral("%1:%2:%3").arg(failure->robot.toString(), failure->topic, failure->field),
               failure->toString(), failure->hint);
        return Outcome::Rejected;
    }
    const Vda5050Report& report = std::get<Vda5050Report>(decoded);
    if (const auto* v = std::get_if<VisualizationReport>(&report)) {
        // A token bucket per robot: bursts of up to a second's worth pass (network jitter), a flood does not.
        const qint64 now = m_fleet.now();
        const double rate = m_options.maxVisualizationHz;
        std::lock_guard lock(m_rateMutex);
        auto it = m_buckets.find(v->header.robot);
        if (it == m_buckets.end())
            it = m_buckets.insert(v->header.robot, Bucket{rate, now});
        it->tokens = std::min(rate, it->tokens + double(now - it->lastMs) * rate / 1000.0);
        it->lastMs = now;
        if (it->tokens < 1.0) {
            m_fleet.countDropped();
            return Outcome::Dropped;
        }
        it->tokens -= 1.0;
    }
    std::visit([this](const auto& r) { m_fleet.apply(r); }, report);
    return Outcome::Applied;
}

} // namespace waymark
