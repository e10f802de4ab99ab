#pragma once

#include "floor_segmentation.h"
#include "pressure_series.h"
#include "result.h"
#include "trajectory.h"

#include <QStringList>

#include <cstddef>
#include <utility>
#include <vector>

namespace waymark {

enum class MapQuantity { Pressure, Temperature };

struct PressureMapParameters {
    MapQuantity quantity = MapQuantity::Pressure;
    double radiusM = 1.0;      ///< each sample spreads over this radius around where it was taken
    double cellM = 0.25;       ///< the layer's cell size
    double maxPoseGapS = 2.0;  ///< a sample between poses further apart than this has no position
    double standStillM = 0.75; ///< a transition during which the robot moved less is an elevator ride
    double clusterM = 2.0;     ///< rides closer than this are one elevator candidate
    int floorOrder = -1;       ///< the floor whose samples make the layer; −1: where most samples are
};

/// The gridded layer: cells of cellM from (originX, originY) (map frame, the lower-left corner of cell
/// (0, 0)), row 0 at the bottom; NaN where no sample lies within the radius.
struct QuantityGrid {
    double originX = 0;
    double originY = 0;
    double cellM = 0;
    int width = 0;
    int height = 0;
    std::vector<float> values;
    std::size_t cellsWithValue = 0;
    double min = 0, max = 0, mean = 0, stddev = 0;

    float at(int column, int row) const {
        return values[std::size_t(row) * std::size_t(width) + std::size_t(column)];
    }
};

/// A place where the pressure changed floors while the robot stood still: an elevator, probably.
struct ElevatorCandidate {
    double x = 0;
    double y = 0;
    double spreadM = 0; ///< the largest distance of a ride's positions from this place
    std::vector<std::pair<double, double>> rides;  ///< [start, end] s (log time) of each ride here
    std::vector<std::pair<int, int>> floorsJoined; ///< floor orders (from, to) of each ride
};

struct PressureMap {
    QuantityGrid grid;
    std::vector<ElevatorCandidate> candidates;
    int floorOrder = -1;            ///< the floor the layer shows
    std::size_t samplesMatched = 0; ///< samples with a position on the path
    std::size_t samplesUsed = 0;    ///< of those, on the layer's floor and not in a transition
    std::size_t samplesOffPath = 0; ///< outside the path's time or in a gap of it
    bool alignedByClock = false;    ///< log and path by their absolute clocks (else both from their start)
    QStringList notes;
};

/// The pressure (or temperature) map of thesis §4.5: every sample of `log` placed where the path was at
/// its time (positions interpolated between poses), the samples of one floor's stays spread over a
/// radius onto a grid (Gaussian weights, σ = radius/2); and the elevator candidates, the transitions of
/// `segmentation` during which the robot stood still, clustered by place. `log` should already have the
/// weather removed (correctDrift) when a reference barometer exists. A path whose times are seconds since
/// 1970 is matched to the log by the clocks; otherwise both are aligned by their first samples.
Result<PressureMap> buildPressureMap(const PressureSeries& log, const Trajectory& path,
                                     const Segmentation& segmentation,
                                     const PressureMapParameters& parameters);

} // namespace waymark
