#pragma once

#include "model/edge_cost_schedule.h"
#include "model/grid_planner.h"
#include "model/project.h"
#include "model/result.h"
#include "model/router.h"
#include "model/topology.h"
#include "model/traversability_mask.h"

#include <QHash>

#include <memory>
#include <optional>
#include <vector>

namespace waymark::sim {

using Path = std::shared_ptr<const std::vector<Point2D>>;

/// What the simulated robots drive in: the project, its global topology, one router, and grid paths
/// between any two points of a map (searched once, then cached). Single-threaded, as the simulator is.
class SimWorld {
public:
    /// Fails (naming the reason) when the project has no POI, or no two POIs a route joins.
    static Result<std::unique_ptr<SimWorld>> create(Project project, double speedMps,
                                                    TraversalRules rules = {});
    ~SimWorld();
    SimWorld(const SimWorld&) = delete;
    SimWorld& operator=(const SimWorld&) = delete;

    const Project& project() const { return m_project; }
    const Topology& topology() const { return m_topology; }
    const Router& router() const { return *m_router; }
    double speedMps() const { return m_speedMps; }

    /// POIs robots run errands to: all but the chargers, and only those a route leaves from.
    const std::vector<const Poi*>& destinations() const { return m_destinations; }
    const std::vector<const Poi*>& chargers() const { return m_chargers; }
    const Poi* poi(const QString& id) const { return m_project.find<Poi>(id); }
    /// Where a switching node is placed on a map.
    std::optional<Pose2D> placement(const QString& switchingNodeId, const QString& mapId) const;
    /// A connector that joins two switching nodes, or null.
    const Connector* connectorJoining(const QString& a, const QString& b) const;

    /// Schedules as profiles: -1 is "no schedule" (multiplier 1).
    int mapProfile(const QString& mapId) const { return m_mapProfiles.value(mapId, -1); }
    int connectorProfile(const Connector& connector) const;
    double multiplierAt(int profile, WeekTime t) const;
    double travelTime(int profile, double nominalS, WeekTime enter) const;

    /// The mean pressure of the map's floor, when the floor has one.
    std::optional<double> pressureHpa(const QString& mapId) const;

    /// A grid path on a map from `from` to `to` (the ends as given, the corners between them at cell
    /// centres), or null when there is none: an end outside the grid or boxed in.
    Path gridPath(const QString& mapId, const Point2D& from, const Point2D& to);

private:
    SimWorld() = default;
    struct MapGrid {
        const OccupancyGrid* grid = nullptr;
        std::shared_ptr<TraversabilityMask> mask; ///< built on first use
    };
    std::optional<CellIndex> standingCell(const MapGrid& map, const Point2D& p) const;

    Project m_project;
    TraversalRules m_rules;
    double m_speedMps = 0.8;
    Topology m_topology;
    std::unique_ptr<Router> m_router;
    std::vector<ScheduleProfile> m_profiles;
    QHash<QString, int> m_mapProfiles;
    QHash<QString, int> m_scheduleIndex;
    std::vector<const Poi*> m_destinations;
    std::vector<const Poi*> m_chargers;
    QHash<QString, MapGrid> m_grids;
    GridPlanner m_planner;
    /// Corner cells of searched paths, by map and end cells.
    QHash<QString, std::shared_ptr<const std::vector<CellIndex>>> m_pathCache;
};

} // namespace waymark::sim
