#pragma once

#include "sim_robot.h"

#include "io/live/vda5050_codec.h"

#include <QHash>
#include <QJsonObject>

#include <functional>
#include <memory>

namespace waymark::sim {

struct FleetSimOptions {
    int robots = 3;
    double speedMps = 0.8;
    double visualizationHz = 10.0; ///< up to the tick rate, 100 Hz
    double stateHz = 1.0;          ///< besides the state sent on events
    quint64 seed = 1;
    QString manufacturer = QStringLiteral("waymark-sim");
    TopicScheme scheme;
    WeekTime start = 0.0; ///< the simulated clock at the start, for the schedules
    RobotBehaviour behaviour;
};

/// One message as the simulator sends it.
struct SimMessage {
    int robot = -1; ///< -1: the gateway's own connection message
    Vda5050Topic topic = Vda5050Topic::State;
    QString topicName;
    QByteArray payload; ///< compact JSON
    qint64 simMs = 0;   ///< simulated milliseconds since the start
    int qos = 0;        ///< connection and state 1, visualization 0
    bool retained = false;
};

/// The fleet simulator's core: N robots in a SimWorld, advanced in fixed ticks of 10 ms of simulated
/// time, each robot publishing `visualization` at its rate and `state` at its rate and on events (node
/// reached, map changed, error raised or cleared, order accepted or refused, charging started or ended).
/// Robots publish in staggered phases, so a large fleet sends an even stream, not bursts. Everything but
/// the messages' timestamps follows from the options and the orders received: the same seed gives the
/// same positions. No timers and no transports here (see SimRunner); not thread-safe.
class FleetSimulator {
public:
    static constexpr double kTickS = 0.01;
    static constexpr int kTicksPerSecond = 100;

    /// Fails when the project gives the robots nowhere to go (see SimWorld::create).
    static Result<std::unique_ptr<FleetSimulator>> create(Project project, FleetSimOptions options);

    using Sink = std::function<void(const SimMessage&)>;
    /// Receives every message, on the simulator's thread.
    void setSink(Sink sink) { m_sink = std::move(sink); }
    /// Milliseconds since the epoch for the messages' timestamps; the wall clock by default.
    void setTimestampClock(std::function<qint64()> clock) { m_clock = std::move(clock); }

    /// Advances every robot by one tick and sends what is due.
    void tick();
    qint64 tickCount() const { return m_tick; }
    double simSeconds() const { return double(m_tick) * kTickS; }

    /// Sends a connection message for the robot; ONLINE is followed by a state message.
    void announce(int robot, ConnectionState state);
    void announceAll(ConnectionState state);
    /// The gateway (one MQTT connection for every robot) announces itself as robot "gateway".
    void announceGateway(ConnectionState state);
    /// The CONNECTIONBROKEN message a transport leaves with the broker as its last will (robot -1: the
    /// gateway's), and its topic.
    QByteArray lastWill(int robot);
    QString connectionTopic(int robot) const;
    /// An order as received on a robot's order topic; it takes effect at the next tick. Orders for other
    /// robots are ignored; one that does not decode is refused with a validationError.
    void receiveOrder(const QString& topic, const QJsonObject& message);
    /// The robot with this serial number, -1 when none.
    int robotIndex(const QString& serialNumber) const { return m_bySerial.value(serialNumber, -1); }

    int robotCount() const { return int(m_robots.size()); }
    const SimRobot& robot(int index) const { return m_robots[std::size_t(index)].robot; }
    const SimWorld& world() const { return *m_world; }
    const FleetSimOptions& options() const { return m_options; }
    QString topic(int robot, Vda5050Topic topic) const;

    struct Counts {
        qint64 connection = 0;
        qint64 state = 0;
        qint64 visualization = 0;
        qint64 ordersReceived = 0;
    };
    const Counts& counts() const { return m_counts; }
    /// Messages sent so far by one robot on one topic (= its last header id there).
    qint64 sent(int robot, Vda5050Topic topic) const;

private:
    struct Entry {
        SimRobot robot;
        QString topics[3]; ///< connection, state, visualization
        qint64 headerIds[3] = {0, 0, 0};
        double visualizationPhase = 0.0; ///< in ticks
        double statePhase = 0.0;
    };
    struct PendingOrder {
        int robot = -1;
        std::optional<Order> order;
        QString problem; ///< when it did not decode
    };

    FleetSimulator(std::unique_ptr<SimWorld> world, FleetSimOptions options);
    void send(int robot, Vda5050Topic topic, QByteArray payload);
    void sendState(int robot);
    void sendVisualization(int robot);
    MessageHeader header(int robot, Vda5050Topic topic);
    static bool due(qint64 tick, double hz, double phase);

    std::unique_ptr<SimWorld> m_world;
    FleetSimOptions m_options;
    std::vector<Entry> m_robots;
    QHash<QString, int> m_bySerial;
    QString m_gatewayTopic;
    qint64 m_gatewayHeaderId = 0;
    std::vector<PendingOrder> m_pending;
    std::vector<unsigned> m_events;
    Sink m_sink;
    std::function<qint64()> m_clock;
    qint64 m_tick = 0;
    Counts m_counts;
};

} // namespace waymark::sim
