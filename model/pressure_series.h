#pragma once

#include <cstddef>
#include <optional>
#include <vector>

namespace waymark {

/// A barometric pressure log: samples in time order, times in seconds from the first sample.
struct PressureSeries {
    std::vector<double> timeS;        ///< non-decreasing, timeS[0] == 0
    std::vector<double> pressureHpa;  ///< same size as timeS
    std::vector<double> temperatureC; ///< empty, or the same size (NaN where a row had none)
    /// UTC time (seconds since 1970) of the first sample, when the log carried absolute timestamps.
    std::optional<double> startEpochS;

    std::size_t size() const { return timeS.size(); }
    bool empty() const { return timeS.empty(); }
    double durationS() const { return timeS.empty() ? 0.0 : timeS.back() - timeS.front(); }
    bool hasTemperature() const { return !temperatureC.empty(); }
};

/// The median interval between samples (0 for fewer than two samples).
double medianSampleIntervalS(const PressureSeries& series);

} // namespace waymark
