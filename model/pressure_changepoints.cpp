#include "pressure_changepoints.h"

#include "huge_pages.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace waymark {

namespace {

constexpr std::size_t kNoiseSample = std::size_t(1) << 19; // first differences looked at, at most
constexpr double kMadToSigma = 1.4826;
constexpr std::size_t kMaxHingeCandidates = 600; // per transition end: keeps a long gap cheap

double medianOf(std::vector<double>& v) {
    if (v.empty())
        return 0.0;
    const auto mid = v.begin() + std::ptrdiff_t(v.size() / 2);
    std::nth_element(v.begin(), mid, v.end());
    return *mid;
}

/// σ of the white noise per sample: MAD of first differences / √2, but never below the quantisation's
/// σ (q/√12, q taken as the typical non-zero step), which is what remains when a quiet sensor rounds.
double whiteNoise(const std::vector<double>& y) {
    const std::size_t stride = std::max<std::size_t>(1, y.size() / kNoiseSample);
    std::vector<double> d;
    std::vector<double> nonZero;
    for (std::size_t i = 1; i < y.size(); i += stride) {
        d.push_back(y[i] - y[i - 1]);
        if (d.back() != 0.0)
            nonZero.push_back(std::abs(d.back()));
    }
    const double location = medianOf(d);
    for (double& v : d)
        v = std::abs(v - location);
    const double mad = kMadToSigma * medianOf(d) / std::sqrt(2.0);
    const double quantum = medianOf(nonZero) / std::sqrt(12.0);
    return std::max({mad, quantum, 1e-4});
}

/// Binary segmentation of a piecewise-constant mean over bins (prefix sums of count, y, y²): the bins
/// where a new piece starts, sorted, 0 included.
std::vector<std::size_t> binarySegmentation(const std::vector<double>& pn, const std::vector<double>& py,
                                            const std::vector<double>& pyy, double penalty) {
    const std::size_t bins = pn.size() - 1;
    auto cost = [&](std::size_t l, std::size_t r) { // squared error of [l, r) about its mean
        const double n = pn[r] - pn[l];
        const double s = py[r] - py[l];
        return (pyy[r] - pyy[l]) - s * s / n;
    };
    std::vector<std::size_t> starts{0};
    std::vector<std::pair<std::size_t, std::size_t>> todo{{0, bins}};
    while (!todo.empty()) {
        const auto [l, r] = todo.back();
        todo.pop_back();
        if (r - l < 2)
            continue;
        const double total = cost(l, r);
        double bestGain = penalty;
        std::size_t best = 0;
        for (std::size_t k = l + 1; k < r; ++k) {
            const double gain = total - cost(l, k) - cost(k, r);
            if (gain > bestGain) {
                bestGain = gain;
                best = k;
            }
        }
        if (best == 0)
            continue;
        starts.push_back(best);
        todo.emplace_back(l, best);
        todo.emplace_back(best, r);
    }
    std::sort(starts.begin(), starts.end());
    return starts;
}

struct Stay {
    std::size_t first, last;   // samples, as found by the segmentation
    double sum = 0, count = 0; // of the flat pieces' samples
    double lastPieceMean = 0;  // the level at its end, for joining the next flat piece
    double lastPieceCount = 0; // and its samples and length
    double lastPieceS = 0;
    PlateauSpan refined;

