#include "pressure_drift.h"

#include <algorithm>
#include <cmath>

namespace waymark {

namespace {

/// Centred moving average of the reference over `windowS`, with prefix sums (linear time).
std::vector<double> movingAverage(const PressureSeries& s, double windowS) {
    const std::size_t n = s.size();
    std::vector<double> prefix(n + 1, 0.0);
    for (std::size_t i = 0; i < n; ++i)
        prefix[i + 1] = prefix[i] + s.pressureHpa[i];
    std::vector<double> out(n);
    std::size_t lo = 0;
    std::size_t hi = 0;
    for (std::size_t i = 0; i < n; ++i) {
        while (s.timeS[lo] < s.timeS[i] - windowS / 2)
            ++lo;
        while (hi < n && s.timeS[hi] <= s.timeS[i] + windowS / 2)
            ++hi;
        out[i] = (prefix[hi] - prefix[lo]) / double(hi - lo);
    }
    return out;
}

} // namespace

Result<DriftCorrection> correctDrift(const PressureSeries& log, const PressureSeries& reference,
                                     const DriftCorrectionOptions& options) {
    if (log.empty())
        return Error{{}, {}, QStringLiteral("the pressure log is empty"), {}};
    if (reference.size() < 2)
        return Error{{}, {}, QStringLiteral("the reference log needs at least 2 samples"), {}};

    DriftCorrection r;
    // Reference time of each log sample, in the reference's own time axis.
    double offset = 0.0;
    if (log.startEpochS && reference.startEpochS) {
        offset = *log.startEpochS - *reference.startEpochS;
        r.alignedByClock = true;
    } else {
        r.notes << QStringLiteral("the logs have no common clock (no absolute timestamps in both): aligned "
                                  "by their first samples");
    }
    const double refStart = reference.timeS.front();
    const double refEnd = reference.timeS.back();
    const double logStart = log.timeS.front() + offset;
    const double logEnd = log.timeS.back() + offset;
    if (logEnd < refStart || logStart > refEnd)
        return Error{{},
                     {},
                     QStringLiteral("the reference log does not overlap the pressure log in time (reference "
                                    "%1 s to %2 s, log %3 s to %4 s on the reference's clock)")
                         .arg(refStart, 0, 'f', 1)
                         .arg(refEnd, 0, 'f', 1)
                         .arg(logStart, 0, 'f', 1)
                         .arg(logEnd, 0, 'f', 1),
                     {}};

    const std::vector<double> smooth = movingAverage(reference, options.referenceWindowS);
    std::vector<double> at(log.size());
    std::size_t j = 0;
    for (std::size_t i = 0; i < log.size(); ++i) {
        const double t = log.timeS[i] + offset;
        if (t <= refStart) {
            at[i] = smooth.front();
        } else if (t >= refEnd) {
            at[i] = smooth.back();
        } else {
            while (reference.timeS[j + 1] < t)
                ++j;
            const double t0 = reference.timeS[j];
            const double t1 = reference.timeS[j + 1];
            const double w = t1 > t0 ? (t - t0) / (t1 - t0) : 0.0;
            at[i] = smooth[j] + w * (smooth[j + 1] - smooth[j]);
        }
    }
    r.uncoveredS = std::max(0.0, refStart - logStart) + std::max(0.0, logEnd - refEnd);
    if (r.uncoveredS > 0)
        r.notes << QStringLiteral(
                       "the reference does not cover %1 s of the log; held at its first/last value "
                       "there")
                       .arg(r.uncoveredS, 0, 'f', 1);

    double sum = 0.0;
    for (double v : at)
        sum += v;
    r.baselineHpa = sum / double(at.size());
    r.corrected = log;
    for (std::size_t i = 0; i < log.size(); ++i)
        r.corrected.pressureHpa[i] = log.pressureHpa[i] - (at[i] - r.baselineHpa);
    return r;
}

} // namespace waymark
