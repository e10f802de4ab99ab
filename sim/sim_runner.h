#pragma once

#include "sim_transport.h"

#include <QElapsedTimer>
#include <QFile>
#include <QObject>
#include <QTimer>

#include <functional>
#include <memory>
#include <optional>

namespace waymark::sim {

/// Runs a FleetSimulator in real time (or faster, by a time scale): a 10 ms timer advances simulated
/// time with the wall clock, tick by tick, and hands every message to the transport (if any) and the
/// recording (if any). Lives on one thread with the simulator and the transport.
class SimRunner : public QObject {
    Q_OBJECT

public:
    explicit SimRunner(FleetSimulator& simulator, QObject* parent = nullptr);
    ~SimRunner() override;

    void setTimeScale(double scale) { m_timeScale = scale; }
    /// Stops by itself after this many simulated seconds.
    void setDuration(std::optional<double> seconds) { m_duration = seconds; }
    void setTransport(std::unique_ptr<SimTransport> transport);
    /// Also writes every message the robots send as a JSON line {"t_ms": simulated ms, "topic", "message"}.
    Status setRecording(const QString& path);
    /// Called for every message just before the transport gets it (instrumentation: the benchmark
    /// notes when each was sent).
    void setObserver(std::function<void(const SimMessage&)> observer) { m_observer = std::move(observer); }

    /// Starts the transport and the clock. Without a transport the robots announce themselves at once.
    Status start();
    /// The robots announce OFFLINE, the transport sends what it has and disconnects; emits finished().
    void stop();
    bool isRunning() const { return m_running; }

    const FleetSimulator& simulator() const { return m_simulator; }
    SimTransport* transport() const { return m_transport.get(); }
    qint64 handedOn() const { return m_handedOn; }
    qint64 notHandedOn() const { return m_notHandedOn; }

Q_SIGNALS:
    void finished();
    void problem(const QString& message);

private:
    void onTimer();
    void deliver(const SimMessage& message);

    FleetSimulator& m_simulator;
    std::unique_ptr<SimTransport> m_transport;
    std::function<void(const SimMessage&)> m_observer;
    QFile m_recording;
    QTimer m_timer;
    QElapsedTimer m_wall;
    double m_timeScale = 1.0;
    std::optional<double> m_duration;
    bool m_running = false;
    bool m_warnedLag = false;
    bool m_gatewayAnnounced = false;
    qint64 m_handedOn = 0;
    qint64 m_notHandedOn = 0;
};

} // namespace waymark::sim
