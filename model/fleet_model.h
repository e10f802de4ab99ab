#pragma once

#include "robot_report.h"

#include <QHash>
#include <QObject>

#include <atomic>
#include <deque>
#include <functional>
#include <limits>
#include <mutex>
#include <optional>
#include <vector>

namespace waymark {

/// Milliseconds on some monotonic or wall clock; injectable so that tests fake time and replays run on
/// recorded time.
using Clock = std::function<qint64()>;
Clock systemClock();

struct TrailPoint {
    qint64 timeMs = 0;
    QString mapId;
    double x = 0.0;
    double y = 0.0;
};

/// Everything known about one robot.
struct RobotStatus {
    RobotKey key;
    std::optional<ConnectionState> connection;
    std::optional<AgvPosition> position;
    std::optional<Velocity> velocity;
    std::optional<double> batteryCharge;
    bool charging = false;
    bool driving = false;
    bool paused = false;
    QString operatingMode;
    QList<RobotError> errors;
    QString eStop;
    bool fieldViolation = false;
    QString orderId;
    QString lastNodeId;
    std::optional<double> pressureHpa;
    qint64 lastMessageMs = 0;
    qint64 messages = 0;
    std::deque<TrailPoint> trail; ///< bounded, oldest first

    bool hasFatalError() const;
};

enum class Liveness { Live, Stale, Lost };

/// Message counts of a link.
struct MessageCounts {
    qint64 received = 0; ///< accepted into the model
    qint64 rejected = 0; ///< malformed, failed validation, oversized
    qint64 dropped = 0;  ///< valid but shed under load (high-rate visualization only)
    qint64 excess = 0;   ///< valid but from new robots over the limits on new robots (see MessageIngest)
};

/// The fleet as the links report it: one entry per robot. Transports apply messages from their own
/// threads; the GUI takes snapshots. `dataArrived` is emitted once per batch (when the model goes from
/// clean to dirty), not per message, so a flood of messages cannot flood the GUI's event queue.
class FleetModel : public QObject {
    Q_OBJECT

public:
    explicit FleetModel(Clock clock = systemClock(), QObject* parent = nullptr);

    void setStaleAfterMs(qint64 ms) { m_staleAfterMs = ms; }
    void setLostAfterMs(qint64 ms) { m_lostAfterMs = ms; }
    qint64 staleAfterMs() const { return m_staleAfterMs; }
    qint64 lostAfterMs() const { return m_lostAfterMs; }
    void setTrailLength(std::size_t points);
    /// The floor of each local map (map id -> floor id): robots on other maps are "on an unknown map".
    void setMapFloors(QHash<QString, QString> mapFloors);
    /// Floors by mean pressure (hPa), for robots that report a barometer: the nearest is their floor.
    void setFloorPressures(QHash<QString, double> floorPressures);

    // Thread-safe.
    void apply(const ConnectionReport& report);
    void apply(const StateReport& report);
    void apply(const VisualizationReport& report);
    void countRejected();
    void countDropped();
    void countExcess();
    bool contains(const RobotKey& key) const;
    std::size_t robotCount() const;
    void clear();

    /// Every robot, sorted by key, with (at most) the last `trailPoints` points of its trail: the views
    /// draw a short tail, and copying whole trails of a large fleet 30 times a second costs more than
    /// drawing it.
    std::vector<RobotStatus>
    snapshot(std::size_t trailPoints = std::numeric_limits<std::size_t>::max()) const;
    std::optional<RobotStatus> robot(const RobotKey& key) const;
    MessageCounts counts() const;
    qint64 now() const { return m_clock(); }
    Liveness liveness(const RobotStatus& robot) const;
    /// The robot's floor: from its map, else from its pressure; empty when unknown.
    QString floorOf(const RobotStatus& robot) const;
    /// True when the map id is not one of the project's local maps.
    bool isUnknownMap(const QString& mapId) const;
    /// Clears the dirty mark; the next apply emits dataArrived again.
    void markSeen() { m_dirty.store(false); }

    enum class ReportKind { Connection, State, Visualization };
    using AppliedObserver = std::function<void(ReportKind, const MessageHeader&)>;
    /// Instrumentation (the live-link benchmark measures receive-to-model latency with it): called on the
    /// applying thread right after each message is in the model. Set it before messages flow.
    void setAppliedObserver(AppliedObserver observer) { m_observer = std::move(observer); }

Q_SIGNALS:
    void dataArrived();

private:
    void storeState(const StateReport& report);
    RobotStatus& entry(const RobotKey& key);
    void touched(RobotStatus& robot);
    void addTrail(const RobotKey& robot, const AgvPosition& position);
    /// A copy of the robot with the tail of its trail.
    RobotStatus withTrail(const RobotStatus& robot, std::size_t trailPoints) const;

    Clock m_clock;
    mutable std::mutex m_mutex;
    QHash<RobotKey, RobotStatus> m_robots; ///< their trails are kept apart, in m_trails
    QHash<RobotKey, std::deque<TrailPoint>> m_trails;
    QHash<QString, QString> m_mapFloors;
    QHash<QString, double> m_floorPressures;
    MessageCounts m_counts;
    std::size_t m_trailLength = 600;
    qint64 m_staleAfterMs = 2000;
    qint64 m_lostAfterMs = 10000;
    std::atomic<bool> m_dirty{false};
    AppliedObserver m_observer;
};

} // namespace waymark
