#include "route_run.h"

#include "model/grid_planner.h"
#include "model/traversability_mask.h"

#include <algorithm>
#include <cmath>

namespace waymark::sim {

namespace {

/// The polyline from `a` to `b`: the grid's shortest path, or the straight line when there is none.
std::vector<Point2D> leg(const OccupancyGrid& grid, const TraversabilityMask& mask, GridPlanner& planner,
                         const Point2D& a, const Point2D& b) {
    const auto from = grid.cellAt(a);
    const auto to = grid.cellAt(b);
    if (from && to)
        if (const auto path = planner.findPath(mask, *from, *to)) {
            std::vector<Point2D> points{a};
            for (std::size_t i = 1; i + 1 < path->corners.size(); ++i)
                points.push_back(grid.cellCenter(path->corners[i].col, path->corners[i].row));
            points.push_back(b);
            return points;
        }
    return {a, b};
}

double length(const std::vector<Point2D>& line) {
    double sum = 0.0;
    for (std::size_t i = 1; i < line.size(); ++i)
        sum += std::hypot(line[i].x - line[i - 1].x, line[i].y - line[i - 1].y);
    return sum;
}

/// The point `distance` metres along `line`.
Point2D along(const std::vector<Point2D>& line, double distance) {
    for (std::size_t i = 1; i < line.size(); ++i) {
        const double d = std::hypot(line[i].x - line[i - 1].x, line[i].y - line[i - 1].y);
        if (distance <= d && d > 0) {
            const double u = distance / d;
            return {line[i - 1].x + u * (line[i].x - line[i - 1].x),
                    line[i - 1].y + u * (line[i].y - line[i - 1].y)};
        }
        distance -= d;
    }
    return line.back();
}

} // namespace

Result<RouteRun> simulateRouteRun(const Project& project, const QString& mapId,
                                  const PressureSimOptions& pressure, const RouteRunOptions& options) {
    const LocalMap* map = project.find<LocalMap>(mapId);
    if (!map || !map->grid)
        return Error{{}, {}, QStringLiteral("no loaded map '%1' in the project").arg(mapId), {}};
    const auto nodes = project.switchingNodesOnMap(mapId);
    if (nodes.empty())
        return Error{
            {}, {}, QStringLiteral("map '%1' has no switching node to ride an elevator from").arg(mapId), {}};
    const auto pois = project.poisOnMap(mapId);
    if (pois.empty())
        return Error{{}, {}, QStringLiteral("map '%1' has no POI to drive to").arg(mapId), {}};

    // The building: the project's floors, bottom-up.
    Building building;
    const auto floors = project.floorsByOrder();
    bool elevations = false;
    for (const Floor* f : floors)
        elevations = elevations || f->elevationM != 0.0;
    int mapFloor = 0;
    for (std::size_t i = 0; i < floors.size(); ++i) {
        building.floors.push_back({floors[i]->name, elevations ? floors[i]->elevationM : 3.5 * double(i)});
        if (floors[i]->id == map->floorId)
            mapFloor = int(i);
    }
    if (building.floors.size() < 2)
        building.floors = {{QStringLiteral("0"), 0.0}, {QStringLiteral("1"), 3.5}};
    const int other = mapFloor + 1 < int(building.floors.size()) ? mapFloor + 1 : mapFloor - 1;

    // The tour: elevator, every POI, elevator.
    const OccupancyGrid& grid = *map->grid;
    const TraversabilityMask mask(grid, TraversalRules{});
    GridPlanner planner;
    // The elevator: a switching node of an elevator connector when there is one on this map.
    const SwitchingNode* elevator = nodes.front();
    for (const Connector& c : project.connectors)
        for (const SwitchingNode* n : nodes)
            if (c.kind == ConnectorKind::Elevator && c.nodeIds.contains(n->id))
                elevator = n;
    const Pose2D node = elevator->placements.value(mapId);
    std::vector<Point2D> stops{{node.x, node.y}};
    for (const Poi* poi : pois)
        stops.push_back({poi->pose.x, poi->pose.y});
    stops.push_back({node.x, node.y});
    std::vector<Point2D> tour;
    for (std::size_t i = 1; i < stops.size(); ++i) {
        const auto part = leg(grid, mask, planner, stops[i - 1], stops[i]);
        tour.insert(tour.end(), part.begin() + (tour.empty() ? 0 : 1), part.end());
    }
    const double tourS = length(tour) / options.speedMps;

    RouteRun out;
    out.elevator = stops.front();
    const std::vector<int> visits{mapFloor, other, mapFloor};
    out.run = simulateRun(building, visits, {tourS + 10.0}, pressure);
    const double epoch = out.run.log.startEpochS.value_or(0.0);

    // Poses: the tour at the start of each stay, then standing in the elevator.
    const double dt = 1.0 / options.poseRateHz;
    const double end = out.run.log.timeS.back();
    std::vector<StampedPose> poses;
    for (double t = 0.0; t <= end + 1e-9; t += dt) {
        Point2D p = out.elevator;
        for (const auto& [start, stop] : out.run.stays)
            if (t >= start && t < start + tourS)
                p = along(tour, (t - start) * options.speedMps);
        poses.push_back(
            StampedPose{epoch + t, Eigen::Vector3d(p.x, p.y, 0.0), Eigen::Quaterniond::Identity()});
    }
    out.path = Trajectory(poses);

    // The warm room at the first POI, where the log was taken.
    const Point2D room = stops[1];
    const double twoSigma2 = 2 * options.roomRadiusM * options.roomRadiusM;
    PressureSeries& log = out.run.log;
    for (std::size_t i = 0; i < log.size(); ++i) {
        const auto k = std::min(poses.size() - 1, std::size_t(std::lround(log.timeS[i] / dt)));
        const Eigen::Vector3d& p = poses[k].position;
        const double w = std::exp(
            -((p.x() - room.x) * (p.x() - room.x) + (p.y() - room.y) * (p.y() - room.y)) / twoSigma2);
        log.pressureHpa[i] += options.roomOverpressureHpa * w;
        if (log.hasTemperature())
            log.temperatureC[i] += options.warmRoomC * w;
    }
    return out;
}

} // namespace waymark::sim
