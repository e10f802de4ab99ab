#include "floor_segmentation.h"

#include "barometry.h"
#include "pressure_changepoints.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace waymark {

namespace {

// Medians of long logs are taken over an evenly strided subset of this many values at most: a week at
// 10 Hz has six million samples, and half a million estimate a median and a MAD just as well.
constexpr std::size_t kMedianSample = std::size_t(1) << 19;
constexpr double kMadToSigma = 1.4826; // MAD of a normal distribution -> its σ
// |X| for X ~ N(0, s²): median 0.6745·s, MAD 0.3991·s.
constexpr double kHalfNormalMedian = 0.6744897501960817;
constexpr double kHalfNormalMad = 0.3990915958297283;

Error parameterError(const QString& message) {
    return Error{{}, QStringLiteral("segmentation parameters"), message, {}};
}

/// Median of `values` (reorders them).
double median(std::vector<double>& values) {
    if (values.empty())
        return 0.0;
    const auto mid = values.begin() + std::ptrdiff_t(values.size() / 2);
    std::nth_element(values.begin(), mid, values.end());
    double m = *mid;
    if (values.size() % 2 == 0)
        m = (m + *std::max_element(values.begin(), mid)) / 2.0;
    return m;
}

/// Median and MAD-based scale of the samples of `delta` (from index 1) selected by `use`.
std::pair<double, double> robustLocationScale(const std::vector<double>& delta,
                                              const std::vector<char>* use) {
    std::vector<double> values;
    values.reserve(delta.size());
    for (std::size_t i = 1; i < delta.size(); ++i)
        if (!use || (*use)[i])
            values.push_back(delta[i]);
    if (values.empty())
        return {0.0, 0.0};
    const double location = median(values);
    for (double& v : values)
        v = std::abs(v - location);
    return {location, kMadToSigma * median(values)};
}

/// σ of the white noise in `y`, from the MAD of its second differences (var = 6σ² for white noise).
double whiteNoiseSigma(const std::vector<double>& y) {
    const std::size_t stride = std::max<std::size_t>(1, y.size() / kMedianSample);
    std::vector<double> d2;
    d2.reserve(y.size() / stride + 1);
    for (std::size_t i = 1; i + 1 < y.size(); i += stride)
        d2.push_back(y[i + 1] - 2 * y[i] + y[i - 1]);
    const double location = median(d2);
    for (double& v : d2)
        v = std::abs(v - location);
    return kMadToSigma * median(d2) / std::sqrt(6.0);
}

/// σ of S_t − S_{t−1} per unit σ of white noise in y: the 2-norm of the smoothing's impulse response.
double smoothedDifferenceGain(double alpha, double gamma) {
    double s = 0.0, previous = 0.0, trend = 0.0, sum = 0.0;
    for (int t = 0; t < 1000000; ++t) {
        s = alpha * (t == 0 ? 1.0 : 0.0) + (1 - alpha) * (previous + trend);
        trend = gamma * (s - previous) + (1 - gamma) * trend;
        const double h = s - previous;
        sum += h * h;
        previous = s;
        if (t > 10 && std::abs(h) < 1e-9 && std::abs(trend) < 1e-9)
            break;
    }
    return std::sqrt(sum);
}

std::pair<double, double> meanStddev(const std::vector<double>& delta) {
    const std::size_t n = delta.size() - 1;
    double sum = 0.0;
    for (std::size_t i = 1; i < delta.size(); ++i)
        sum += delta[i];
    const double mean = sum / double(n);
    double squares = 0.0;
    for (std::size_t i = 1; i < delta.size(); ++i)
        squares += (delta[i] - mean) * (delta[i] - mean);
    return {mean, std::sqrt(squares / double(n))};
}

struct Run {
    std::size_t first;
    std::size_t last; // inclusive
};

/// Sum and sum of squares of pressures over a set of sample ranges: segments joined across a removed
/// transition average only their own samples.
struct Plateau {
    Run span;
    double startS = 0; ///< where the stay begins: its first sample's time, or the refined boundary
    double endS = 0;
    double sum = 0;
    double squares = 0;
    std::size_t count = 0;

