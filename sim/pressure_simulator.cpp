#include "pressure_simulator.h"

#include "model/barometry.h"

#include <algorithm>
#include <cmath>
#include <random>

namespace waymark::sim {

namespace {

constexpr double kStartEpochS = 1772438400.0; // 2026-03-02T08:00:00Z

/// Vertical position of the robot over time: piecewise, stays and rides.
struct Phase {
    double start;
    double end;
    double fromZ;
    double toZ;
    bool cabinClosed;
    double rideStart; ///< within [start, end]: when the cabin starts moving
    double rideEnd;
};

/// Height along a trapezoidal ride from `from` to `to` taking [t0, t1] with acceleration phases.
double rideHeight(double from, double to, double t0, double t1, double t) {
    if (t <= t0)
        return from;
    if (t >= t1)
        return to;
    const double T = t1 - t0;
    const double ta = std::min(T / 3.0, 2.0); // acceleration time
    const double vmax = (to - from) / (T - ta);
    const double u = t - t0;
    if (u < ta)
        return from + 0.5 * vmax / ta * u * u;
    if (u > T - ta) {
        const double r = T - u;
        return to - 0.5 * vmax / ta * r * r;
    }
    return from + vmax * (u - ta / 2);
}

struct Simulator {
    const PressureSimOptions& o;
    std::mt19937_64 rng;
    std::normal_distribution<double> normal{0.0, 1.0};
    std::uniform_real_distribution<double> uniform{0.0, 1.0};

    explicit Simulator(const PressureSimOptions& options)
        : o(options)
        , rng(options.seed * 0x9E3779B97F4A7C15ull + 17) {}

    double u(double a, double b) { return a + (b - a) * uniform(rng); }
};

} // namespace

Building steinmanHall() {
    return Building{{{QStringLiteral("1"), 0.0},
                     {QStringLiteral("2"), 4.4},
                     {QStringLiteral("2M"), 7.7},
                     {QStringLiteral("3"), 11.0},
                     {QStringLiteral("4"), 14.6},
                     {QStringLiteral("5"), 18.0},
                     {QStringLiteral("6"), 21.7}}};
}

int steinmanFloorIndex(int number) {
    return number <= 2 ? number - 1 : number; // 2M sits at index 2
}

SimulatedRun simulateRun(const Building& building, const std::vector<int>& visits,
                         const std::vector<double>& stayDurationsS, const PressureSimOptions& o) {
    Simulator sim(o);
    SimulatedRun run;
    run.building = building;
    run.visits = visits;

    // The timeline: stay, (walk in, doors close, ride, doors open, walk out), stay, ...
    std::vector<Phase> phases;
    double t = 0.0;
    for (std::size_t i = 0; i < visits.size(); ++i) {
        const double z = building.floors[std::size_t(visits[i])].elevationM;
        const double stay = stayDurationsS[std::min(i, stayDurationsS.size() - 1)];
        phases.push_back({t, t + stay, z, z, false, 0, 0});
        run.stays.emplace_back(t, t + stay);
        t += stay;
        if (i + 1 == visits.size())
            break;
        const double to = building.floors[std::size_t(visits[i + 1])].elevationM;
        const double closeWait = sim.u(4.0, 12.0);
        const double rideTime = std::abs(to - z) / o.elevatorSpeedMps + 2.0;
        const double openWait = sim.u(3.0, 8.0);
        const double end = t + closeWait + rideTime + openWait;
        phases.push_back({t, end, z, to, true, t + closeWait, t + closeWait + rideTime});
        run.rides.emplace_back(t + closeWait, t + closeWait + rideTime);
        t = end;
    }
    const double duration = t;

    // Spikes of the cabin's HVAC: Gaussian bumps while the doors are closed.
    struct Spike {
        double at, width, amplitudeHpa;
    };
    std::vector<Spike> spikes;
    if (o.hvacSpikes)
        for (const Phase& p : phases) {
            if (!p.cabinClosed)
                continue;
            for (double s = p.start + sim.u(0.5, 3.0); s < p.end - 1.0; s += sim.u(2.0, 6.0))
                spikes.push_back({s, sim.u(0.4, 1.5), sim.u(-0.25, 0.25)});
        }

    const double dt = 1.0 / o.rateHz;
    const auto n = std::size_t(std::floor(duration / dt)) + 1;
    const double driftPerS = (sim.uniform(sim.rng) < 0.5 ? -1 : 1) * o.driftHpaPerDay / 86400.0;
    const double temperatureK = o.temperatureC + barometry::kCelsiusToKelvin;
    run.log.startEpochS = kStartEpochS;
    run.reference.startEpochS = kStartEpochS;
    run.log.timeS.reserve(n);
    run.log.pressureHpa.reserve(n);
    run.reference.timeS.reserve(n);
    run.reference.pressureHpa.reserve(n);
    if (o.logTemperature)
        run.log.temperatureC.reserve(n);

    // Ornstein-Uhlenbeck wander of the indoor pressure (τ = 60 s), one for the robot's, one for the
    // reference's surroundings.
    const double tau = 60.0;
    const double decay = std::exp(-dt / tau);
    const double kick = std::sqrt(1 - decay * decay);
    double indoor = 0.0;
    double indoorRef = 0.0;
    std::size_t phase = 0;
    std::size_t spike = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double time = double(i) * dt;
        while (phase + 1 < phases.size() && time >= phases[phase].end)
            ++phase;
        const Phase& p = phases[phase];
        const double z = p.cabinClosed ? rideHeight(p.fromZ, p.toZ, p.rideStart, p.rideEnd, time) : p.fromZ;
        const double ground = o.groundPressureHpa + driftPerS * time;
        indoor = indoor * decay + kick * o.indoorNoisePa * 0.01 * sim.normal(sim.rng);
        indoorRef = indoorRef * decay + kick * o.indoorNoisePa * 0.01 * sim.normal(sim.rng);
        double pressure = barometry::pressureAbove(ground, z, temperatureK) + indoor;
        while (spike < spikes.size() && spikes[spike].at + 4 * spikes[spike].width < time)
            ++spike;
        for (std::size_t s = spike; s < spikes.size() && spikes[s].at - 4 * spikes[s].width < time; ++s) {
            const double x = (time - spikes[s].at) / spikes[s].width;
            pressure += spikes[s].amplitudeHpa * std::exp(-0.5 * x * x);
        }
        pressure += o.sensorNoisePa * 0.01 * sim.normal(sim.rng);
        run.log.timeS.push_back(time);
        run.log.pressureHpa.push_back(pressure);
        if (o.logTemperature)
            run.log.temperatureC.push_back(o.temperatureC + 0.1 * sim.normal(sim.rng));
        run.reference.timeS.push_back(time);
        run.reference.pressureHpa.push_back(
            barometry::pressureAbove(ground, o.referenceElevationM, temperatureK) + indoorRef +
            o.sensorNoisePa * 0.01 * sim.normal(sim.rng));
    }
    return run;
}

