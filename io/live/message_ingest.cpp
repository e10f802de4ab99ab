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

bool NewRobotBudget::take(qint64 nowMs, double perSecond, double burst) {
    tokens = tokens < 0 ? burst : std::min(burst, tokens + double(nowMs - lastMs) * perSecond / 1000.0);
    lastMs = nowMs;
    if (tokens < 1.0)
        return false;
    tokens -= 1.0;
    return true;
}

MessageIngest::Outcome MessageIngest::ingest(const QString& topic, const QByteArray& payload,
                                             NewRobotBudget* connection) {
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
    return apply(decodeVda5050(topic, payload, m_options.scheme), connection);
}

MessageIngest::Outcome MessageIngest::ingest(const QString& topic, const QJsonObject& message,
                                             NewRobotBudget* connection) {
    return apply(decodeVda5050(topic, message, m_options.scheme), connection);
}

bool MessageIngest::admit(const RobotKey& robot, NewRobotBudget* connection) {
    if (m_fleet.contains(robot))
        return true;
    const qint64 now = m_fleet.now();
    QString why;
    {
        std::lock_guard lock(m_rateMutex);
        const double rate = m_options.newRobotsPerSecond, burst = m_options.newRobotBurst;
        if (m_fleet.robotCount() >= std::size_t(std::max(0, m_options.maxRobots)))
            why = QStringLiteral("the fleet has reached its limit of %1 robots").arg(m_options.maxRobots);
        else if (connection && !connection->take(now, rate, burst))
            why = QStringLiteral("its connection brings new robots faster than %1 a second").arg(rate);
        else if (!m_newRobots[robot.manufacturer].take(now, rate, burst))
            why = QStringLiteral("manufacturer “%1” brings new robots faster than %2 a second")
                      .arg(robot.manufacturer)
                      .arg(rate);
    }
    // Two transports admitting at the same moment may take the fleet one robot past the limit each.
    if (why.isEmpty())
        return true;
    m_fleet.countExcess();
    m_status.report(QStringLiteral("robots:excess:") + robot.manufacturer,
                    QStringLiteral("messages of new robots of “%1” dropped: %2 (last: %3)")
                        .arg(robot.manufacturer, why, robot.serialNumber),
                    QStringLiteral("a publisher making up serial numbers? Otherwise raise the limits on new "
                                   "robots (see Security in the README)"));
    return false;
}

MessageIngest::Outcome MessageIngest::apply(std::variant<Vda5050Report, DecodeFailure> decoded,
                                            NewRobotBudget* connection) {
    if (const auto* failure = std::get_if<DecodeFailure>(&decoded)) {
        reject(QStringLiteral("%1:%2:%3").arg(failure->robot.toString(), failure->topic, failure->field),
               failure->toString(), failure->hint);
        return Outcome::Rejected;
    }
    const Vda5050Report& report = std::get<Vda5050Report>(decoded);
    if (!admit(std::visit([](const auto& r) { return r.header.robot; }, report), connection))
        return Outcome::Dropped;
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
