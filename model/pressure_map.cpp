#include "pressure_map.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace waymark {

namespace {

struct Position {
    double x, y;
};

/// Where the path was at `t` (path time), interpolated between the poses around it; nothing outside the
/// path's time or in a gap longer than `maxGapS`.
std::optional<Position> positionAt(const std::vector<StampedPose>& path, double t, double maxGapS) {
    if (t < path.front().t || t > path.back().t)
        return std::nullopt;
    auto next = std::upper_bound(path.begin(), path.end(), t,
                                 [](double time, const StampedPose& p) { return time < p.t; });
    if (next == path.end())
        return Position{path.back().position.x(), path.back().position.y()};
    const StampedPose& b = *next;
    const StampedPose& a = *(next - 1);
    if (b.t - a.t > maxGapS)
        return std::nullopt;
    const double u = b.t > a.t ? (t - a.t) / (b.t - a.t) : 0.0;
    const Eigen::Vector3d at = a.position + u * (b.position - a.position);
    return Position{at.x(), at.y()};
}

/// Seconds since 1970 rather than since the run's start (no run lasts 3 years).
bool hasAbsoluteTimes(const Trajectory& path) {
    return path.startTime() > 1e8;
}

Error mapError(const QString& message) {
    return Error{{}, {}, message, {}};
}

} // namespace