    double mean() const { return sum / double(count); }
};

Plateau measurePlateau(const PressureSeries& s, Run span, double trimS) {
    Plateau p{span, s.timeS[span.first], s.timeS[span.last]};
    const double from = s.timeS[span.first] + trimS;
    const double to = s.timeS[span.last] - trimS;
    auto accumulate = [&](bool trimmed) {
        for (std::size_t i = span.first; i <= span.last; ++i) {
            if (trimmed && (s.timeS[i] < from || s.timeS[i] > to))
                continue;
            p.sum += s.pressureHpa[i];
            p.squares += s.pressureHpa[i] * s.pressureHpa[i];
            ++p.count;
        }
    };
    accumulate(true);
    if (p.count == 0)
        accumulate(false); // a segment shorter than twice the trim: use all of it
    return p;
}

double meanTemperatureK(const PressureSeries& s) {
    double sum = 0.0;
    std::size_t n = 0;
    for (double c : s.temperatureC)
        if (std::isfinite(c)) {
            sum += c;
            ++n;
        }
    return n ? sum / double(n) + barometry::kCelsiusToKelvin : barometry::kStandardTemperatureK;
}

} // namespace

QString toString(ThresholdMethod method) {
    switch (method) {
    case ThresholdMethod::ChangePoint:
        return QStringLiteral("changepoint");
    case ThresholdMethod::Robust:
        return QStringLiteral("robust");
    case ThresholdMethod::Thesis:
        return QStringLiteral("thesis");
    }
    return {};
}

double defaultK(ThresholdMethod method) {
    return method == ThresholdMethod::ChangePoint ? 4.0 : method == ThresholdMethod::Robust ? 5.0 : 2.0;
}

double defaultMinPlateauS(ThresholdMethod method) {
    return method == ThresholdMethod::ChangePoint ? 8.0 : method == ThresholdMethod::Robust ? 15.0 : 0.0;
}

std::optional<ThresholdMethod> thresholdMethodFromString(const QString& text) {
    if (text == QLatin1String("changepoint"))
        return ThresholdMethod::ChangePoint;
    if (text == QLatin1String("robust"))
        return ThresholdMethod::Robust;
    if (text == QLatin1String("thesis"))
        return ThresholdMethod::Thesis;
    return std::nullopt;
}

double medianSampleIntervalS(const PressureSeries& series) {
    if (series.size() < 2)
        return 0.0;
    const std::size_t stride = std::max<std::size_t>(1, series.size() / kMedianSample);
    std::vector<double> dt;
    dt.reserve(series.size() / stride + 1);
    for (std::size_t i = 1; i < series.size(); i += stride)
        dt.push_back(series.timeS[i] - series.timeS[i - 1]);
    return median(dt);
}

std::vector<double> segmentationSignal(const PressureSeries& series, const Segmentation& s) {
    if (s.smoothedHpa.size() == series.size() || s.segments.empty())
        return s.smoothedHpa;
    const std::size_t n = series.size();
    std::vector<double> signal(n, s.segments.front().meanHpa);
    std::size_t i = 0;
    for (std::size_t k = 0; k < s.segments.size(); ++k) {
        const FloorSegment& here = s.segments[k];
        const FloorSegment* next = k + 1 < s.segments.size() ? &s.segments[k + 1] : nullptr;
        const std::size_t until = next ? next->firstSample : n;
        for (; i < until && i < n; ++i) {
            const double t = series.timeS[i];
            if (!next || t <= here.endS) {
                signal[i] = here.meanHpa;
            } else {
                const double u =
                    next->startS > here.endS ? (t - here.endS) / (next->startS - here.endS) : 1.0;
                signal[i] = here.meanHpa + (next->meanHpa - here.meanHpa) * std::min(1.0, u);
            }
        }
    }
    return signal;
}

std::vector<double> signalChanges(const std::vector<double>& signal) {
    std::vector<double> changes(signal.size(), 0.0);
    for (std::size_t t = 1; t < signal.size(); ++t)
        changes[t] = std::abs(signal[t] - signal[t - 1]);
    return changes;
}

std::vector<double> doubleExponentialSmoothing(const std::vector<double>& y, double alpha, double gamma) {
    std::vector<double> s(y.size());
    if (y.empty())
        return s;
    s[0] = y[0];
    double trend = y.size() > 1 ? y[1] - y[0] : 0.0;
    for (std::size_t t = 1; t < y.size(); ++t) {
        s[t] = alpha * y[t] + (1.0 - alpha) * (s[t - 1] + trend);
        trend = gamma * (s[t] - s[t - 1]) + (1.0 - gamma) * trend;
    }
    return s;
}

