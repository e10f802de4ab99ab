#include "sim_robot.h"

#include <algorithm>
#include <cmath>

namespace waymark::sim {

namespace {

constexpr double kWarningMeanS = 150.0;
constexpr double kFatalMeanS = 1800.0;
constexpr double kOrderErrorS = 5.0;      // an order refusal stays in the state this long
constexpr double kAfterOrderDwellS = 2.0; // before the robot resumes errands of its own
constexpr double kRetryErrandS = 10.0;    // when no errand could be planned
constexpr int kErrandTries = 10;

/// To `decimals` places, so that messages carry short numbers (a tenth of a millimetre is plenty).
double rounded(double value, int decimals) {
    const double scale = std::pow(10.0, decimals);
    return std::round(value * scale) / scale;
}

} // namespace

SimRobot::SimRobot(RobotKey key, quint64 seed, RobotBehaviour behaviour)
    : m_key(std::move(key))
    , m_random(seed)
    , m_behaviour(behaviour) {
    if (m_behaviour.errorRate > 0) {
        m_nextWarningS = m_random.exponential(kWarningMeanS / m_behaviour.errorRate);
        m_nextFatalS = m_random.exponential(kFatalMeanS / m_behaviour.errorRate);
    }
}

void SimRobot::place(const SimWorld& world) {
    const Poi& poi = *world.destinations()[m_random.below(world.destinations().size())];
    m_mapId = poi.mapId;
    m_position = {poi.pose.x, poi.pose.y};
    m_theta = normalizeAngle(poi.pose.theta);
    m_atNode = m_atPoi = m_lastNodeId = poi.id;
    m_battery = m_random.between(35.0, 100.0);
    m_dwellS = m_random.between(0.0, 3.0);
}

bool SimRobot::isRiding() const {
    return m_active && m_step < m_plan.steps.size() && m_stepStarted &&
           m_plan.steps[m_step].kind == PlanStep::Kind::Ride;
}

bool SimRobot::blocked() const {
    return std::any_of(m_errors.begin(), m_errors.end(), [](const ActiveError& e) { return e.stops; });
}

QList<RobotError> SimRobot::errors() const {
    QList<RobotError> list;
    for (const ActiveError& e : m_errors)
        list << e.error;
    return list;
}

Whereabouts SimRobot::whereabouts() const {
    return {m_mapId, m_position, m_theta, m_atNode};
}

void SimRobot::raise(ActiveError error) {
    for (ActiveError& e : m_errors)
        if (e.error.type == error.error.type) { // the same fault again: it lasts longer
            e.clearsAt = std::max(e.clearsAt, error.clearsAt);
            return;
        }
    m_errors.push_back(std::move(error));
}

unsigned SimRobot::updateErrors(double now) {
    unsigned events = 0;
    if (m_behaviour.errorRate > 0 && now >= m_nextWarningS) {
        if (m_random.uniform() < 0.6)
            raise({{QStringLiteral("obstacleDetected"), ErrorLevel::Warning,
                    QStringLiteral("an obstacle in the protective field; waiting for the way to clear")},
                   now + m_random.between(3.0, 8.0),
                   true,
                   true});
        else
            raise({{QStringLiteral("localizationDegraded"), ErrorLevel::Warning,
                    QStringLiteral("few scan matches; driving on with reduced confidence")},
                   now + m_random.between(2.0, 6.0),
                   false,
                   false});
        m_nextWarningS = now + m_random.exponential(kWarningMeanS / m_behaviour.errorRate);
        events |= ErrorsChanged;
    }
    if (m_behaviour.errorRate > 0 && now >= m_nextFatalS) {
        raise({{QStringLiteral("laserScannerFault"), ErrorLevel::Fatal,
                QStringLiteral("safety laser scanner not responding; stopped until it recovers")},
               now + m_random.between(20.0, 60.0),
               true,
               false});
        m_nextFatalS = now + m_random.exponential(kFatalMeanS / m_behaviour.errorRate);
        events |= ErrorsChanged;
    }
    const auto cleared = std::remove_if(m_errors.begin(), m_errors.end(),
                                        [now](const ActiveError& e) { return now >= e.clearsAt; });
    if (cleared != m_errors.end()) {
        m_errors.erase(cleared, m_errors.end());
        events |= ErrorsChanged;
    }
    return events;
}

unsigned SimRobot::updateBattery(double dt) {
    if (m_charging) {
        m_battery = std::min(100.0, m_battery + m_behaviour.chargePerMin * dt / 60.0);
        if (m_battery >= m_behaviour.fullBattery) {
            m_charging = false;
            m_dwellS = kAfterOrderDwellS;
            return ChargingChanged;
        }
        return 0;
    }
    const double drain = m_speed > 0 ? m_behaviour.drainDrivingPerMin : m_behaviour.drainIdlePerMin;
    m_battery = std::max(0.0, m_battery - drain * dt / 60.0);
    return 0;
}

unsigned SimRobot::update(SimWorld& world, double now, WeekTime week, double dt) {
    m_now = now;
    unsigned events = updateErrors(now);
    m_speed = 0.0;
    if (m_active)
        events |= advance(world, week, dt);
    else if (m_dwellS > 0)
        m_dwellS -= dt;
    else if (!m_charging && !blocked())
        events |= startErrand(world, week);
    events |= updateBattery(dt);
    return events;
}

unsigned SimRobot::startPlan(Plan plan) {
    m_plan = std::move(plan);
    m_active = true;
    m_step = 0;
    m_stepStarted = false;
    m_nextNode = 0;
    m_orderId = m_plan.orderId;
    m_orderUpdateId = m_plan.orderUpdateId;
    m_dwellS = 0.0;
    unsigned events = PlanStarted;
    if (m_charging) {
        m_charging = false;
        events |= ChargingChanged;
    }
    if (m_plan.startsAtFirstNode && !m_plan.nodes.empty())
        events |= reach(0);
    return events;
}

unsigned SimRobot::startErrand(SimWorld& world, WeekTime week) {
    const Whereabouts here = whereabouts();
    if (m_battery < m_behaviour.lowBattery) {
        // The charger it gets to soonest; where there is none (or none it can reach) it charges in place.
        std::optional<Plan> best;
        double bestS = 0.0;
        const bool atCharger = std::any_of(world.chargers().begin(), world.chargers().end(),
                                           [this](const Poi* c) { return c->id == m_atPoi; });
        for (const Poi* charger : world.chargers()) {
            if (atCharger)
                break;
            auto plan = planErrand(world, here, *charger, week);
            if (!plan)
                continue;
            double s = 0.0;
            for (const PlanStep& step : plan.value().steps) {
                if (step.kind == PlanStep::Kind::Ride)
                    s += step.nominalS;
                else if (step.path)
                    for (std::size_t i = 1; i < step.path->size(); ++i)
                        s += distance((*step.path)[i - 1], (*step.path)[i]) / world.speedMps();
            }
            if (!best || s < bestS) {
                best = std::move(plan).value();
                bestS = s;
            }
        }
        if (!best) {
            m_charging = true;
            return ChargingChanged;
        }
        best->orderId = QStringLiteral("%1-errand-%2").arg(m_key.serialNumber).arg(++m_errands);
        return startPlan(std::move(*best));
    }
    const auto& destinations = world.destinations();
    for (int attempt = 0; attempt < kErrandTries; ++attempt) {
        const Poi* goal = destinations[m_random.below(destinations.size())];
        if (goal->id == m_atPoi)
            continue;
        auto plan = planErrand(world, here, *goal, week);
        if (!plan)
            continue;
        plan.value().orderId = QStringLiteral("%1-errand-%2").arg(m_key.serialNumber).arg(++m_errands);
        return startPlan(std::move(plan).value());
    }
    m_dwellS = kRetryErrandS;
    return 0;
}

unsigned SimRobot::reach(int node) {
    const PlanNode& n = m_plan.nodes[std::size_t(node)];
    m_lastNodeId = n.id;
    m_lastNodeSequenceId = n.sequenceId;
    m_atNode = n.id;
    m_nextNode = std::size_t(node) + 1;
    return NodeReached;
}

unsigned SimRobot::finishPlan(const SimWorld& world) {
    m_active = false;
    m_nextNode = m_plan.nodes.size();
    if (m_plan.ordered) {
        // Where an order ends at a POI, the next errand leaves from it.
        m_atPoi = world.poi(m_atNode) ? m_atNode : QString();
        m_dwellS = kAfterOrderDwellS;
        return 0;
    }
    m_atPoi = m_plan.goalPoi;
    if (m_plan.charge) {
        m_charging = true;
        return ChargingChanged;
    }
    m_dwellS = m_random.between(5.0, 20.0); // loading, unloading
    return 0;
}

unsigned SimRobot::advance(SimWorld& world, WeekTime week, double dt) {
    unsigned events = 0;
    // Instant steps (a map switch, a drive already at its end) do not use up the time step.
    while (m_step < m_plan.steps.size()) {
        const PlanStep& step = m_plan.steps[m_step];
        bool done = false;
        switch (step.kind) {
        case PlanStep::Kind::Drive: {
            const std::vector<Point2D>& path = *step.path;
            if (!m_stepStarted) {
                m_stepStarted = true;
                m_segment = 0;
                // A crowded map (a schedule's window) slows the robot down by its multiplier.
                m_stepSpeed = world.speedMps() / world.multiplierAt(step.profile, week);
            }
            if (blocked())
                return events;
            double left = m_stepSpeed * dt;
            while (left > 0 && m_segment + 1 < path.size()) {
                const Point2D target = path[m_segment + 1];
                const double d = distance(m_position, target);
                if (d > 1e-9)
                    m_theta = std::atan2(target.y - m_position.y, target.x - m_position.x);
                if (left >= d) {
                    m_position = target;
                    ++m_segment;
                    left -= d;
                } else {
                    m_position.x += (target.x - m_position.x) * left / d;
                    m_position.y += (target.y - m_position.y) * left / d;
                    left = 0;
                }
                m_speed = m_stepSpeed;
                m_atNode.clear();
                m_atPoi.clear();
            }
            done = m_segment + 1 >= path.size();
            if (done && step.finalTheta)
                m_theta = normalizeAngle(*step.finalTheta);
            break;
        }
        case PlanStep::Kind::Switch:
            m_mapId = step.mapId;
            m_position = step.to;
            m_theta = normalizeAngle(m_theta + step.theta);
            events |= MapChanged;
            done = true;
            break;
        case PlanStep::Kind::Ride:
            if (!m_stepStarted) {
                m_stepStarted = true;
                m_rideTotalS = m_rideLeftS = world.travelTime(step.profile, step.nominalS, week);
                m_rideFromMap = m_mapId;
            }
            m_rideLeftS -= dt;
            if (m_rideLeftS > 0)
                return events;
            m_mapId = step.mapId; // out of the cabin at the other end
            m_position = step.to;
            m_theta = normalizeAngle(step.theta);
            events |= MapChanged;
            done = true;
            break;
        }
        if (!done)
            return events;
        if (step.reaches >= 0)
            events |= reach(step.reaches);
        ++m_step;
        m_stepStarted = false;
        if (step.kind == PlanStep::Kind::Ride && m_orderAfterRide) {
            const Order order = *m_orderAfterRide;
            m_orderAfterRide.reset();
            return events | receiveOrder(world, order, m_now);
        }
        if (step.kind == PlanStep::Kind::Drive && m_speed > 0)
            return events; // the time step went into driving
    }
    return events | finishPlan(world);
}

unsigned SimRobot::refuseOrder(const QString& errorType, const QString& description, double now) {
    raise({{errorType, ErrorLevel::Warning, description}, now + kOrderErrorS, false, false});
    return ErrorsChanged;
}

unsigned SimRobot::receiveOrder(SimWorld& world, const Order& given, double now) {
    Order order = given;
    const bool update = m_plan.ordered && order.orderId == m_orderId;
    if (update && order.orderUpdateId == m_orderUpdateId)
        return 0; // the same order again (a resend)
    if (update && order.orderUpdateId < m_orderUpdateId)
        return refuseOrder(QStringLiteral("orderUpdateError"),
                           QStringLiteral("order “%1”: update %2 is older than update %3")
                               .arg(order.orderId)
                               .arg(order.orderUpdateId)
                               .arg(m_orderUpdateId),
                           now);
    if (isRiding()) { // in the cabin: the order starts where it gets out
        m_orderAfterRide = order;
        return 0;
    }
    if (update) // an update repeats the nodes already traversed
        order.nodes.erase(
            std::remove_if(order.nodes.begin(), order.nodes.end(),
                           [this](const OrderNode& n) { return n.sequenceId < m_lastNodeSequenceId; }),
            order.nodes.end());
    auto planned = planOrder(world, whereabouts(), order);
    if (const auto* refusal = std::get_if<OrderRefusal>(&planned))
        return refuseOrder(refusal->errorType,
                           QStringLiteral("order “%1”: %2").arg(order.orderId, refusal->description), now);
    return startPlan(std::get<Plan>(std::move(planned)));
}

StateReport SimRobot::state(const SimWorld& world) const {
    StateReport s;
    s.header.robot = m_key;
    s.orderId = m_orderId;
    s.orderUpdateId = m_orderUpdateId;
    s.lastNodeId = m_lastNodeId;
    s.lastNodeSequenceId = m_lastNodeSequenceId;
    if (m_active)
        for (std::size_t i = m_nextNode; i < m_plan.nodes.size(); ++i)
            s.nodeStates.push_back({m_plan.nodes[i].id, m_plan.nodes[i].sequenceId, true});
    s.driving = m_speed > 0;
    const VisualizationReport v = visualization();
    s.position = v.position;
    s.velocity = v.velocity;
    s.batteryCharge = rounded(m_battery, 2);
    s.charging = m_charging;
    for (const ActiveError& e : m_errors) {
        s.errors << e.error;
        s.fieldViolation = s.fieldViolation || e.fieldViolation;
    }
    // A barometer: the floor's mean pressure, and in a cabin the way between the two floors'.
    const std::optional<double> here = world.pressureHpa(isRiding() ? m_rideFromMap : m_mapId);
    if (isRiding()) {
        const std::optional<double> there = world.pressureHpa(m_plan.steps[m_step].mapId);
        const double progress = m_rideTotalS > 0 ? 1.0 - std::max(0.0, m_rideLeftS) / m_rideTotalS : 1.0;
        if (here && there)
            s.pressureHpa = rounded(*here + (*there - *here) * progress, 2);
    } else if (here) {
        s.pressureHpa = *here;
    }
    return s;
}

VisualizationReport SimRobot::visualization() const {
    VisualizationReport v;
    v.header.robot = m_key;
    v.position =
        AgvPosition{rounded(m_position.x, 4), rounded(m_position.y, 4), rounded(m_theta, 4), m_mapId, true};
    v.velocity = Velocity{rounded(m_speed, 3), 0.0, 0.0};
    return v;
}

} // namespace waymark::sim