Result<PressureMap> buildPressureMap(const PressureSeries& log, const Trajectory& path,
                                     const Segmentation& segmentation, const PressureMapParameters& p) {
    if (path.samples().size() < 2)
        return mapError(QStringLiteral("the path needs at least two poses"));
    if (log.empty())
        return mapError(QStringLiteral("the pressure log is empty"));
    const bool temperature = p.quantity == MapQuantity::Temperature;
    if (temperature && !log.hasTemperature())
        return mapError(QStringLiteral("the log has no temperature column: no temperature map"));
    if (!(p.radiusM > 0) || !(p.cellM > 0) || p.radiusM / p.cellM > 200)
        return mapError(
            QStringLiteral("radius and cell size must be positive, the radius at most 200 cells"));

    PressureMap m;
    // Path time = log time + offset.
    double offset = path.startTime();
    const bool absoluteTimes = hasAbsoluteTimes(path);
    if (absoluteTimes && log.startEpochS) {
        offset = *log.startEpochS;
        m.alignedByClock = true;
    } else {
        m.notes << QStringLiteral("log and path aligned by their first samples (%1 has no absolute clock)")
                       .arg(absoluteTimes ? QStringLiteral("the log") : QStringLiteral("the path"));
    }

    // Positions of the samples.
    const std::size_t n = log.size();
    std::vector<Position> at(n, Position{std::numeric_limits<double>::quiet_NaN(), 0.0});
    for (std::size_t i = 0; i < n; ++i) {
        if (const auto pos = positionAt(path.samples(), log.timeS[i] + offset, p.maxPoseGapS)) {
            at[i] = *pos;
            ++m.samplesMatched;
        }
    }
    m.samplesOffPath = n - m.samplesMatched;
    if (m.samplesMatched == 0)
        return mapError(QStringLiteral("no sample of the log lies within the path's time (log %1–%2 s, path "
                                       "%3–%4 s in the path's clock)")
                            .arg(log.timeS.front() + offset, 0, 'f', 1)
                            .arg(log.timeS.back() + offset, 0, 'f', 1)
                            .arg(path.startTime(), 0, 'f', 1)
                            .arg(path.endTime(), 0, 'f', 1));

    // The floor of each sample (−1 in a transition), and the layer's floor.
    std::vector<int> floorOf(n, -1);
    for (const FloorSegment& s : segmentation.segments)
        for (std::size_t i = s.firstSample; i <= s.lastSample && i < n; ++i)
            floorOf[i] = s.floorOrder;
    std::vector<std::size_t> perFloor(segmentation.floors.size(), 0);
    for (std::size_t i = 0; i < n; ++i)
        if (floorOf[i] >= 0 && !std::isnan(at[i].x))
            ++perFloor[std::size_t(floorOf[i])];
    m.floorOrder = p.floorOrder;
    if (m.floorOrder < 0)
        m.floorOrder = int(std::max_element(perFloor.begin(), perFloor.end()) - perFloor.begin());
    if (m.floorOrder >= int(perFloor.size()) || perFloor[std::size_t(m.floorOrder)] == 0)
        return mapError(QStringLiteral("floor %1 has no sample on the path (the log has %2 floor(s))")
                            .arg(p.floorOrder)
                            .arg(perFloor.size()));
    if (perFloor.size() > 1)
        m.notes << QStringLiteral("the layer shows floor %1 (%2 of %3 placed samples); the log has %4 floors")
                       .arg(m.floorOrder)
                       .arg(perFloor[std::size_t(m.floorOrder)])
                       .arg(m.samplesMatched)
                       .arg(perFloor.size());

    // The grid around the used samples.
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    for (std::size_t i = 0; i < n; ++i)
        if (floorOf[i] == m.floorOrder && !std::isnan(at[i].x)) {
            x0 = std::min(x0, at[i].x);
            x1 = std::max(x1, at[i].x);
            y0 = std::min(y0, at[i].y);
            y1 = std::max(y1, at[i].y);
        }
    QuantityGrid& g = m.grid;
    g.cellM = p.cellM;
    g.originX = std::floor((x0 - p.radiusM) / p.cellM) * p.cellM;
    g.originY = std::floor((y0 - p.radiusM) / p.cellM) * p.cellM;
    g.width = int(std::ceil((x1 + p.radiusM - g.originX) / p.cellM)) + 1;
    g.height = int(std::ceil((y1 + p.radiusM - g.originY) / p.cellM)) + 1;
    if (double(g.width) * double(g.height) > 64e6)
        return mapError(QStringLiteral("the path spans %1 × %2 m: too large for cells of %3 m")
                            .arg(x1 - x0, 0, 'f', 0)
                            .arg(y1 - y0, 0, 'f', 0)
                            .arg(p.cellM));
    const std::size_t cells = std::size_t(g.width) * std::size_t(g.height);
    std::vector<double> sum(cells, 0.0), weight(cells, 0.0);
    const int reach = int(std::ceil(p.radiusM / p.cellM));
    const double twoSigma2 = 2 * (p.radiusM / 2) * (p.radiusM / 2);
    const std::vector<double>& values = temperature ? log.temperatureC : log.pressureHpa;
    for (std::size_t i = 0; i < n; ++i) {
        if (floorOf[i] != m.floorOrder || std::isnan(at[i].x) || !std::isfinite(values[i]))
            continue;
        ++m.samplesUsed;
        const int cx = int((at[i].x - g.originX) / p.cellM);
        const int cy = int((at[i].y - g.originY) / p.cellM);
        for (int row = std::max(0, cy - reach); row <= std::min(g.height - 1, cy + reach); ++row) {
            const double dy = g.originY + (row + 0.5) * p.cellM - at[i].y;
            for (int column = std::max(0, cx - reach); column <= std::min(g.width - 1, cx + reach);
                 ++column) {
                const double dx = g.originX + (column + 0.5) * p.cellM - at[i].x;
                const double d2 = dx * dx + dy * dy;
                if (d2 > p.radiusM * p.radiusM)
                    continue;
                const double w = std::exp(-d2 / twoSigma2);
                const std::size_t k = std::size_t(row) * std::size_t(g.width) + std::size_t(column);
                sum[k] += w * values[i];
                weight[k] += w;
            }
        }
    }
    g.values.assign(cells, std::numeric_limits<float>::quiet_NaN());
    double total = 0.0, squares = 0.0;
    g.min = std::numeric_limits<double>::infinity();
    g.max = -g.min;
    for (std::size_t k = 0; k < cells; ++k) {
        if (weight[k] <= 0)
            continue;
        const double v = sum[k] / weight[k];
        g.values[k] = float(v);
        ++g.cellsWithValue;
        total += v;
        squares += v * v;
        g.min = std::min(g.min, v);
        g.max = std::max(g.max, v);
    }
    if (g.cellsWithValue > 0) {
        g.mean = total / double(g.cellsWithValue);
        g.stddev = std::sqrt(std::max(0.0, squares / double(g.cellsWithValue) - g.mean * g.mean));
    }

    // Elevator candidates: transitions the robot stood still through, clustered by place.
    const auto& transitions = segmentation.transitions;
    for (std::size_t t = 0; t < transitions.size(); ++t) {
        std::vector<Position> ride;
        bool complete = true;
        auto add = [&](double logTime) {
            if (const auto pos = positionAt(path.samples(), logTime + offset, p.maxPoseGapS))
                ride.push_back(*pos);
            else
                complete = false;
        };
        add(transitions[t].startS);
        for (std::size_t i = transitions[t].firstSample; i <= transitions[t].lastSample && i < n; ++i)
            add(log.timeS[i]);
        add(transitions[t].endS);
        if (!complete)
            continue; // the path does not cover the whole ride: no way to tell whether it stood still
        Position mean{0, 0};
        for (const Position& q : ride) {
            mean.x += q.x / double(ride.size());
            mean.y += q.y / double(ride.size());
        }
        double spread = 0.0;
        for (const Position& q : ride)
            spread = std::max(spread, std::hypot(q.x - mean.x, q.y - mean.y));
        if (spread > p.standStillM)
            continue;
        const std::pair<int, int> floors{segmentation.segments[t].floorOrder,
                                         segmentation.segments[t + 1].floorOrder};
        auto near = std::find_if(m.candidates.begin(), m.candidates.end(), [&](const ElevatorCandidate& c) {
            return std::hypot(c.x - mean.x, c.y - mean.y) <= p.clusterM;
        });
        if (near == m.candidates.end()) {
            m.candidates.push_back({mean.x, mean.y, spread, {}, {}});
            near = m.candidates.end() - 1;
        }
        const double k = double(near->rides.size());
        near->x = (near->x * k + mean.x) / (k + 1);
        near->y = (near->y * k + mean.y) / (k + 1);
        near->spreadM = std::max(near->spreadM, spread);
        near->rides.emplace_back(transitions[t].startS, transitions[t].endS);
        near->floorsJoined.push_back(floors);
    }
    return m;
}

} // namespace waymark
