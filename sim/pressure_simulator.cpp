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
    bool stairs = false;
    double storeys = 1; ///< on the stairs: how many storeys (each with a landing)
};

/// Height on the stairs from `from` to `to` over [t0, t1]: per storey two flights at one speed with a
/// landing of a sixth of the time between them.
double stairsHeight(double from, double to, double t0, double t1, double storeys, double t) {
    if (t <= t0)
        return from;
    if (t >= t1)
        return to;
    const double perStorey = (t1 - t0) / storeys;
    const double u = std::fmod(t - t0, perStorey) / perStorey; // 0..1 within a storey
    const double done = std::floor((t - t0) / perStorey);
    const double landing = 1.0 / 6.0;
    double fraction; // of this storey climbed
    if (u < (1 - landing) / 2)
        fraction = u / (1 - landing);
    else if (u < (1 + landing) / 2)
        fraction = 0.5;
    else
        fraction = (u - landing) / (1 - landing);
    return from + (to - from) * (done + fraction) / storeys;
}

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
        const bool stairs = o.transport == Transport::Stairs;
        const double storeys = std::abs(visits[i + 1] - visits[i]);
        const double closeWait = stairs ? sim.u(2.0, 5.0) : sim.u(o.closeWaitS.first, o.closeWaitS.second);
        const double rideTime = stairs ? storeys * o.stairsSPerStorey * sim.u(0.85, 1.15)
                                       : std::abs(to - z) / o.elevatorSpeedMps + 2.0;
        const double openWait = stairs ? sim.u(2.0, 5.0) : sim.u(o.openWaitS.first, o.openWaitS.second);
        const double end = t + closeWait + rideTime + openWait;
        phases.push_back({t, end, z, to, !stairs, t + closeWait, t + closeWait + rideTime, stairs,
                          std::max(1.0, storeys)});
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
                spikes.push_back({s, sim.u(0.4, 1.5), sim.u(-o.hvacSpikeHpa, o.hvacSpikeHpa)});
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
    std::vector<double> truthSum(visits.size(), 0.0), truthCount(visits.size(), 0.0);
    auto jitter = [&] { return o.timeJitterS > 0 ? o.timeJitterS * sim.normal(sim.rng) : 0.0; };
    std::size_t phase = 0;
    std::size_t spike = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const double time = double(i) * dt;
        while (phase + 1 < phases.size() && time >= phases[phase].end)
            ++phase;
        const Phase& p = phases[phase];
        const double z = p.stairs ? stairsHeight(p.fromZ, p.toZ, p.rideStart, p.rideEnd, p.storeys, time)
                         : p.cabinClosed ? rideHeight(p.fromZ, p.toZ, p.rideStart, p.rideEnd, time)
                                         : p.fromZ;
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
        if (o.quantisationHpa > 0)
            pressure = std::round(pressure / o.quantisationHpa) * o.quantisationHpa;
        if (phase % 2 == 0) { // a stay
            truthSum[phase / 2] += barometry::pressureAbove(ground, z, temperatureK);
            ++truthCount[phase / 2];
        }
        run.log.timeS.push_back(i == 0 ? 0.0 : std::max(run.log.timeS.back(), time + jitter()));
        run.log.pressureHpa.push_back(pressure);
        if (o.logTemperature)
            run.log.temperatureC.push_back(o.temperatureC + 0.1 * sim.normal(sim.rng));
        run.reference.timeS.push_back(time);
        run.reference.pressureHpa.push_back(
            barometry::pressureAbove(ground, o.referenceElevationM, temperatureK) + indoorRef +
            o.sensorNoisePa * 0.01 * sim.normal(sim.rng));
    }
    for (std::size_t v = 0; v < visits.size(); ++v)
        run.stayPressureHpa.push_back(truthSum[v] / std::max(1.0, truthCount[v]));
    return run;
}

PressureSimOptions phoneOptions(std::uint64_t seed) {
    PressureSimOptions o;
    o.seed = seed;
    o.rateHz = 1.0;
    o.sensorNoisePa = 1.5;
    o.quantisationHpa = 0.01;
    o.timeJitterS = 0.02;
    o.driftHpaPerDay = 1.0;
    o.closeWaitS = {2.0, 4.0};
    o.openWaitS = {1.0, 3.0};
    o.hvacSpikeHpa = 0.06;
    return o;
}

Building evenBuilding(int floors, double storeyHpa) {
    Building b;
    // Height per hPa at 21 °C near 1013 hPa (hypsometric equation).
    const double storeyM = barometry::heightAboveM(1013.25, 1013.25 - storeyHpa, 294.15);
    for (int f = 0; f < floors; ++f)
        b.floors.push_back({QString::number(f), f * storeyM});
    return b;
}

SimulatedRun simulateClimb(const Building& building, double minStayS, double maxStayS,
                           const PressureSimOptions& o) {
    Simulator sim(o);
    std::vector<int> visits;
    std::vector<double> stays;
    for (int f = 0; f < int(building.floors.size()); ++f) {
        visits.push_back(f);
        stays.push_back(sim.u(minStayS, maxStayS));
    }
    PressureSimOptions seeded = o;
    seeded.seed = o.seed + 7777;
    return simulateRun(building, visits, stays, seeded);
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