namespace {

/// The thesis's detector (and its robust variant): smoothing, ΔP, a threshold, runs of transition
/// samples, the plateaus between them.
std::vector<Plateau> smoothedPlateaus(const PressureSeries& series, const SegmentationParameters& parameters,
                                      Segmentation& r) {
    const std::size_t n = series.size();
    const bool robust = parameters.method == ThresholdMethod::Robust;
    // Smoothing and ΔP.
    r.smoothedHpa = doubleExponentialSmoothing(series.pressureHpa, r.alpha, r.gamma);
    r.deltaHpa.assign(n, 0.0);
    for (std::size_t t = 1; t < n; ++t)
        r.deltaHpa[t] = std::abs(r.smoothedHpa[t] - r.smoothedHpa[t - 1]);

    // The threshold.
    const double floorThreshold = parameters.minRateHpaPerS * r.sampleIntervalS;
    if (robust) {
        // Exclude the transitions before measuring the noise: the sensor's white noise from the raw
        // signal's second differences (a transition at constant rate cancels out of them), through the
        // smoothing's gain, says where plain noise ends; then median and MAD of ΔP over the samples below
        // that, again until the set stops changing (so coloured noise the start missed is measured too).
        const double s = whiteNoiseSigma(series.pressureHpa) * smoothedDifferenceGain(r.alpha, r.gamma);
        r.noiseLocation = kHalfNormalMedian * s;
        r.noiseScale = kMadToSigma * kHalfNormalMad * s;
        // Samples near a transition sample (within two level time constants: the smoothing's onset and
        // settling) are not noise either.
        const double margin = 2 * parameters.levelTimeConstantS;
        std::vector<char> quiet(n);
        for (int pass = 0; pass < 2; ++pass) {
            const double t = std::max(r.noiseLocation + r.k * r.noiseScale, floorThreshold);
            std::fill(quiet.begin(), quiet.end(), 1);
            quiet[0] = 0;
            std::size_t lo = 0;
            for (std::size_t i = 1; i < n; ++i) {
                if (r.deltaHpa[i] <= t)
                    continue;
                while (series.timeS[lo] < series.timeS[i] - margin)
                    ++lo;
                for (std::size_t j = lo; j < n && series.timeS[j] <= series.timeS[i] + margin; ++j)
                    quiet[j] = 0;
                lo = std::max(lo, i); // the next flagged sample clears from here on
            }
            const auto count = std::size_t(std::count(quiet.begin(), quiet.end(), 1));
            if (count < std::max<std::size_t>(30, n / 10))
                break; // too little left to measure: keep the estimate so far
            std::tie(r.noiseLocation, r.noiseScale) = robustLocationScale(r.deltaHpa, &quiet);
        }
    } else {
        std::tie(r.noiseLocation, r.noiseScale) = meanStddev(r.deltaHpa);
    }
    r.threshold = std::max(r.noiseLocation + r.k * r.noiseScale, floorThreshold);

    // Runs of transition samples, merged across short gaps.
    std::vector<Run> runs;
    for (std::size_t t = 1; t < n; ++t) {
        if (r.deltaHpa[t] <= r.threshold)
            continue;
        if (!runs.empty() && series.timeS[t] - series.timeS[runs.back().last] <= parameters.mergeGapS)
            runs.back().last = t;
        else
            runs.push_back({t, t});
    }

    // Plateaus between the runs; those shorter than the minimum join the transitions around them.
    auto plateauBetween = [&](std::size_t runIndex) -> Run { // the plateau before runs[runIndex]
        const std::size_t first = runIndex == 0 ? 0 : runs[runIndex - 1].last + 1;
        const std::size_t last = runIndex == runs.size() ? n - 1 : runs[runIndex].first - 1;
        return {first, last};
    };
    auto length = [&](Run span) { return series.timeS[span.last] - series.timeS[span.first]; };
    int absorbed = 0;
    for (std::size_t i = 1; i < runs.size();) {
        const Run p = plateauBetween(i);
        if (p.last < p.first || length(p) < r.minPlateauS) {
            runs[i - 1].last = runs[i].last;
            runs.erase(runs.begin() + std::ptrdiff_t(i));
            ++absorbed;
        } else {
            ++i;
        }
    }
    std::vector<Plateau> plateaus;
    for (std::size_t i = 0; i <= runs.size(); ++i) {
        const Run p = plateauBetween(i);
        if (p.last < p.first || p.last >= n)
            continue;
        if (p.last == p.first || length(p) < r.minPlateauS) {
            ++absorbed; // a short stretch before the first or after the last transition
            continue;
        }
        plateaus.push_back(measurePlateau(series, p, r.edgeTrimS));
    }
    if (absorbed > 0)
        r.notes << QStringLiteral("%1 stretch(es) shorter than %2 s counted as part of a transition")
                       .arg(absorbed)
                       .arg(r.minPlateauS);
    return plateaus;
}

/// Same floors joined and clustered, transitions between the segments, floors ordered by pressure.
Segmentation finish(const SegmentationParameters& parameters, std::vector<Plateau> plateaus, Segmentation r) {
    // Same floor revisited: cluster the plateau means (sorted; a mean joins the cluster whose running
    // mean it is within sameFloorHpa of).
    auto clusterOf = [&](const std::vector<Plateau>& list) {
        std::vector<std::size_t> byMean(list.size());
        std::iota(byMean.begin(), byMean.end(), 0);
        std::sort(byMean.begin(), byMean.end(),
                  [&](std::size_t a, std::size_t b) { return list[a].mean() > list[b].mean(); });
        std::vector<int> cluster(list.size(), 0);
        int current = 0;
        double sum = 0.0;
        double count = 0.0;
        for (std::size_t k = 0; k < byMean.size(); ++k) {
            const Plateau& p = list[byMean[k]];
            if (k > 0 && std::abs(p.mean() - sum / count) >= parameters.sameFloorHpa) {
                ++current;
                sum = count = 0.0;
            }
            sum += p.sum;
            count += double(p.count);
            cluster[byMean[k]] = current;
        }
        return cluster; // 0 = highest pressure = lowest floor
    };
    // Consecutive plateaus on one floor were separated by a spike, not a floor change: join them, and
    // cluster again (a joined mean can move) until nothing joins.
    std::vector<Plateau> joined = std::move(plateaus);
    std::vector<int> cluster;
    for (;;) {
        cluster = clusterOf(joined);
        std::vector<Plateau> next;
        std::vector<int> nextCluster;
        for (std::size_t i = 0; i < joined.size(); ++i) {
            if (!next.empty() && cluster[i] == nextCluster.back()) {
                Plateau& last = next.back();
                last.span.last = joined[i].span.last;
                last.endS = joined[i].endS;
                last.sum += joined[i].sum;
                last.squares += joined[i].squares;
                last.count += joined[i].count;
            } else {
                next.push_back(joined[i]);
                nextCluster.push_back(cluster[i]);
            }
        }
        const bool done = next.size() == joined.size();
        joined = std::move(next);
        if (done)
            break;
    }

    // Transitions: the stretches between consecutive segments.
    for (std::size_t i = 0; i + 1 < joined.size(); ++i) {
        const std::size_t first = joined[i].span.last + 1;
        const std::size_t last = joined[i + 1].span.first - 1;
        r.transitions.push_back({first, last, joined[i].endS, joined[i + 1].startS});
    }

    // Floors ordered by pressure, elevations above the lowest.
    const int floorCount = *std::max_element(cluster.begin(), cluster.end()) + 1;
    r.floors.resize(std::size_t(floorCount));
    std::vector<double> sums(std::size_t(floorCount), 0.0), squares(std::size_t(floorCount), 0.0),
        counts(std::size_t(floorCount), 0.0);
    for (std::size_t i = 0; i < joined.size(); ++i) {
        const auto f = std::size_t(cluster[i]);
        const Plateau& p = joined[i];
        sums[f] += p.sum;
        squares[f] += p.squares;
        counts[f] += double(p.count);
        DetectedFloor& floor = r.floors[f];
        const double start = p.startS;
        const double end = p.endS;
        floor.spans.emplace_back(start, end);
        floor.durationS += end - start;
        r.segments.push_back({p.span.first, p.span.last, start, end, p.mean(), cluster[i]});
    }
    for (std::size_t f = 0; f < r.floors.size(); ++f) {
        DetectedFloor& floor = r.floors[f];
        floor.order = int(f);
        floor.meanHpa = sums[f] / counts[f];
        floor.stddevHpa = std::sqrt(std::max(0.0, squares[f] / counts[f] - floor.meanHpa * floor.meanHpa));
        floor.elevationM = barometry::heightAboveM(r.floors[0].meanHpa, floor.meanHpa, r.temperatureK);
    }
    return r;
}

} // namespace

