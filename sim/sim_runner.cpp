#include "sim_runner.h"

#include <cmath>

namespace waymark::sim {

namespace {
// Ticks run per timer event at most, so that a time scale far beyond what the machine manages still
// lets the event loop (the transport's sockets) breathe.
constexpr qint64 kMaxTicksPerEvent = 2000;
// Behind real time by this many ticks, the runner says so (once).
constexpr qint64 kLagTicks = 100;
} // namespace

SimRunner::SimRunner(FleetSimulator& simulator, QObject* parent)
    : QObject(parent)
    , m_simulator(simulator) {
    m_timer.setTimerType(Qt::PreciseTimer);
    m_timer.setInterval(int(FleetSimulator::kTickS * 1000));
    connect(&m_timer, &QTimer::timeout, this, &SimRunner::onTimer);
}

SimRunner::~SimRunner() {
    m_simulator.setSink({});
}

void SimRunner::setTransport(std::unique_ptr<SimTransport> transport) {
    m_transport = std::move(transport);
    if (!m_transport)
        return;
    m_transport->setParent(nullptr);
    connect(m_transport.get(), &SimTransport::connected, this, [this](const QList<int>& robots) {
        if (!m_running)
            return;
        for (const int r : robots) {
            if (r >= 0) {
                m_simulator.announce(r, ConnectionState::Online);
            } else {
                m_simulator.announceGateway(ConnectionState::Online);
                m_gatewayAnnounced = true;
            }
        }
    });
    connect(m_transport.get(), &SimTransport::orderReceived, this,
            [this](const QString& topic, const QJsonObject& message) {
                m_simulator.receiveOrder(topic, message);
            });
    connect(m_transport.get(), &SimTransport::problem, this, [this](const QString& text) {
        if (m_running)
            Q_EMIT problem(text);
    });
}

Status SimRunner::setRecording(const QString& path) {
    m_recording.setFileName(path);
    if (!m_recording.open(QIODevice::WriteOnly | QIODevice::Truncate))
        return Error::io(path,
                         QStringLiteral("cannot write the recording: %1").arg(m_recording.errorString()));
    return std::nullopt;
}

void SimRunner::deliver(const SimMessage& message) {
    if (m_observer)
        m_observer(message);
    const bool handedOn = m_transport && m_transport->publish(message);
    ++(handedOn ? m_handedOn : m_notHandedOn);
    if (m_recording.isOpen()) {
        QByteArray line;
        line.reserve(message.payload.size() + message.topicName.size() + 48);
        line += "{\"t_ms\":";
        line += QByteArray::number(message.simMs);
        line += ",\"topic\":\"";
        line += message.topicName.toUtf8(); // the topic scheme's names need no escaping
        line += "\",\"message\":";
        line += message.payload;
        line += "}\n";
        m_recording.write(line);
    }
}

Status SimRunner::start() {
    m_simulator.setSink([this](const SimMessage& m) { deliver(m); });
    m_running = true;
    if (m_transport) {
        if (Status s = m_transport->start()) {
            m_running = false;
            return s;
        }
    } else {
        m_simulator.announceAll(ConnectionState::Online);
    }
    m_wall.start();
    m_timer.start();
    return std::nullopt;
}

void SimRunner::onTimer() {
    const qint64 due =
        qint64(std::floor(double(m_wall.elapsed()) * m_timeScale / (FleetSimulator::kTickS * 1000)));
    const qint64 until = std::min(due, m_simulator.tickCount() + kMaxTicksPerEvent);
    while (m_running && m_simulator.tickCount() < until) {
        m_simulator.tick();
        if (m_duration && m_simulator.simSeconds() >= *m_duration - 1e-9) {
            stop();
            return;
        }
    }
    if (!m_warnedLag && due - m_simulator.tickCount() > kLagTicks) {
        m_warnedLag = true;
        Q_EMIT problem(QStringLiteral("falling behind real time by %1 s: too many robots, too high a rate or "
                                      "time scale for this machine")
                           .arg(double(due - m_simulator.tickCount()) * FleetSimulator::kTickS, 0, 'f', 1));
    }
}

void SimRunner::stop() {
    if (!m_running)
        return;
    m_timer.stop();
    m_simulator.announceAll(ConnectionState::Offline);
    if (m_gatewayAnnounced)
        m_simulator.announceGateway(ConnectionState::Offline);
    m_running = false;
    if (m_transport)
        m_transport->finish();
    if (m_recording.isOpen())
        m_recording.close();
    Q_EMIT finished();
}

} // namespace waymark::sim
