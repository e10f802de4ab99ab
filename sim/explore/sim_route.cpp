#include "sim_route.h"

#include "model/grid_planner.h"
#include "model/traversability_mask.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>

namespace waymark::explore {

// ---- Trajectory ----

Trajectory::Trajectory(const Pose2D& start, double speed, double turnRate)
    : m_speed(speed)
    , m_turnRate(turnRate)
    , m_end(start) {}

void Trajectory::add(const Pose2D& to, double duration, double travel) {
    Segment s;
    s.t0 = this->duration();
    s.duration = duration;
    s.from = m_end;
    s.to = to;
    s.travel0 = m_segments.empty() ? 0.0 : m_segments.back().travel0 + m_segments.back().travel;
    s.travel = travel;
    m_segments.push_back(s);
    m_end = to;
}

void Trajectory::turnTo(double heading) {
    const double delta = normalizeAngle(heading - m_end.theta);
    if (std::abs(delta) < 1e-9)
        return;
    // A turn of a 0.25 m wheel base wears SLAM about as much as driving that far.
    add({m_end.x, m_end.y, m_end.theta + delta}, std::abs(delta) / m_turnRate, std::abs(delta) * 0.25);
}

void Trajectory::driveTo(const Point2D& p) {
    const double length = std::hypot(p.x - m_end.x, p.y - m_end.y);
    if (length < 1e-6)
        return;
    turnTo(std::atan2(p.y - m_end.y, p.x - m_end.x));
    add({p.x, p.y, m_end.theta}, length / m_speed, length);
}

void Trajectory::dwell(double seconds) {
    if (seconds > 0)
        add(m_end, seconds, 0.0);
}

const Trajectory::Segment* Trajectory::segmentAt(double t) const {
    if (m_segments.empty())
        return nullptr;
    auto it = std::upper_bound(m_segments.begin(), m_segments.end(), t,
                               [](double time, const Segment& s) { return time < s.t0; });
    if (it != m_segments.begin())
        --it;
    return &*it;
}

Pose2D Trajectory::poseAt(double t) const {
    const Segment* s = segmentAt(t);
    if (!s)
        return m_end;
    const double f = s->duration > 0 ? std::clamp((t - s->t0) / s->duration, 0.0, 1.0) : 1.0;
    return {s->from.x + f * (s->to.x - s->from.x), s->from.y + f * (s->to.y - s->from.y),
            s->from.theta + f * (s->to.theta - s->from.theta)};
}

double Trajectory::travelAt(double t) const {
    const Segment* s = segmentAt(t);
    if (!s)
        return 0.0;
    const double f = s->duration > 0 ? std::clamp((t - s->t0) / s->duration, 0.0, 1.0) : 1.0;
    return s->travel0 + f * s->travel;
}

// ---- Drift ----

DriftModel::DriftModel(std::uint64_t seed)
    : m_rng(seed * 0x9e3779b97f4a7c15ULL + 0x5851f42d4c957f2dULL) {}

Pose2D DriftModel::errorAt(double travelM) {
    const double ds = std::max(0.0, travelM - m_travel);
    m_travel = std::max(m_travel, travelM);
    if (ds <= 0)
        return m_error;
    std::normal_distribution<double> n(0.0, 1.0);
    const double scale = std::sqrt(ds / 10.0);
    const double pull = std::exp(-ds / 60.0);
    const double xy = 0.01, yaw = 0.2 * std::numbers::pi / 180.0;
    m_error.x = std::clamp(m_error.x * pull + xy * scale * n(m_rng), -0.06, 0.06);
    m_error.y = std::clamp(m_error.y * pull + xy * scale * n(m_rng), -0.06, 0.06);
    m_error.theta = std::clamp(m_error.theta * pull + yaw * scale * n(m_rng), -3 * yaw, 3 * yaw);
    return m_error;
}

// ---- Route ----

namespace {

class Planner {
public:
    Planner(const Scene& scene, const RouteOptions& options)
        : m_grid(*scene.grid)
        , m_walls(*scene.walls)
        , m_mask(m_grid, TraversalRules{options.robotRadiusM, false, 65}) {}

