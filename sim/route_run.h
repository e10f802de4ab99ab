#pragma once

#include "pressure_simulator.h"

#include "model/pressure_map.h"
#include "model/project.h"
#include "model/result.h"

namespace waymark::sim {

struct RouteRunOptions {
    double speedMps = 0.5;             ///< driving speed along the planned path
    double poseRateHz = 10;            ///< poses per second in the trajectory
    double warmRoomC = 2.0;            ///< the first POI's room is this much warmer (σ = roomRadiusM) ...
    double roomOverpressureHpa = 0.02; ///< ... and kept at this overpressure (an isolation room)
    double roomRadiusM = 3.0;
};

/// A pressure log with the robot's path beside it.
struct RouteRun {
    SimulatedRun run;
    Trajectory path;  ///< map-frame positions, absolute times (the log's clock)
    Point2D elevator; ///< where it rode (the switching node it used)
};

/// A robot driving the routes of a project on map `mapId`: from a switching node (the elevator) through
/// every POI of the map and back, the shortest paths on the grid (straight where none exists), then
/// standing in the elevator while it rides one floor up (down from the top floor), the same tour there
/// in the same frame (the floors stacked), and back. Floors come from the project (elevations, else
/// 3.5 m per storey by order). The first POI's room is warmer and at a slight overpressure, so the maps
/// show something; the log's temperature column follows it.
Result<RouteRun> simulateRouteRun(const Project& project, const QString& mapId,
                                  const PressureSimOptions& pressure, const RouteRunOptions& options = {});

} // namespace waymark::sim
