#pragma once

#include "sim_plan.h"

#include "model/robot_report.h"

#include <cmath>
#include <random>

namespace waymark::sim {

/// How the robots behave; the simulator's options hand these to every robot.
struct RobotBehaviour {
    double drainDrivingPerMin = 0.5; ///< battery percent per minute while driving
    double drainIdlePerMin = 0.1;    ///< ... while standing
    double chargePerMin = 5.0;       ///< ... gained on the charger
    double lowBattery = 25.0;        ///< below this the next errand is to a charger
    double fullBattery = 95.0;       ///< charging stops here
    /// Scales how often errors occur (0: never). At 1 a robot meets a WARNING every 2.5 minutes on
    /// average and a FATAL every 30.
    double errorRate = 1.0;
};

/// A robot's own random numbers, from its seed alone: what one robot does does not depend on how many
/// others there are. Built on mt19937_64, whose output the standard fixes.
class RobotRandom {
public:
    explicit RobotRandom(quint64 seed)
        : m_engine(seed) {}
    double uniform() { return double(m_engine() >> 11) * 0x1.0p-53; }
    double between(double a, double b) { return a + (b - a) * uniform(); }
    double exponential(double mean) { return -mean * std::log1p(-uniform()); }
    std::size_t below(std::size_t n) { return std::size_t(uniform() * double(n)) % n; }

private:
    std::mt19937_64 m_engine;
};

/// One simulated robot: where it is, the plan it follows (an errand of its own, or an order), its
/// battery and its errors. `update` advances it by one step of simulated time.
class SimRobot {
public:
    /// What happened in a step that is worth a state message at once.
    enum Event : unsigned {
        NodeReached = 1,
        MapChanged = 2,
        ErrorsChanged = 4,
        PlanStarted = 8, ///< an order accepted, or an errand of its own begun
        ChargingChanged = 16,
    };

    SimRobot(RobotKey key, quint64 seed, RobotBehaviour behaviour);

    /// Puts the robot at a random destination of the world with a random charge, before the first step.
    void place(const SimWorld& world);
    /// Advances by `dt` seconds to simulated time `now` (seconds since the start; `week` the same moment
    /// as a time of the week, for schedules). Returns the events (bits of Event).
    unsigned update(SimWorld& world, double now, WeekTime week, double dt);
    /// An order from master control: the robot drops what it does and drives it, or refuses it with an
    /// error in its state (orderError, noRouteError, orderUpdateError). Returns the events.
    unsigned receiveOrder(SimWorld& world, const Order& order, double now);
    /// An order that did not even decode: reported as a validation error.
    unsigned refuseOrder(const QString& errorType, const QString& description, double now);

    const RobotKey& key() const { return m_key; }
    /// The state message's content (header left for the sender to fill) and the visualization's.
    StateReport state(const SimWorld& world) const;
    VisualizationReport visualization() const;

    const QString& mapId() const { return m_mapId; }
    Point2D position() const { return m_position; }
    double battery() const { return m_battery; }
    bool isCharging() const { return m_charging; }
    bool isRiding() const;
    const QString& orderId() const { return m_orderId; }
    const QString& lastNodeId() const { return m_lastNodeId; }
    QList<RobotError> errors() const;
    int errandsStarted() const { return m_errands; }

private:
    struct ActiveError {
        RobotError error;
        double clearsAt = 0.0;
        bool stops = false; ///< the robot stands still while it lasts
        bool fieldViolation = false;
    };

    unsigned updateErrors(double now);
    unsigned updateBattery(double dt);
    unsigned advance(SimWorld& world, WeekTime week, double dt);
    unsigned startPlan(Plan plan);
    unsigned startErrand(SimWorld& world, WeekTime week);
    unsigned reach(int node);
    unsigned finishPlan(const SimWorld& world);
    void raise(ActiveError error);
    bool blocked() const;
    Whereabouts whereabouts() const;

    RobotKey m_key;
    RobotRandom m_random;
    double m_now = 0.0; ///< simulated seconds at the last update
    RobotBehaviour m_behaviour;

    QString m_mapId;
    Point2D m_position;
    double m_theta = 0.0;
    double m_speed = 0.0;
    double m_battery = 100.0;
    bool m_charging = false;
    QString m_atNode; ///< the node it stands at, empty once it moves off it
    QString m_atPoi;  ///< the POI it stands at
    double m_dwellS = 0.0;

    bool m_active = false; ///< following m_plan
    Plan m_plan;
    std::size_t m_step = 0;
    bool m_stepStarted = false;
    std::size_t m_segment = 0;
    double m_stepSpeed = 0.0;
    double m_rideTotalS = 0.0;
    double m_rideLeftS = 0.0;
    QString m_rideFromMap;
    std::size_t m_nextNode = 0; ///< the first node of the plan not reached yet
    std::optional<Order> m_orderAfterRide;

    QString m_orderId;
    qint64 m_orderUpdateId = 0;
    QString m_lastNodeId;
    qint64 m_lastNodeSequenceId = 0;
    int m_errands = 0;

    std::vector<ActiveError> m_errors;
    double m_nextWarningS = 0.0;
    double m_nextFatalS = 0.0;
};

} // namespace waymark::sim