    std::optional<CellIndex> freeCell(const Point2D& p) const {
        const auto cell = m_grid.cellAt(p);
        if (!cell || m_mask.at(cell->col, cell->row) != TraversabilityMask::Free)
            return std::nullopt;
        return cell;
    }
    /// The Free cell nearest to p within `radius`.
    std::optional<CellIndex> nearestFreeCell(const Point2D& p, double radius) const {
        const Point2D g = m_grid.toGridCoordinates(p);
        const int r = int(std::ceil(radius / m_grid.resolution()));
        std::optional<CellIndex> best;
        double bestD = 1e18;
        for (int row = int(g.y) - r; row <= int(g.y) + r; ++row)
            for (int col = int(g.x) - r; col <= int(g.x) + r; ++col) {
                if (!m_mask.contains(col, row) || m_mask.at(col, row) != TraversabilityMask::Free)
                    continue;
                const double d = std::hypot(col + 0.5 - g.x, row + 0.5 - g.y);
                if (d < bestD) {
                    bestD = d;
                    best = CellIndex{col, row};
                }
            }
        return best;
    }
    /// True when the robot can drive straight from a to b (every cell it passes is Free).
    bool straight(const Point2D& a, const Point2D& b) const {
        const double length = distance(a, b);
        const int steps = int(std::ceil(length / (m_grid.resolution() * 0.25))) + 1;
        for (int i = 0; i <= steps; ++i) {
            const double f = double(i) / steps;
            if (!freeCell({a.x + f * (b.x - a.x), a.y + f * (b.y - a.y)}))
                return false;
        }
        return true;
    }
    std::vector<std::optional<GridPath>> paths(CellIndex from, const std::vector<CellIndex>& to) {
        return m_planner.findPaths(m_mask, from, to);
    }
    Point2D centre(CellIndex c) const { return m_grid.cellCenter(c.col, c.row); }
    const TraversabilityMask& mask() const { return m_mask; }
    const WallCaster& walls() const { return m_walls; }

private:
    const OccupancyGrid& m_grid;
    const WallCaster& m_walls;
    TraversabilityMask m_mask;
    GridPlanner m_planner;
};

/// Where the robot stops to look at a doorplate: the base pose, facing the plate's centre.
std::vector<Pose2D> viewpoints(const Planner& planner, const SimCode& code, const RouteOptions& o) {
    const Eigen::Vector3d c = code.pose.translation();
    const double angles[] = {-30.0, -10.0, 10.0, 30.0};
    const double fractions[] = {0.15, 0.85, 0.45, 0.7};
    std::vector<Pose2D> result;
    for (int i = 0; i < 4; ++i) {
        bool found = false;
        // Shrink the angle and try the other distances of the range before giving a viewpoint up.
        for (double shrink = 0.0; shrink <= std::abs(angles[i]) && !found; shrink += 5.0) {
            const double a = (std::abs(angles[i]) - shrink) * (angles[i] < 0 ? -1 : 1);
            if (std::abs(a) > o.maxViewAngleDeg)
                continue;
            for (int k = 0; k < 9 && !found; ++k) {
                const double f = std::fmod(fractions[i] + k * 0.37, 1.0);
                const double d = o.viewMinM + 0.05 + f * (o.viewMaxM - o.viewMinM - 0.1);
                const double dir = code.theta + a * std::numbers::pi / 180.0;
                const Point2D camera{c.x() + d * std::cos(dir), c.y() + d * std::sin(dir)};
                const Point2D base{camera.x + o.cameraForwardM * std::cos(dir),
                                   camera.y + o.cameraForwardM * std::sin(dir)};
                if (!planner.freeCell(base) || !planner.walls().lineOfSight(camera, {c.x(), c.y()}))
                    continue;
                result.push_back({base.x, base.y, normalizeAngle(dir + std::numbers::pi)});
                found = true;
            }
        }
    }
    return result;
}

struct Target {
    int code = -1;
    std::vector<Pose2D> views;    ///< doorplates: viewpoints in angular order; markers: the spot under it
    std::vector<CellIndex> cells; ///< the cell of the first and of the last view
};

void follow(Trajectory& trajectory, const Planner& planner, const GridPath& path, const Point2D& goal) {
    for (std::size_t i = 1; i + 1 < path.corners.size(); ++i)
        trajectory.driveTo(planner.centre(path.corners[i]));
    trajectory.driveTo(goal);
}

} // namespace

Result<Route> planRoute(const Scene& scene, const RouteOptions& options) {
    Planner planner(scene, options);
    Route route;
    std::vector<Target> targets;
    for (int i = 0; i < int(scene.codes.size()); ++i) {
        const SimCode& code = scene.codes[std::size_t(i)];
        Target t;
        t.code = i;
        if (code.kind == CodeKind::Doorplate) {
            t.views = viewpoints(planner, code, options);
        } else {
            const Eigen::Vector3d c = code.pose.translation();
            if (const auto cell = planner.nearestFreeCell({c.x(), c.y()}, 1.5)) {
                const Point2D p =
                    planner.freeCell({c.x(), c.y()}) ? Point2D{c.x(), c.y()} : planner.centre(*cell);
                t.views.push_back({p.x, p.y, 0.0});
            }
        }
        if (t.views.empty()) {
            route.warnings
                << (code.kind == CodeKind::Doorplate
                        ? QStringLiteral("no free space in front of the doorplate of '%1'").arg(code.poiName)
                        : QStringLiteral("no free space under marker %1").arg(code.tagId));
            continue;
        }
        for (const Pose2D& v : {t.views.front(), t.views.back()})
            t.cells.push_back(*planner.freeCell({v.x, v.y}));
        targets.push_back(std::move(t));
    }
    if (targets.empty())
        return Error{{},
                     QStringLiteral("--map %1").arg(scene.mapId),
                     QStringLiteral("the map has no doorplate or marker the robot can reach"),
                     {}};

    // The start: a random free cell from which the most targets can be reached.
    std::mt19937_64 rng(options.seed);
    std::vector<CellIndex> free;
    for (int row = 0; row < planner.mask().height(); ++row)
        for (int col = 0; col < planner.mask().width(); ++col)
            if (planner.mask().at(col, row) == TraversabilityMask::Free)
                free.push_back({col, row});
    if (free.empty())
        return Error{
            {}, QStringLiteral("--map %1").arg(scene.mapId), QStringLiteral("the map has no free space"), {}};
    std::vector<CellIndex> allCells;
    for (const Target& t : targets)
        allCells.insert(allCells.end(), t.cells.begin(), t.cells.end());
    CellIndex start = free.front();
    int bestReached = -1;
    for (int attempt = 0; attempt < 20; ++attempt) {
        const CellIndex candidate = free[std::uniform_int_distribution<std::size_t>(0, free.size() - 1)(rng)];
        const auto paths = planner.paths(candidate, allCells);
        const int reached =
            int(std::count_if(paths.begin(), paths.end(), [](const auto& p) { return p.has_value(); }));
        if (reached > bestReached) {
            bestReached = reached;
            start = candidate;
        }
        if (reached == int(allCells.size()))
            break;
    }
    const Point2D s = planner.centre(start);
    route.trajectory = Trajectory({s.x, s.y, std::uniform_real_distribution<double>(-3.14159, 3.14159)(rng)},
                                  options.speed, options.turnRate);
    Trajectory& trajectory = route.trajectory;

    std::vector<bool> done(targets.size(), false);
    for (std::size_t visit = 0; visit < targets.size(); ++visit) {
        const Pose2D here = trajectory.end();
        const CellIndex from = planner.freeCell({here.x, here.y}).value_or(start);
        std::vector<CellIndex> cells;
        std::vector<std::pair<std::size_t, int>> owner; // target, end (0 first view, 1 last)
        for (std::size_t i = 0; i < targets.size(); ++i)
            if (!done[i])
                for (int e = 0; e < 2; ++e) {
                    cells.push_back(targets[i].cells[std::size_t(e)]);
                    owner.emplace_back(i, e);
                }
        const auto paths = planner.paths(from, cells);
        std::optional<std::size_t> best;
        for (std::size_t k = 0; k < paths.size(); ++k)
            if (paths[k] && (!best || paths[k]->cost < paths[*best]->cost))
                best = k;
        if (!best) {
            for (std::size_t i = 0; i < targets.size(); ++i)
                if (!done[i]) {
                    const SimCode& code = scene.codes[std::size_t(targets[i].code)];
                    route.warnings << QStringLiteral("no path to %1")
                                          .arg(code.kind == CodeKind::Doorplate
                                                   ? QStringLiteral("the doorplate of '%1'").arg(code.poiName)
                                                   : QStringLiteral("marker %1").arg(code.tagId));
                }
            break;
        }
        const auto [index, end] = owner[*best];
        Target& target = targets[index];
        done[index] = true;
        std::vector<Pose2D> views = target.views;
        if (end == 1)
            std::reverse(views.begin(), views.end());
        follow(trajectory, planner, *paths[*best], {views.front().x, views.front().y});
        const SimCode& code = scene.codes[std::size_t(target.code)];
        for (std::size_t v = 0; v < views.size(); ++v) {
            if (v > 0) {
                const Pose2D at = trajectory.end();
                if (planner.straight({at.x, at.y}, {views[v].x, views[v].y})) {
                    trajectory.driveTo({views[v].x, views[v].y});
                } else {
                    const auto path = planner.paths(*planner.freeCell({at.x, at.y}),
                                                    {*planner.freeCell({views[v].x, views[v].y})});
                    if (!path[0])
                        continue;
                    follow(trajectory, planner, *path[0], {views[v].x, views[v].y});
                }
            }
            if (code.kind == CodeKind::Doorplate) {
                trajectory.turnTo(views[v].theta);
                trajectory.dwell(options.dwellS);
            }
        }
        route.visitedCodes.push_back(target.code);
    }
    trajectory.dwell(0.5);
    return route;
}

} // namespace waymark::explore
