#pragma once

#include "model/pressure_series.h"

#include <QString>

#include <cstdint>
#include <utility>
#include <vector>

namespace waymark::sim {

/// A storey of a simulated building.
struct SimulatedFloor {
    QString name;
    double elevationM = 0; ///< above the ground floor
};

struct Building {
    std::vector<SimulatedFloor> floors; ///< bottom-up
};

/// Steinman Hall as the thesis describes it (DESIGN.md §6): floors 1 (a tall ground floor), 2, an
/// unvisited mezzanine 2M, 3, 4, 5, 6, unevenly spaced, 0.38–0.53 hPa per storey.
Building steinmanHall();
/// Index into steinmanHall().floors of the floor the thesis calls `number` (1..6).
int steinmanFloorIndex(int number);

/// How the robot (or the person with the phone) changes floors.
enum class Transport {
    Elevator, ///< doors close, a trapezoidal ride, doors open; HVAC spikes while the cabin is closed
    Stairs,   ///< two flights per storey with a landing between them: a slow transition
};

struct PressureSimOptions {
    std::uint64_t seed = 1;
    double rateHz = 1.0;
    double sensorNoisePa = 1.5;  ///< white noise of a cheap barometer (σ)
    double indoorNoisePa = 0.5;  ///< slow indoor pressure wander (HVAC, doors): σ of an OU process
    double driftHpaPerDay = 1.0; ///< weather; its sign is drawn from the seed
    bool hvacSpikes = true;      ///< pressure spikes in the closed elevator cabin
    double hvacSpikeHpa = 0.25;  ///< their largest amplitude (0.25: the thesis's cabin; phones see less)
    double quantisationHpa = 0;  ///< the barometer rounds its output to this step (0: no rounding)
    double timeJitterS = 0;      ///< σ of the timestamps' jitter (phones deliver samples unevenly)
    Transport transport = Transport::Elevator;
    double stairsSPerStorey = 25.0;              ///< climbing time per storey on the stairs
    std::pair<double, double> closeWaitS{4, 12}; ///< doors closing before the cabin moves
    std::pair<double, double> openWaitS{3, 8};   ///< after it stops, until the robot is out
    double groundPressureHpa = 1013.25;
    double temperatureC = 21.0;        ///< the building's air
    bool logTemperature = true;        ///< write a temperature column
    double elevatorSpeedMps = 1.0;     ///< cruise speed
    double referenceElevationM = -3.0; ///< the stationary reference barometer (a basement plant room)
};

/// What the simulator did, to compare a segmentation against.
struct SimulatedRun {
    PressureSeries log;
    PressureSeries reference; ///< the stationary barometer, same clock
    Building building;
    std::vector<int> visits;                      ///< floor indices in visit order
    std::vector<std::pair<double, double>> stays; ///< [start, end] s of each visit
    std::vector<std::pair<double, double>> rides; ///< [start, end] s of the cabin (or the climber) moving
    std::vector<double> stayPressureHpa;          ///< each visit's mean true pressure (no noise, no wander)
};

/// A robot exploring `visits` (floor indices, consecutive ones different) for the given stay durations
/// and riding an elevator between them: doors closing, a trapezoidal ride, doors opening, HVAC spikes
/// while the cabin is closed. The log starts on 2026-03-02 08:00 UTC.
SimulatedRun simulateRun(const Building& building, const std::vector<int>& visits,
                         const std::vector<double>& stayDurationsS, const PressureSimOptions& options);

/// The thesis's run: floors 5, 6, 4, 3, 2, 1 in 46.4 minutes, stays drawn from the seed.
SimulatedRun simulateSteinmanHall(const PressureSimOptions& options);

/// A phone barometer as the apps log it: 1 Hz, 1.5 Pa noise, rounded to 0.01 hPa, uneven timestamps,
/// 1 hPa/day weather, cabin doors of 2–4 s and 1–3 s around rides of about 5 s.
PressureSimOptions phoneOptions(std::uint64_t seed = 1);

/// Floors `storeyHpa` apart (at 21 °C), ground floor first.
Building evenBuilding(int floors, double storeyHpa);

/// Up through every floor of `building`, stays drawn from [minStayS, maxStayS].
SimulatedRun simulateClimb(const Building& building, double minStayS, double maxStayS,
                           const PressureSimOptions& options);

/// A robot staying on one floor for `durationS`.
SimulatedRun simulateSingleFloor(double durationS, const PressureSimOptions& options);

/// Constant pressure plus sensor noise only (no building, no drift, no indoor wander).
PressureSeries simulateNoiseOnly(double durationS, const PressureSimOptions& options);

/// Random stays of 10–60 min over floors of Steinman Hall until `durationS` is filled (for benchmarks).
SimulatedRun simulateLongRun(double durationS, const PressureSimOptions& options);

} // namespace waymark::sim