    double mean() const { return sum / count; }
    double duration(const PressureSeries& s) const { return s.timeS[last] - s.timeS[first]; }
};

/// The mean of the samples within `contextS` of a stay's end (towards the next transition) or start.
double levelNear(const PressureSeries& s, const Stay& stay, bool atEnd, double contextS) {
    double sum = 0.0;
    std::size_t n = 0;
    if (atEnd) {
        const double from = s.timeS[stay.last] - contextS;
        for (std::size_t i = stay.last + 1; i-- > stay.first && s.timeS[i] >= from;) {
            sum += s.pressureHpa[i];
            ++n;
        }
    } else {
        const double to = s.timeS[stay.first] + contextS;
        for (std::size_t i = stay.first; i <= stay.last && s.timeS[i] <= to; ++i) {
            sum += s.pressureHpa[i];
            ++n;
        }
    }
    return sum / double(n);
}

/// The hinge (level a until T1, a ramp, level b from T2) that fits the samples between two stays best:
/// T1 ≥ a's end − margin, T2 ≤ b's start + margin, both on a grid of `step`; fitted again without the
/// samples more than 4σ off the first fit.
std::pair<double, double> fitHinge(const PressureSeries& s, const Stay& a, const Stay& b, double step,
                                   double sigma, const ChangePointParameters& p) {
    const double levelA = levelNear(s, a, true, p.contextS);
    const double levelB = levelNear(s, b, false, p.contextS);
    const double from = s.timeS[a.last] - std::min(p.refineMarginS, a.duration(s) / 2);
    const double to = s.timeS[b.first] + std::min(p.refineMarginS, b.duration(s) / 2);
    step = std::max(step, (to - from) / double(kMaxHingeCandidates));
    std::size_t i0 = a.last;
    while (i0 > a.first && s.timeS[i0 - 1] >= from)
        --i0;
    std::size_t i1 = b.first;
    while (i1 < b.last && s.timeS[i1 + 1] <= to)
        ++i1;
    const std::size_t n = i1 - i0 + 1;
    const double d = levelB - levelA;
    const auto m = std::size_t(std::floor((to - from) / step)) + 1;
    std::vector<std::size_t> index(m); // samples with t ≤ candidate j: [0, index[j])
    for (std::size_t j = 0, k = 0; j < m; ++j) {
        while (k < n && s.timeS[i0 + k] - from <= double(j) * step)
            ++k;
        index[j] = k;
    }
    // Weighted prefix sums over the window's samples, times from `from`, pressures from levelA. The
    // second pass leaves out the samples the first fit leaves far off (spikes in the closed cabin).
    std::vector<double> w(n, 1.0);
    std::vector<double> qn(n + 1), qt(n + 1), qtt(n + 1), qy(n + 1), qty(n + 1), qyy(n + 1);
    std::pair<double, double> result{s.timeS[a.last], s.timeS[b.first]};
    for (int pass = 0; pass < 2; ++pass) {
        if (pass == 1) {
            const double limit = std::max(4 * sigma, 0.02);
            for (std::size_t k = 0; k < n; ++k) {
                const double t = s.timeS[i0 + k];
                const double u = t <= result.first    ? 0.0
                                 : t >= result.second ? 1.0
                                                      : (t - result.first) / (result.second - result.first);
                w[k] = std::abs(s.pressureHpa[i0 + k] - levelA - d * u) <= limit ? 1.0 : 0.0;
            }
        }
        for (std::size_t k = 0; k < n; ++k) {
            const double t = s.timeS[i0 + k] - from;
            const double y = s.pressureHpa[i0 + k] - levelA;
            qn[k + 1] = qn[k] + w[k];
            qt[k + 1] = qt[k] + w[k] * t;
            qtt[k + 1] = qtt[k] + w[k] * t * t;
            qy[k + 1] = qy[k] + w[k] * y;
            qty[k + 1] = qty[k] + w[k] * t * y;
            qyy[k + 1] = qyy[k] + w[k] * y * y;
        }
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t j1 = 0; j1 < m; ++j1) {
            const double t1 = double(j1) * step;
            const std::size_t k1 = index[j1];
            const double left = qyy[k1];
            for (std::size_t j2 = j1; j2 < m; ++j2) {
                const double t2 = double(j2) * step;
                const std::size_t k2 = index[j2];
                const double right = (qyy[n] - qyy[k2]) - 2 * d * (qy[n] - qy[k2]) + d * d * (qn[n] - qn[k2]);
                double middle = 0.0;
                if (k2 > k1) {
                    const double c = qn[k2] - qn[k1];
                    const double sy = qy[k2] - qy[k1], syy = qyy[k2] - qyy[k1];
                    const double st = qt[k2] - qt[k1], stt = qtt[k2] - qtt[k1], sty = qty[k2] - qty[k1];
                    const double g = t2 > t1 ? d / (t2 - t1) : 0.0;
                    middle = syy - 2 * g * (sty - t1 * sy) + g * g * (stt - 2 * t1 * st + t1 * t1 * c);
                }
                const double sse = left + middle + right;
                if (sse < best) {
                    best = sse;
                    result = {from + t1, from + t2};
                }
            }
        }
    }
    return result;
}

