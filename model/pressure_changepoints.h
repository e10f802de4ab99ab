#pragma once

#include "pressure_series.h"

#include <cstddef>
#include <vector>

namespace waymark {

/// The parameters of findPlateaus, all in seconds and hPa so that one default holds at any rate.
struct ChangePointParameters {
    double binS = 0.5;          ///< samples are pooled into bins this long (at least one sample interval)
    double penaltyFactor = 4.0; ///< a change point must explain penaltyFactor·σ²·ln(n) of squared error
    double minPieceS = 3.0;     ///< pieces shorter than this are motion (too short to call flat)
    double slopeK = 4.0;        ///< a piece is sloped when its slope exceeds slopeK standard errors ...
    double minRateHpaPerS = 0.002; ///< ... and this rate (≈ 1.7 cm/s vertical; weather is 100× slower)
    double sameLevelHpa = 0.12;    ///< flat pieces closer than this are one stay
    double minPlateauS = 8.0;      ///< stays shorter than this are part of the transition around them
    double contextS = 30.0;        ///< a stay's level next to a transition: the mean of this much of it
    double refineMarginS = 10.0;   ///< how far a boundary may move into a stay when refined
};

/// A stay at one level: samples [first, last], the pressure not changing from startS to endS.
struct PlateauSpan {
    std::size_t first = 0;
    std::size_t last = 0; ///< inclusive
    double startS = 0;    ///< where the pressure stopped changing (refined), ≤ timeS[first]
    double endS = 0;      ///< where it starts changing again (refined), ≥ timeS[last]
};

struct ChangePoints {
    double noiseHpa = 0;               ///< σ of the sensor's white noise per sample
    double binS = 0;                   ///< the bin length used
    std::size_t pieces = 0;            ///< piecewise-constant pieces found before classification
    std::vector<PlateauSpan> plateaus; ///< in time order; neighbours are at different levels
    int shortStays = 0;                ///< flat stretches shorter than minPlateauS folded into transitions
};

/// Finds the stays of a pressure log by change points (DESIGN.md §4 "Floor transitions", the default):
/// binary segmentation of a piecewise-constant mean over bins of raw samples, with a penalty from the
/// white noise (MAD of first differences, floored by the sensor's quantisation); pieces that are long
/// and flat (slope insignificant or below the minimum rate) are stays, the others motion; neighbouring
/// stays within sameLevelHpa are one stay (a spike or door between them); stays shorter than
/// minPlateauS are folded into the transition. Each transition's ends are then placed where the raw
/// pressure starts and stops changing: a least-squares hinge (level, linear ramp, level) fitted to the
/// samples around it. Needs at least three samples with increasing times.
ChangePoints findPlateaus(const PressureSeries& series, const ChangePointParameters& parameters);

} // namespace waymark