Result<Segmentation> segmentPressure(const PressureSeries& series, const SegmentationParameters& parameters) {
    const std::size_t n = series.size();
    if (n < 3 || series.pressureHpa.size() != n)
        return Error{
            {}, {}, QStringLiteral("a pressure log needs at least 3 samples to segment (got %1)").arg(n), {}};
    if (series.durationS() <= 0)
        return Error{{}, {}, QStringLiteral("all samples have the same time"), {}};

    Segmentation r;
    r.parameters = parameters;
    const bool changePoint = parameters.method == ThresholdMethod::ChangePoint;
    r.sampleIntervalS = medianSampleIntervalS(series);
    if (r.sampleIntervalS <= 0)
        r.sampleIntervalS = series.durationS() / double(n - 1);
    const auto fromTimeConstant = [&](double tau) { return 1.0 - std::exp(-r.sampleIntervalS / tau); };
    if (parameters.levelTimeConstantS <= 0 || parameters.trendTimeConstantS <= 0)
        return parameterError(QStringLiteral("the smoothing time constants must be positive"));
    r.alpha = parameters.alpha.value_or(fromTimeConstant(parameters.levelTimeConstantS));
    r.gamma = parameters.gamma.value_or(fromTimeConstant(parameters.trendTimeConstantS));
    if (!(r.alpha > 0 && r.alpha <= 1) || !(r.gamma > 0 && r.gamma <= 1))
        return parameterError(
            QStringLiteral("alpha and gamma must lie in (0, 1] (got %1 and %2)").arg(r.alpha).arg(r.gamma));
    r.k = parameters.k.value_or(defaultK(parameters.method));
    r.minPlateauS = parameters.minPlateauS.value_or(defaultMinPlateauS(parameters.method));
    r.edgeTrimS = parameters.edgeTrimS.value_or(changePoint ? 0.0 : parameters.levelTimeConstantS);
    if (!(r.k > 0) || parameters.mergeGapS < 0 || parameters.sameFloorHpa < 0 || r.minPlateauS < 0 ||
        r.edgeTrimS < 0 || parameters.minRateHpaPerS < 0)
        return parameterError(QStringLiteral("k must be positive; merge gap, same-floor threshold, minimum "
                                             "plateau, edge trim and minimum rate must not be negative"));
    r.temperatureK = parameters.temperatureK.value_or(meanTemperatureK(series));
    if (!(r.temperatureK > 150 && r.temperatureK < 350))
        return parameterError(QStringLiteral("temperature %1 K is not plausible").arg(r.temperatureK));
    r.parameters.alpha = r.alpha;
    r.parameters.gamma = r.gamma;
    r.parameters.k = r.k;
    r.parameters.minPlateauS = r.minPlateauS;
    r.parameters.edgeTrimS = r.edgeTrimS;
    r.parameters.temperatureK = r.temperatureK;

    std::vector<Plateau> plateaus;
    if (changePoint) {
        ChangePointParameters cp;
        cp.slopeK = r.k;
        cp.minRateHpaPerS = parameters.minRateHpaPerS;
        cp.sameLevelHpa = parameters.sameFloorHpa;
        cp.minPlateauS = r.minPlateauS;
        ChangePoints found = findPlateaus(series, cp);
        r.noiseScale = found.noiseHpa;
        r.threshold = parameters.minRateHpaPerS * r.sampleIntervalS;
        for (const PlateauSpan& span : found.plateaus) {
            Plateau p = measurePlateau(series, {span.first, span.last}, r.edgeTrimS);
            p.startS = span.startS;
            p.endS = span.endS;
            plateaus.push_back(p);
        }
        if (found.shortStays > 0)
            r.notes << QStringLiteral("%1 stretch(es) shorter than %2 s counted as part of a transition")
                           .arg(found.shortStays)
                           .arg(r.minPlateauS);
    } else {
        plateaus = smoothedPlateaus(series, parameters, r);
    }
    if (plateaus.empty())
        return Error{{},
                     {},
                     QStringLiteral("no floor found: the log is one long transition (no stretch of %1 s "
                                    "without a pressure change)")
                         .arg(r.minPlateauS),
                     {}};
    return finish(parameters, std::move(plateaus), std::move(r));
}

} // namespace waymark
