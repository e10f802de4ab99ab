#include "sim_world.h"

#include "model/topology_builder.h"

#include <cmath>

namespace waymark::sim {

namespace {
// Searched paths kept; beyond this the cache starts afresh (orders to arbitrary points can add many).
constexpr int kMaxCachedPaths = 20000;
// Each POI is tried against this many others when checking that routes leave from it.
constexpr int kRouteChecksPerPoi = 5;
} // namespace

SimWorld::~SimWorld() = default;

Result<std::unique_ptr<SimWorld>> SimWorld::create(Project project, double speedMps, TraversalRules rules) {
    if (project.pois.empty())
        return Error{{}, {}, QStringLiteral("the project has no POI: the robots drive between POIs"), {}};
    std::unique_ptr<SimWorld> w(new SimWorld);
    w->m_project = std::move(project);
    w->m_rules = rules;
    w->m_speedMps = speedMps;
    TopologyBuilder builder(rules);
    w->m_topology = builder.build(w->m_project);
    w->m_router = std::make_unique<Router>(w->m_topology, w->m_project.schedules, RouterOptions{speedMps});
    for (const EdgeCostSchedule& s : w->m_project.schedules) {
        w->m_scheduleIndex.insert(s.id, int(w->m_profiles.size()));
        w->m_profiles.emplace_back(s);
    }
    for (const LocalMap& m : w->m_project.maps) {
        if (!m.scheduleId.isEmpty() && w->m_scheduleIndex.contains(m.scheduleId))
            w->m_mapProfiles.insert(m.id, w->m_scheduleIndex.value(m.scheduleId));
        if (m.grid)
            w->m_grids.insert(m.id, MapGrid{m.grid.get(), nullptr});
    }

    const Project& p = w->m_project;
    QString firstProblem;
    for (const Poi& poi : p.pois) {
        if (poi.category == PoiCategory::Charger) {
            w->m_chargers.push_back(&poi);
            continue;
        }
        int tries = 0;
        for (const Poi& other : p.pois) {
            if (other.id == poi.id || other.category == PoiCategory::Charger)
                continue;
            const auto route = w->m_router->route(poi.id, other.id, 0.0);
            if (route) {
                w->m_destinations.push_back(&poi);
                break;
            }
            if (firstProblem.isEmpty())
                firstProblem = route.error().message;
            if (++tries == kRouteChecksPerPoi)
                break;
        }
    }
    if (w->m_destinations.size() < 2)
        return Error{{},
                     {},
                     QStringLiteral("no route joins two POIs of the project, so the robots have nowhere to "
                                    "go%1")
                         .arg(firstProblem.isEmpty() ? QString() : QStringLiteral(": ") + firstProblem),
                     {}};
    return w;
}

std::optional<Pose2D> SimWorld::placement(const QString& switchingNodeId, const QString& mapId) const {
    const SwitchingNode* s = m_project.find<SwitchingNode>(switchingNodeId);
    if (!s)
        return std::nullopt;
    const auto it = s->placements.find(mapId);
    if (it == s->placements.end())
        return std::nullopt;
    return *it;
}

const Connector* SimWorld::connectorJoining(const QString& a, const QString& b) const {
    for (const Connector& c : m_project.connectors)
        if (a != b && c.nodeIds.contains(a) && c.nodeIds.contains(b))
            return &c;
    return nullptr;
}

int SimWorld::connectorProfile(const Connector& connector) const {
    return m_scheduleIndex.value(connector.scheduleId, -1);
}

double SimWorld::multiplierAt(int profile, WeekTime t) const {
    return profile < 0 ? 1.0 : m_profiles[std::size_t(profile)].multiplierAt(wrapWeekTime(t));
}

double SimWorld::travelTime(int profile, double nominalS, WeekTime enter) const {
    return profile < 0 ? nominalS
                       : m_profiles[std::size_t(profile)].travelTime(nominalS, wrapWeekTime(enter));
}

std::optional<double> SimWorld::pressureHpa(const QString& mapId) const {
    const LocalMap* m = m_project.find<LocalMap>(mapId);
    const Floor* f = m ? m_project.find<Floor>(m->floorId) : nullptr;
    return f ? f->meanPressureHpa : std::nullopt;
}

std::optional<CellIndex> SimWorld::standingCell(const MapGrid& map, const Point2D& p) const {
    const auto cell = map.grid->cellAt(p);
    if (!cell)
        return std::nullopt;
    if (map.mask->at(cell->col, cell->row) == TraversabilityMask::Free)
        return cell;
    // A point just inside the inflated band (a POI by a wall): the nearest free cell within the robot's
    // radius and two cells, as the topology snaps its nodes.
    const double limit = std::max(0.0, m_rules.robotRadiusM) + 2.0 * map.grid->resolution();
    const int reach = int(std::ceil(limit / map.grid->resolution()));
    std::optional<CellIndex> best;
    double bestDistance = limit;
    for (int row = cell->row - reach; row <= cell->row + reach; ++row)
        for (int col = cell->col - reach; col <= cell->col + reach; ++col) {
            if (!map.mask->contains(col, row) || map.mask->at(col, row) != TraversabilityMask::Free)
                continue;
            const double d = distance(p, map.grid->cellCenter(col, row));
            if (d <= bestDistance) {
                bestDistance = d;
                best = CellIndex{col, row};
            }
        }
    return best;
}

Path SimWorld::gridPath(const QString& mapId, const Point2D& from, const Point2D& to) {
    const auto it = m_grids.find(mapId);
    if (it == m_grids.end())
        return nullptr;
    MapGrid& map = *it;
    if (!map.mask)
        map.mask = std::make_shared<TraversabilityMask>(*map.grid, m_rules);
    const auto a = standingCell(map, from), b = standingCell(map, to);
    if (!a || !b)
        return nullptr;
    const QString key =
        QStringLiteral("%1|%2|%3|%4|%5").arg(mapId).arg(a->col).arg(a->row).arg(b->col).arg(b->row);
    auto cached = m_pathCache.find(key);
    if (cached == m_pathCache.end()) {
        if (m_pathCache.size() >= kMaxCachedPaths)
            m_pathCache.clear();
        const auto found = m_planner.findPath(*map.mask, *a, *b);
        cached = m_pathCache.insert(
            key, found ? std::make_shared<const std::vector<CellIndex>>(found->corners) : nullptr);
    }
    if (!*cached)
        return nullptr;
    auto points = std::make_shared<std::vector<Point2D>>();
    points->reserve((*cached)->size() + 2);
    points->push_back(from);
    for (const CellIndex& c : **cached) {
        const Point2D p = map.grid->cellCenter(c.col, c.row);
        if (p != points->back())
            points->push_back(p);
    }
    if (to != points->back())
        points->push_back(to);
    return points;
}

} // namespace waymark::sim