SimulatedRun simulateSteinmanHall(const PressureSimOptions& o) {
    Simulator sim(o);
    const std::vector<int> visits{steinmanFloorIndex(5), steinmanFloorIndex(6), steinmanFloorIndex(4),
                                  steinmanFloorIndex(3), steinmanFloorIndex(2), steinmanFloorIndex(1)};
    // 46.4 minutes in all; about 5 × 21 s in the elevator, the rest shared unevenly by the floors.
    std::vector<double> weights;
    double total = 0.0;
    for (std::size_t i = 0; i < visits.size(); ++i) {
        weights.push_back(sim.u(0.6, 1.4));
        total += weights.back();
    }
    const double exploring = 46.4 * 60.0 - 5 * 21.0;
    std::vector<double> stays;
    for (double w : weights)
        stays.push_back(exploring * w / total);
    PressureSimOptions seeded = o;
    seeded.seed = o.seed + 1000003; // the ride details draw from their own stream
    return simulateRun(steinmanHall(), visits, stays, seeded);
}

SimulatedRun simulateSingleFloor(double durationS, const PressureSimOptions& o) {
    return simulateRun(steinmanHall(), {steinmanFloorIndex(3)}, {durationS}, o);
}

PressureSeries simulateNoiseOnly(double durationS, const PressureSimOptions& o) {
    Simulator sim(o);
    PressureSeries s;
    const double dt = 1.0 / o.rateHz;
    const auto n = std::size_t(std::floor(durationS / dt)) + 1;
    for (std::size_t i = 0; i < n; ++i) {
        s.timeS.push_back(double(i) * dt);
        s.pressureHpa.push_back(o.groundPressureHpa + o.sensorNoisePa * 0.01 * sim.normal(sim.rng));
    }
    return s;
}

SimulatedRun simulateLongRun(double durationS, const PressureSimOptions& o) {
    Simulator sim(o);
    const Building building = steinmanHall();
    std::vector<int> visits;
    std::vector<double> stays;
    double t = 0.0;
    int floor = steinmanFloorIndex(1);
    while (t < durationS + 3600) { // rides are shorter than the 40 s counted: overshoot, then cut
        visits.push_back(floor);
        stays.push_back(sim.u(600.0, 3600.0));
        t += stays.back() + 40.0;
        int next = floor;
        while (next == floor || next == steinmanFloorIndex(2) + 1) // never the mezzanine
            next = int(sim.u(0, double(building.floors.size()) - 1e-9));
        floor = next;
    }
    SimulatedRun run = simulateRun(building, visits, stays, o);
    // Cut to the requested length.
    const auto n = std::min(run.log.size(), std::size_t(std::floor(durationS * o.rateHz)) + 1);
    for (PressureSeries* s : {&run.log, &run.reference}) {
        s->timeS.resize(n);
        s->pressureHpa.resize(n);
        if (!s->temperatureC.empty())
            s->temperatureC.resize(n);
    }
    return run;
}

} // namespace waymark::sim
