#include "fleet_simulator.h"

#include "vda5050_writer.h"

#include <QDateTime>

#include <cmath>

namespace waymark::sim {

namespace {

quint64 splitMix(quint64 x) {
    x += 0x9e3779b97f4a7c15ull;
    x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
    x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
    return x ^ (x >> 31);
}

int slot(Vda5050Topic topic) {
    return topic == Vda5050Topic::Connection ? 0 : topic == Vda5050Topic::State ? 1 : 2;
}

} // namespace

Result<std::unique_ptr<FleetSimulator>> FleetSimulator::create(Project project, FleetSimOptions options) {
    auto world = SimWorld::create(std::move(project), options.speedMps);
    if (!world)
        return world.error();
    return std::unique_ptr<FleetSimulator>(new FleetSimulator(std::move(world).value(), std::move(options)));
}

FleetSimulator::FleetSimulator(std::unique_ptr<SimWorld> world, FleetSimOptions options)
    : m_world(std::move(world))
    , m_options(std::move(options))
    , m_clock([] { return QDateTime::currentMSecsSinceEpoch(); }) {
    const int n = std::max(0, m_options.robots);
    m_robots.reserve(std::size_t(n));
    const double visualizationPeriod = double(kTicksPerSecond) / m_options.visualizationHz;
    const double statePeriod = double(kTicksPerSecond) / m_options.stateHz;
    for (int i = 0; i < n; ++i) {
        const RobotKey key{m_options.manufacturer, QStringLiteral("robot-%1").arg(i + 1)};
        Entry e{SimRobot(key, splitMix(m_options.seed * 0x100000001b3ull + quint64(i)), m_options.behaviour),
                {m_options.scheme.topic(key, Vda5050Topic::Connection),
                 m_options.scheme.topic(key, Vda5050Topic::State),
                 m_options.scheme.topic(key, Vda5050Topic::Visualization)},
                {0, 0, 0},
                visualizationPeriod * double(i) / double(n),
                statePeriod * double(i) / double(n)};
        e.robot.place(*m_world);
        m_bySerial.insert(key.serialNumber, i);
        m_robots.push_back(std::move(e));
    }
    m_gatewayTopic =
        m_options.scheme.topic({m_options.manufacturer, QStringLiteral("gateway")}, Vda5050Topic::Connection);
    m_events.assign(m_robots.size(), 0);
}

QString FleetSimulator::topic(int robot, Vda5050Topic topic) const {
    if (topic == Vda5050Topic::Order || topic == Vda5050Topic::InstantActions)
        return m_options.scheme.topic(m_robots[std::size_t(robot)].robot.key(), topic);
    return m_robots[std::size_t(robot)].topics[slot(topic)];
}

QString FleetSimulator::connectionTopic(int robot) const {
    return robot < 0 ? m_gatewayTopic : m_robots[std::size_t(robot)].topics[0];
}

qint64 FleetSimulator::sent(int robot, Vda5050Topic topic) const {
    return m_robots[std::size_t(robot)].headerIds[slot(topic)];
}

MessageHeader FleetSimulator::header(int robot, Vda5050Topic topic) {
    MessageHeader h;
    h.headerId = ++m_robots[std::size_t(robot)].headerIds[slot(topic)];
    h.timestamp = QDateTime::fromMSecsSinceEpoch(m_clock(), Qt::UTC);
    h.robot = m_robots[std::size_t(robot)].robot.key();
    return h;
}

void FleetSimulator::send(int robot, Vda5050Topic topic, QByteArray payload) {
    SimMessage m;
    m.robot = robot;
    m.topic = topic;
    m.topicName = robot < 0 ? m_gatewayTopic : m_robots[std::size_t(robot)].topics[slot(topic)];
    m.payload = std::move(payload);
    m.simMs = qint64(std::llround(simSeconds() * 1000.0));
    m.qos = topic == Vda5050Topic::Visualization ? 0 : 1;
    m.retained = topic == Vda5050Topic::Connection;
    switch (topic) {
    case Vda5050Topic::Connection:
        ++m_counts.connection;
        break;
    case Vda5050Topic::State:
        ++m_counts.state;
        break;
    default:
        ++m_counts.visualization;
        break;
    }
    if (m_sink)
        m_sink(m);
}

void FleetSimulator::sendState(int robot) {
    StateReport s = m_robots[std::size_t(robot)].robot.state(*m_world);
    s.header = header(robot, Vda5050Topic::State);
    send(robot, Vda5050Topic::State, writeState(s));
}

void FleetSimulator::sendVisualization(int robot) {
    VisualizationReport v = m_robots[std::size_t(robot)].robot.visualization();
    v.header = header(robot, Vda5050Topic::Visualization);
    send(robot, Vda5050Topic::Visualization, writeVisualization(v));
}

void FleetSimulator::announce(int robot, ConnectionState state) {
    ConnectionReport c;
    c.header = header(robot, Vda5050Topic::Connection);
    c.state = state;
    send(robot, Vda5050Topic::Connection, writeConnection(c));
    if (state == ConnectionState::Online)
        sendState(robot);
}

void FleetSimulator::announceAll(ConnectionState state) {
    for (int i = 0; i < robotCount(); ++i)
        announce(i, state);
}

void FleetSimulator::announceGateway(ConnectionState state) {
    ConnectionReport c;
    c.header.headerId = ++m_gatewayHeaderId;
    c.header.timestamp = QDateTime::fromMSecsSinceEpoch(m_clock(), Qt::UTC);
    c.header.robot = {m_options.manufacturer, QStringLiteral("gateway")};
    c.state = state;
    ++m_counts.connection;
    if (m_sink)
        m_sink(SimMessage{-1, Vda5050Topic::Connection, m_gatewayTopic, writeConnection(c),
                          qint64(std::llround(simSeconds() * 1000.0)), 1, true});
}

QByteArray FleetSimulator::lastWill(int robot) {
    ConnectionReport c;
    if (robot < 0) {
        c.header.headerId = ++m_gatewayHeaderId;
        c.header.timestamp = QDateTime::fromMSecsSinceEpoch(m_clock(), Qt::UTC);
        c.header.robot = {m_options.manufacturer, QStringLiteral("gateway")};
    } else {
        c.header = header(robot, Vda5050Topic::Connection);
    }
    c.state = ConnectionState::ConnectionBroken;
    return writeConnection(c);
}

void FleetSimulator::receiveOrder(const QString& topic, const QJsonObject& message) {
    const auto parsed = parseTopic(topic, m_options.scheme);
    if (!parsed || parsed->topic != Vda5050Topic::Order ||
        parsed->robot.manufacturer != m_options.manufacturer)
        return;
    const int robot = robotIndex(parsed->robot.serialNumber);
    if (robot < 0)
        return;
    ++m_counts.ordersReceived;
    auto decoded = decodeOrder(topic, message, m_options.scheme);
    if (const auto* failure = std::get_if<DecodeFailure>(&decoded))
        m_pending.push_back({robot, std::nullopt, failure->toString()});
    else
        m_pending.push_back({robot, std::get<Order>(std::move(decoded)), {}});
}

bool FleetSimulator::due(qint64 tick, double hz, double phase) {
    // A message whenever the count of periods since the phase goes up: the rate is exact on average for
    // any rate up to the tick rate.
    const double perTick = hz * kTickS;
    return std::floor((double(tick) + phase) * perTick) > std::floor((double(tick - 1) + phase) * perTick);
}

void FleetSimulator::tick() {
    ++m_tick;
    const double now = simSeconds();
    const WeekTime week = m_options.start + now;
    for (const PendingOrder& p : m_pending) {
        SimRobot& r = m_robots[std::size_t(p.robot)].robot;
        m_events[std::size_t(p.robot)] |=
            p.order ? r.receiveOrder(*m_world, *p.order, now)
                    : r.refuseOrder(QStringLiteral("validationError"), p.problem, now);
    }
    m_pending.clear();
    for (std::size_t i = 0; i < m_robots.size(); ++i)
        m_events[i] |= m_robots[i].robot.update(*m_world, now, week, kTickS);
    for (int i = 0; i < robotCount(); ++i) {
        Entry& e = m_robots[std::size_t(i)];
        if (due(m_tick, m_options.visualizationHz, e.visualizationPhase))
            sendVisualization(i);
        if (m_events[std::size_t(i)] || due(m_tick, m_options.stateHz, e.statePhase))
            sendState(i);
        m_events[std::size_t(i)] = 0;
    }
}

} // namespace waymark::sim
