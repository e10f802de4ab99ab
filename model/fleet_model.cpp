#include "fleet_model.h"

#include <QDateTime>

#include <cmath>
#include <limits>
#include <tuple>

namespace waymark {

Clock systemClock() {
    return [] { return QDateTime::currentMSecsSinceEpoch(); };
}

bool RobotStatus::hasFatalError() const {
    return std::any_of(errors.begin(), errors.end(),
                       [](const RobotError& e) { return e.level == ErrorLevel::Fatal; });
}

FleetModel::FleetModel(Clock clock, QObject* parent)
    : QObject(parent)
    , m_clock(std::move(clock)) {}

void FleetModel::setTrailLength(std::size_t points) {
    std::lock_guard lock(m_mutex);
    m_trailLength = points;
    for (std::deque<TrailPoint>& trail : m_trails)
        while (trail.size() > m_trailLength)
            trail.pop_front();
}

void FleetModel::setMapFloors(QHash<QString, QString> mapFloors) {
    std::lock_guard lock(m_mutex);
    m_mapFloors = std::move(mapFloors);
}

void FleetModel::setFloorPressures(QHash<QString, double> floorPressures) {
    std::lock_guard lock(m_mutex);
    m_floorPressures = std::move(floorPressures);
}

RobotStatus& FleetModel::entry(const RobotKey& key) {
    auto it = m_robots.find(key);
    if (it == m_robots.end()) {
        it = m_robots.insert(key, RobotStatus{});
        it->key = key;
    }
    return *it;
}

void FleetModel::touched(RobotStatus& robot) {
    robot.lastMessageMs = m_clock();
    ++robot.messages;
    ++m_counts.received;
    if (!m_dirty.exchange(true))
        Q_EMIT dataArrived();
}

void FleetModel::addTrail(const RobotKey& robot, const AgvPosition& p) {
    std::deque<TrailPoint>& trail = m_trails[robot];
    // A new point only when the robot moved a little or changed map: a parked robot keeps a short trail.
    if (!trail.empty()) {
        const TrailPoint& last = trail.back();
        if (last.mapId == p.mapId && std::hypot(last.x - p.x, last.y - p.y) < 0.05)
            return;
    }
    trail.push_back({m_clock(), p.mapId, p.x, p.y});
    while (trail.size() > m_trailLength)
        trail.pop_front();
}

RobotStatus FleetModel::withTrail(const RobotStatus& robot, std::size_t trailPoints) const {
    RobotStatus copy = robot;
    const auto it = m_trails.constFind(robot.key);
    if (it != m_trails.cend() && trailPoints > 0) {
        const std::size_t n = std::min(trailPoints, it->size());
        copy.trail.assign(it->end() - std::ptrdiff_t(n), it->end());
    }
    return copy;
}

void FleetModel::apply(const ConnectionReport& report) {
    {
        std::lock_guard lock(m_mutex);
        RobotStatus& r = entry(report.header.robot);
        r.connection = report.state;
        touched(r);
    }
    if (m_observer)
        m_observer(ReportKind::Connection, report.header);
}

void FleetModel::apply(const StateReport& report) {
    storeState(report);
    if (m_observer)
        m_observer(ReportKind::State, report.header);
}

void FleetModel::storeState(const StateReport& report) {
    std::lock_guard lock(m_mutex);
    RobotStatus& r = entry(report.header.robot);
    // A state message from a robot means it is online, even if its connection message was lost.
    if (!r.connection || *r.connection != ConnectionState::Online)
        r.connection = ConnectionState::Online;
    if (report.position) {
        r.position = report.position;
        addTrail(r.key, *report.position);
    }
    if (report.velocity)
        r.velocity = report.velocity;
    r.batteryCharge = report.batteryCharge;
    r.charging = report.charging;
    r.driving = report.driving;
    r.paused = report.paused;
    r.operatingMode = report.operatingMode;
    r.errors = report.errors;
    r.eStop = report.eStop;
    r.fieldViolation = report.fieldViolation;
    r.orderId = report.orderId;
    r.lastNodeId = report.lastNodeId;
    if (report.pressureHpa)
        r.pressureHpa = report.pressureHpa;
    touched(r);
}

void FleetModel::apply(const VisualizationReport& report) {
    {
        std::lock_guard lock(m_mutex);
        RobotStatus& r = entry(report.header.robot);
        if (report.position) {
            r.position = report.position;
            addTrail(r.key, *report.position);
        }
        if (report.velocity)
            r.velocity = report.velocity;
        touched(r);
    }
    if (m_observer)
        m_observer(ReportKind::Visualization, report.header);
}

void FleetModel::countRejected() {
    std::lock_guard lock(m_mutex);
    ++m_counts.rejected;
}

void FleetModel::countDropped() {
    std::lock_guard lock(m_mutex);
    ++m_counts.dropped;
}

void FleetModel::countExcess() {
    std::lock_guard lock(m_mutex);
    ++m_counts.excess;
}

bool FleetModel::contains(const RobotKey& key) const {
    std::lock_guard lock(m_mutex);
    return m_robots.contains(key);
}

std::size_t FleetModel::robotCount() const {
    std::lock_guard lock(m_mutex);
    return std::size_t(m_robots.size());
}

void FleetModel::clear() {
    std::lock_guard lock(m_mutex);
    m_robots.clear();
    m_trails.clear();
    m_counts = {};
}

std::vector<RobotStatus> FleetModel::snapshot(std::size_t trailPoints) const {
    std::lock_guard lock(m_mutex);
    std::vector<RobotStatus> out;
    out.reserve(std::size_t(m_robots.size()));
    for (const RobotStatus& r : m_robots)
        out.push_back(withTrail(r, trailPoints));
    std::sort(out.begin(), out.end(), [](const RobotStatus& a, const RobotStatus& b) {
        return std::tie(a.key.manufacturer, a.key.serialNumber) <
               std::tie(b.key.manufacturer, b.key.serialNumber);
    });
    return out;
}

std::optional<RobotStatus> FleetModel::robot(const RobotKey& key) const {
    std::lock_guard lock(m_mutex);
    const auto it = m_robots.find(key);
    if (it == m_robots.end())
        return std::nullopt;
    return withTrail(*it, std::numeric_limits<std::size_t>::max());
}

MessageCounts FleetModel::counts() const {
    std::lock_guard lock(m_mutex);
    return m_counts;
}

Liveness FleetModel::liveness(const RobotStatus& robot) const {
    const qint64 age = m_clock() - robot.lastMessageMs;
    if (age >= m_lostAfterMs)
        return Liveness::Lost;
    if (age >= m_staleAfterMs)
        return Liveness::Stale;
    return Liveness::Live;
}

bool FleetModel::isUnknownMap(const QString& mapId) const {
    std::lock_guard lock(m_mutex);
    return !m_mapFloors.contains(mapId);
}

QString FleetModel::floorOf(const RobotStatus& robot) const {
    std::lock_guard lock(m_mutex);
    if (robot.position)
        if (const auto it = m_mapFloors.find(robot.position->mapId); it != m_mapFloors.end())
            return *it;
    if (robot.pressureHpa && !m_floorPressures.isEmpty()) {
        QString best;
        double bestDistance = std::numeric_limits<double>::infinity();
        for (auto it = m_floorPressures.begin(); it != m_floorPressures.end(); ++it)
            if (const double d = std::abs(it.value() - *robot.pressureHpa); d < bestDistance) {
                bestDistance = d;
                best = it.key();
            }
        return best;
    }
    return {};
}

} // namespace waymark
