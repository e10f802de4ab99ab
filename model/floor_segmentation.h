#pragma once

#include "pressure_series.h"
#include "result.h"

#include <QString>
#include <QStringList>

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace waymark {

/// How the transitions are found.
enum class ThresholdMethod {
    /// The default: change points of a piecewise-constant mean (binary segmentation, penalty from the
    /// measured white noise), flat pieces as stays, boundaries refined on the raw samples
    /// (pressure_changepoints.h). Right from 1 Hz phones to 100 Hz robot barometers with the same
    /// parameters; k is the slope test's, the minimum plateau 8 s.
    ChangePoint,
    /// The smoothed detector with a robust threshold: transitions are kept out of the noise estimate. The
    /// sensor's white noise is taken
    /// from the raw signal's second differences (a constant-rate transition cancels out of them) and
    /// scaled by the smoothing's gain; the samples it marks as transitions, with a margin, are left out
    /// and the median and MAD of ΔP over the rest give the threshold. Plus a minimum plateau length.
    Robust,
    /// The thesis's rule (paper V): one global μ + kσ of ΔP over the whole log, k = 2, no minimum plateau.
    Thesis,
};

QString toString(ThresholdMethod method);
std::optional<ThresholdMethod> thresholdMethodFromString(const QString& text);
/// A method's k and minimum plateau when SegmentationParameters leaves them unset.
double defaultK(ThresholdMethod method);
double defaultMinPlateauS(ThresholdMethod method);

/// The parameters of segmentPressure. Every one has a default; unset optionals take the method's default.
struct SegmentationParameters {
    ThresholdMethod method = ThresholdMethod::ChangePoint;
    /// Smoothing constants of double exponential smoothing, per sample (0 < α, γ ≤ 1). When unset they
    /// follow from the time constants and the log's median sample interval: α = 1 − exp(−Δt/τ), so the
    /// defaults behave alike on 1 Hz and 10 Hz logs.
    std::optional<double> alpha;
    std::optional<double> gamma;
    double levelTimeConstantS = 6.0;
    double trendTimeConstantS = 60.0;
    /// k in "ΔP > location + k·scale": default 2 for the thesis's rule, 5 for the robust one; for the
    /// change points, the standard errors a piece's slope must exceed to be motion (default 4).
    std::optional<double> k;
    /// ΔP never counts as a transition below this rate (hPa/s, 0.002 ≈ 1.7 cm/s vertical): keeps a
    /// noise-free log from turning its rounding into transitions.
    double minRateHpaPerS = 0.002;
    /// Runs of transition samples closer than this are one transition.
    double mergeGapS = 5.0;
    /// Segment means closer than this are one floor visited again (≈ a third of a 3.5 m storey).
    double sameFloorHpa = 0.12;
    /// Floor segments shorter than this are part of the transition around them (a lift stopping on its
    /// way, an HVAC spike); default 8 s for change points, 15 s for the robust method, 0 for the thesis's.
    std::optional<double> minPlateauS;
    /// Seconds left out at each end of a segment when averaging it (the smoothing lags the motion);
    /// default: the level time constant (0 for change points: their boundaries are refined).
    std::optional<double> edgeTrimS;
    /// Air temperature for the hypsometric equation; default the log's mean temperature, else 15 °C.
    std::optional<double> temperatureK;
};

struct Transition {
    std::size_t firstSample = 0; ///< first transition sample
    std::size_t lastSample = 0;  ///< last transition sample (inclusive)
    double startS = 0;
    double endS = 0;
};

/// A stay on one floor between transitions.
struct FloorSegment {
    std::size_t firstSample = 0;
    std::size_t lastSample = 0; ///< inclusive
    double startS = 0;
    double endS = 0;
    double meanHpa = 0;
    int floorOrder = 0; ///< the DetectedFloor it belongs to
};

struct DetectedFloor {
    int order = 0; ///< 0 = lowest (highest pressure)
    double meanHpa = 0;
    double stddevHpa = 0;                         ///< of the samples averaged
    double elevationM = 0;                        ///< above the lowest detected floor
    double durationS = 0;                         ///< time spent on it
    std::vector<std::pair<double, double>> spans; ///< [start, end] seconds of each visit, in time order
};

/// The result of segmenting a pressure log: the intermediate signals (for the plot a user checks), the
/// threshold, the transitions, the segments and the floors.
struct Segmentation {
    SegmentationParameters parameters; ///< with every default filled in
    double alpha = 0;
    double gamma = 0;
    double k = 0;
    double minPlateauS = 0;
    double edgeTrimS = 0;
    double temperatureK = 0;
    double sampleIntervalS = 0;
    /// S_t of the smoothed methods; empty for change points (segmentationSignal builds theirs).
    std::vector<double> smoothedHpa;
    std::vector<double> deltaHpa; ///< ΔP_t = |S_t − S_{t−1}|, deltaHpa[0] = 0; empty for change points
    double noiseLocation = 0;     ///< μ (thesis) or median (robust) of ΔP; 0 for change points
    double noiseScale = 0;        ///< σ (thesis) or 1.4826·MAD (robust) of ΔP; the raw σ (change points)
    double threshold = 0;         ///< hPa per sample (change points: the minimum rate per sample)
    std::vector<Transition> transitions;
    std::vector<FloorSegment> segments; ///< in time order
    std::vector<DetectedFloor> floors;  ///< by order, lowest first
    QStringList notes;                  ///< what the user should know (segments dropped as too short, ...)
};

/// Segments a pressure log into floors (DESIGN.md §4 "Floor transitions"): double exponential smoothing
/// with S_1 = y_1, b_1 = y_2 − y_1; ΔP; transition samples above the threshold, runs closer than the merge
/// gap joined; the spans between are floor segments, each with its mean pressure; segments whose means
/// differ by less than sameFloorHpa are one floor (and when two such segments follow each other, what
/// separated them was no floor change: they are joined); floors ordered by pressure; elevations by the
/// hypsometric equation. Fails on fewer than three samples or invalid parameters.
Result<Segmentation> segmentPressure(const PressureSeries& series,
                                     const SegmentationParameters& parameters = {});

/// The signal a segmentation judged, per sample of `series` (for the plot a user checks): S_t of the
/// smoothed methods or, for change points, the segments' levels joined by linear ramps across the
/// transitions. Built on demand rather than kept: a week at 10 Hz would carry 100 MB nobody looks at.
std::vector<double> segmentationSignal(const PressureSeries& series, const Segmentation& segmentation);
/// The signal's change per sample, |x_t − x_{t−1}| (0 for the first).
std::vector<double> signalChanges(const std::vector<double>& signal);

/// Double exponential smoothing of `y` (exposed for tests and the plot).
std::vector<double> doubleExponentialSmoothing(const std::vector<double>& y, double alpha, double gamma);

} // namespace waymark
