#pragma once

#include "pressure_simulator.h"

#include "model/floor_segmentation.h"

#include <QString>

#include <vector>

namespace waymark::sim {

/// One cell of the segmentation matrix: a simulated climb through six floors 0.3 hPa apart, and how
/// the default segmentation did on it against the simulator's exact ground truth.
struct MatrixCell {
    double rateHz = 1;
    double stayS = 30;
    Transport transport = Transport::Elevator;
    double driftHpaPerDay = 0;
    std::uint64_t seed = 1;
    // Results.
    std::size_t samples = 0;
    int floorsTrue = 0;
    int floorsFound = 0;
    bool visitsRight = false;        ///< every stay's middle lies in the floor of its rank
    double maxBoundaryErrorS = -1;   ///< over all transition ends; −1 when the transitions do not pair up
    double longestRideS = 0;         ///< the longest true transition (a staircase takes a while)
    double maxPressureErrorHpa = -1; ///< floor means against the stays' true mean pressure
    QString error;                   ///< when the segmentation failed
    /// 6 floors, every stay on its floor, floor means within 0.05 hPa of the truth, and every transition
    /// end within max(boundaryToleranceS, 10 % of the longest transition) of the truth: the ends of a
    /// slow climb are less sharp than a cabin's.
    /// 6 floors, every stay on its floor, floor means within 0.05 hPa of the truth, and every transition
    /// end within max(boundaryToleranceS, 10 % of the longest transition) of the truth: the ends of a
    /// slow climb are less sharp than a cabin's.
    bool passed(double boundaryToleranceS) const;
};

/// The grid of cells: every rate × stay × transport × drift.
struct MatrixSpec {
    std::vector<double> ratesHz{1, 10, 100};
    std::vector<double> staysS{10, 30, 300, 3600};
    std::vector<Transport> transports{Transport::Elevator, Transport::Stairs};
    std::vector<double> driftsHpaPerDay{0, 2};
    std::uint64_t seed = 1;
};

/// Simulates and segments one cell (phone-like sensor: 1.5 Pa noise, rounded to 0.01 hPa, uneven
/// timestamps, HVAC spikes in the cabin; stays drawn within ±20 % of the cell's length).
MatrixCell evaluateCell(MatrixCell cell, const SegmentationParameters& parameters = {});

std::vector<MatrixCell> evaluateMatrix(const MatrixSpec& spec, const SegmentationParameters& parameters = {});

/// The matrix as a text table, one line per cell.
QString matrixTable(const std::vector<MatrixCell>& cells, double boundaryToleranceS);

QString toString(Transport transport);

} // namespace waymark::sim