/// Whether a level `a` (of `na` samples over `da` s) and the next level `b` are one stay: closer than the
/// same-level threshold, and changing slower than the minimum rate (three times it for steps under a
/// quarter of the threshold) over the shorter of the two once their noise (3σ of the difference) is
/// allowed for. A slow drift or wander cut into steps is one stay;
/// the steps of a ride or a staircase are not.
bool oneLevel(double a, double na, double da, double b, double nb, double db, double sigma, double binS,
              const ChangePointParameters& p) {
    const double step = std::abs(a - b);
    if (step >= p.sameLevelHpa)
        return false;
    const double beyondNoise = step - 3 * sigma * std::sqrt(1 / na + 1 / nb);
    const double rate = beyondNoise / std::max(std::min(da, db), binS);
    // Small steps may be faster: spikes in a closed cabin shift a short piece's mean.
    return rate < (step < p.sameLevelHpa / 4 ? 3 : 1) * p.minRateHpaPerS;
}

} // namespace

ChangePoints findPlateaus(const PressureSeries& s, const ChangePointParameters& p) {
    ChangePoints r;
    const std::size_t n = s.size();
    r.noiseHpa = whiteNoise(s.pressureHpa);
    r.binS = std::max(p.binS, medianSampleIntervalS(s));

    // Bins of raw samples: prefix sums of count, y and y² (y from the first sample, for precision).
    const double y0 = s.pressureHpa[0];
    const auto bins = std::size_t(s.durationS() / r.binS) + 2;
    std::vector<std::size_t> binFirst;
    std::vector<double> pn{0.0}, py{0.0}, pyy{0.0};
    reserveHugePages(binFirst, bins + 1);
    reserveHugePages(pn, bins + 1);
    reserveHugePages(py, bins + 1);
    reserveHugePages(pyy, bins + 1);
    long long key = -1;
    for (std::size_t i = 0; i < n; ++i) {
        const auto k = static_cast<long long>(std::floor(s.timeS[i] / r.binS));
        if (k != key) {
            key = k;
            binFirst.push_back(i);
            pn.push_back(pn.back());
            py.push_back(py.back());
            pyy.push_back(pyy.back());
        }
        const double y = s.pressureHpa[i] - y0;
        pn.back() += 1;
        py.back() += y;
        pyy.back() += y * y;
    }
    binFirst.push_back(n);
    const double penalty = p.penaltyFactor * r.noiseHpa * r.noiseHpa * std::log(double(n));
    const std::vector<std::size_t> starts = binarySegmentation(pn, py, pyy, penalty);
    r.pieces = starts.size();

    // Pieces too short to judge join a neighbour whose mean they continue (a slow wander or drift cut
    // into steps); then the flat runs make stays, neighbouring ones at one level one stay.
    struct Run {
        std::size_t first, last;
        double lastMean, lastCount, lastDuration; // of its last piece
    };
    std::vector<Run> runs;
    for (std::size_t k = 0; k < starts.size(); ++k) {
        const std::size_t b0 = starts[k];
        const std::size_t b1 = k + 1 < starts.size() ? starts[k + 1] : binFirst.size() - 1;
        const std::size_t first = binFirst[b0];
        const std::size_t last = binFirst[b1] - 1;
        const double mean = (py[b1] - py[b0]) / (pn[b1] - pn[b0]) + y0;
        const double duration = s.timeS[last] - s.timeS[first];
        const double count = pn[b1] - pn[b0];
        if (!runs.empty()) {
            Run& previous = runs.back();
            const bool tooShort =
                s.timeS[previous.last] - s.timeS[previous.first] < p.minPieceS || duration < p.minPieceS;
            if (tooShort && oneLevel(previous.lastMean, previous.lastCount, previous.lastDuration, mean,
                                     count, duration, r.noiseHpa, r.binS, p)) {
                previous.last = last;
                previous.lastMean = mean;
                previous.lastCount = count;
                previous.lastDuration = duration;
                continue;
            }
        }
        runs.push_back({first, last, mean, count, duration});
    }
    std::vector<Stay> stays;
    for (const Run& run : runs) {
        const std::size_t first = run.first, last = run.last;
        const double duration = s.timeS[last] - s.timeS[first];
        if (duration < p.minPieceS)
            continue;
        double tm = 0.0, ym = 0.0;
        for (std::size_t i = first; i <= last; ++i) {
            tm += s.timeS[i];
            ym += s.pressureHpa[i];
        }
        const double count = double(last - first + 1);
        tm /= count;
        ym /= count;
        double stt = 0.0, sty = 0.0;
        for (std::size_t i = first; i <= last; ++i) {
            stt += (s.timeS[i] - tm) * (s.timeS[i] - tm);
            sty += (s.timeS[i] - tm) * (s.pressureHpa[i] - ym);
        }
        const double slope = std::abs(sty / stt);
        if (slope > p.slopeK * r.noiseHpa / std::sqrt(stt) && slope > p.minRateHpaPerS)
            continue; // moving
        if (!stays.empty() && oneLevel(stays.back().lastPieceMean, stays.back().lastPieceCount,
                                       stays.back().lastPieceS, ym, count, duration, r.noiseHpa, r.binS, p)) {
            Stay& stay = stays.back();
            stay.last = last;
            stay.sum += ym * count;
            stay.count += count;
            stay.lastPieceMean = ym;
            stay.lastPieceCount = count;
            stay.lastPieceS = duration;
        } else {
            stays.push_back({first, last, ym * count, count, ym, count, duration, {}});
        }
    }

    // Short stays are part of the transition around them; what they separated may be one stay. Then the
    // transitions' ends are refined; stays that the refinement leaves too short go the same way.
    auto dropShort = [&](auto isShort) {
        std::vector<Stay> kept;
        bool dropped = false;
        for (const Stay& stay : stays) {
            if (isShort(stay)) {
                ++r.shortStays;
                dropped = true;
                continue;
            }
            if (!kept.empty() && oneLevel(kept.back().mean(), kept.back().count, kept.back().duration(s),
                                          stay.mean(), stay.count, stay.duration(s), r.noiseHpa, r.binS, p)) {
                Stay& back = kept.back();
                back.last = stay.last;
                back.sum += stay.sum;
                back.count += stay.count;
                back.lastPieceMean = stay.lastPieceMean;
                back.lastPieceCount = stay.lastPieceCount;
                back.lastPieceS = stay.lastPieceS;
            } else {
                kept.push_back(stay);
            }
        }
        stays = std::move(kept);
        return dropped;
    };
    dropShort([&](const Stay& stay) { return stay.duration(s) < p.minPlateauS; });
    for (;;) {
        for (Stay& stay : stays)
            stay.refined = {stay.first, stay.last, s.timeS[stay.first], s.timeS[stay.last]};
        for (std::size_t i = 0; i + 1 < stays.size(); ++i) {
            const auto [t1, t2] = fitHinge(s, stays[i], stays[i + 1], r.binS / 2, r.noiseHpa, p);
            PlateauSpan& a = stays[i].refined;
            PlateauSpan& b = stays[i + 1].refined;
            a.endS = t1;
            b.startS = t2;
            while (a.last > a.first && s.timeS[a.last] > t1)
                --a.last;
            while (a.last + 1 < b.first && s.timeS[a.last + 1] <= t1)
                ++a.last;
            while (b.first < b.last && s.timeS[b.first] < t2)
                ++b.first;
            while (b.first > a.last + 1 && s.timeS[b.first - 1] >= t2)
                --b.first;
        }
        if (!dropShort(
                [&](const Stay& stay) { return stay.refined.endS - stay.refined.startS < p.minPlateauS; }))
            break;
    }
    for (const Stay& stay : stays)
        r.plateaus.push_back(stay.refined);

    return r;
}

} // namespace waymark
