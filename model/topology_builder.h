#pragma once

#include "grid_planner.h"
#include "project.h"
#include "topology.h"
#include "traversability_mask.h"

#include <QHash>
#include <QSet>
#include <QStringList>

#include <memory>

namespace waymark {

/// Builds the global topology of a project and keeps what it computed: per map the inflated obstacle
/// mask (recomputed only when the map's grid or the traversal rules change) and every grid path
/// (recomputed only when one of its two end nodes moved). A build after an edit therefore searches only
/// the paths the edit can have changed: moving a POI on a map with n nodes searches its n - 1 paths,
/// renaming it none, adding a map only the paths on that map.
class TopologyBuilder {
public:
    struct Stats {
        int masksComputed = 0;
        int searches = 0;      ///< grid searches run (one Dijkstra may find the paths to many nodes)
        int pathsComputed = 0; ///< node pairs whose path was searched
        int pathsReused = 0;   ///< node pairs whose cached path was still valid
        std::size_t cellsExpanded = 0;
    };

    /// What a build computes on each map: the grid path of every pair of nodes (the local edges routes
    /// run on; quadratic in the nodes of a map), or only which nodes a path joins (`validate`: the same
    /// problems, no local edges; one labelling of the map's free regions, linear in its cells and nodes).
    enum class LocalPaths { Searched, ReachabilityOnly };

    explicit TopologyBuilder(TraversalRules rules = {}, LocalPaths localPaths = LocalPaths::Searched);
    ~TopologyBuilder();

    const TraversalRules& rules() const { return m_rules; }
    /// New rules invalidate every mask and path.
    void setRules(const TraversalRules& rules);

    /// The topology of `project`. Maps in `changedMaps` (every map when null) are re-examined: their
    /// grid and node positions are compared with what the cache holds. Other maps reuse their local
    /// topology unchanged; names, floors, schedules, links and connectors are always taken afresh.
    Topology build(const Project& project, const QSet<QString>* changedMaps = nullptr);

    /// The maps whose cached local topology holds this POI or switching node (an edit that removed or
    /// moved it away changes those maps).
    QStringList cachedMapsOf(const QString& objectId) const;

    const Stats& lastStats() const { return m_stats; }

private:
    struct MapCache;

    void examineMap(const Project& project, const LocalMap& map, MapCache& cache);
    void computePaths(MapCache& cache, const std::vector<std::vector<int>>& needed);
    void groupByPaths(MapCache& cache);
    void groupByRegions(MapCache& cache);

    TraversalRules m_rules;
    LocalPaths m_localPaths;
    QHash<QString, std::shared_ptr<MapCache>> m_cache;
    GridPlanner m_planner;
    Stats m_stats;
};

} // namespace waymark
