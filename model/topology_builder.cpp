#include "topology_builder.h"

#include "free_regions.h"

#include <QStringList>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace waymark {

namespace {

enum class SnapFailure : std::uint8_t { None, NoGrid, Outside, Blocked, TooClose };

// Where a node's grid paths start: its own cell when a robot fits there, else the nearest such cell
// within a little more than the robot radius that is reachable without crossing an obstacle (a POI
// placed against a wall, a tag in a doorway).
struct Snap {
    std::optional<CellIndex> cell;
    double offsetM = 0.0; ///< from the node's position to the centre of `cell`
    SnapFailure failure = SnapFailure::None;
};

double snapLimitM(const TraversalRules& rules, double resolution) {
    return std::max(0.0, rules.robotRadiusM) + 2.0 * resolution;
}

Snap snapToGrid(const OccupancyGrid& grid, const TraversabilityMask& mask, const TraversalRules& rules,
                const Point2D& p) {
    const auto cell = grid.cellAt(p);
    if (!cell)
        return {std::nullopt, 0.0, SnapFailure::Outside};
    const auto offset = [&](int col, int row) { return distance(p, grid.cellCenter(col, row)); };
    if (mask.at(cell->col, cell->row) == TraversabilityMask::Free)
        return {cell, offset(cell->col, cell->row), SnapFailure::None};

    const double limit = snapLimitM(rules, grid.resolution());
    const int reach = int(std::ceil(limit / grid.resolution())) + 1, side = 2 * reach + 1;
    std::vector<char> seen(std::size_t(side) * std::size_t(side), 0);
    const auto seenAt = [&](int col, int row) -> char& {
        return seen[std::size_t(row - cell->row + reach) * std::size_t(side) +
                    std::size_t(col - cell->col + reach)];
    };
    std::vector<CellIndex> queue{*cell};
    seenAt(cell->col, cell->row) = 1;
    std::optional<CellIndex> best;
    double bestOffset = 0.0;
    for (std::size_t q = 0; q < queue.size(); ++q) {
        const CellIndex c = queue[q];
        for (int dr = -1; dr <= 1; ++dr)
            for (int dc = -1; dc <= 1; ++dc) {
                const int col = c.col + dc, row = c.row + dr;
                if ((dc == 0 && dr == 0) || !mask.contains(col, row) || std::abs(col - cell->col) > reach ||
                    std::abs(row - cell->row) > reach || seenAt(col, row))
                    continue;
                seenAt(col, row) = 1;
                const TraversabilityMask::Cell v = mask.at(col, row);
                const double d = offset(col, row);
                if (v == TraversabilityMask::Blocked || d > limit)
                    continue;
                if (v == TraversabilityMask::Free && (!best || d < bestOffset)) {
                    best = CellIndex{col, row};
                    bestOffset = d;
                }
                queue.push_back({col, row});
            }
    }
    if (best)
        return {best, bestOffset, SnapFailure::None};
    return {std::nullopt, 0.0,
            mask.at(cell->col, cell->row) == TraversabilityMask::Blocked ? SnapFailure::Blocked
                                                                         : SnapFailure::TooClose};
}

// Up to this many missing paths from one node, one jump point search each (a fraction of a millisecond
// on a building-sized map); beyond, one Dijkstra to all of them (which settles the whole map).
constexpr int kJumpPointSearchLimit = 64;

QString pairKey(const QString& a, const QString& b) {
    return a < b ? a + QChar(0x1f) + b : b + QChar(0x1f) + a;
}

ObjectKind objectKindOf(TopologyNode::Kind kind) {
    return kind == TopologyNode::Kind::Poi ? ObjectKind::Poi : ObjectKind::SwitchingNode;
}

struct UnionFind {
    std::vector<int> parent;
    explicit UnionFind(std::size_t n)
        : parent(n) {
        std::iota(parent.begin(), parent.end(), 0);
    }
    int find(int x) {
        while (parent[std::size_t(x)] != x)
            x = parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
        return x;
    }
    void unite(int a, int b) {
        a = find(a), b = find(b);
        if (a != b)
            parent[std::size_t(std::max(a, b))] = std::min(a, b);
    }
    /// The groups, largest first (ties: the one with the lowest member first), members ascending.
    std::vector<std::vector<int>> groups(const std::vector<int>& members) {
        QHash<int, std::size_t> slot;
        std::vector<std::vector<int>> out;
        for (const int m : members) {
            const int root = find(m);
            if (!slot.contains(root)) {
                slot.insert(root, out.size());
                out.emplace_back();
            }
            out[slot.value(root)].push_back(m);
        }
        std::stable_sort(out.begin(), out.end(),
                         [](const auto& x, const auto& y) { return x.size() > y.size(); });
        return out;
    }
};

QString listNames(const std::vector<QString>& names) {
    constexpr std::size_t kShown = 5;
    QStringList shown;
    for (std::size_t i = 0; i < names.size() && i < kShown; ++i)
        shown << names[i];
    QString text = shown.join(QStringLiteral(", "));
    if (names.size() > kShown)
        text += QStringLiteral(" and %1 more").arg(names.size() - kShown);
    return text;
}

} // namespace

struct TopologyBuilder::MapCache {
    struct Node {
        QString id;
        TopologyNode::Kind kind = TopologyNode::Kind::Poi;
        Point2D position;
        Snap snap;
    };
    struct Path {
        Point2D first, second; ///< positions of the pair's nodes (smaller id first) when it was searched
        std::optional<double> lengthM;
        std::shared_ptr<const std::vector<Point2D>> points; ///< first -> second
    };
    struct Edge {
        int a, b; ///< local indices; a has the smaller id (the path runs a -> b)
        double lengthM;
        std::shared_ptr<const std::vector<Point2D>> points;
    };

    bool examined = false;
    std::shared_ptr<const OccupancyGrid> grid;
    std::unique_ptr<TraversabilityMask> mask;
    std::vector<Node> nodes; ///< POIs, then switching nodes, each in project order
    QHash<QString, Path> paths;
    std::vector<Edge> edges;
    std::vector<std::vector<int>> components; ///< of the nodes a robot can stand on, the largest first
};

TopologyBuilder::TopologyBuilder(TraversalRules rules, LocalPaths localPaths)
    : m_rules(rules)
    , m_localPaths(localPaths) {}

TopologyBuilder::~TopologyBuilder() = default;

void TopologyBuilder::setRules(const TraversalRules& rules) {
    if (rules == m_rules)
        return;
    m_rules = rules;
    m_cache.clear();
}

QStringList TopologyBuilder::cachedMapsOf(const QString& objectId) const {
    QStringList out;
    for (auto it = m_cache.begin(); it != m_cache.end(); ++it)
        if (std::any_of(it.value()->nodes.begin(), it.value()->nodes.end(),
                        [&](const MapCache::Node& n) { return n.id == objectId; }))
            out << it.key();
    return out;
}

void TopologyBuilder::examineMap(const Project& project, const LocalMap& map, MapCache& cache) {
    if (!cache.examined || cache.grid != map.grid) {
        cache.grid = map.grid;
        cache.mask.reset();
        if (map.grid) {
            cache.mask = std::make_unique<TraversabilityMask>(*map.grid, m_rules);
            ++m_stats.masksComputed;
        }
        cache.nodes.clear();
        cache.paths.clear();
    }
    cache.examined = true;

    std::vector<MapCache::Node> nodes;
    for (const Poi* poi : project.poisOnMap(map.id))
        nodes.push_back({poi->id, TopologyNode::Kind::Poi, {poi->pose.x, poi->pose.y}, {}});
    for (const SwitchingNode* s : project.switchingNodesOnMap(map.id)) {
        const Pose2D p = s->placements.value(map.id);
        nodes.push_back({s->id, TopologyNode::Kind::SwitchingNode, {p.x, p.y}, {}});
    }
    QHash<QString, const MapCache::Node*> previous;
    for (const MapCache::Node& n : cache.nodes)
        previous.insert(n.id, &n);
    for (MapCache::Node& n : nodes) {
        const MapCache::Node* old = previous.value(n.id);
        if (old && old->position == n.position)
            n.snap = old->snap;
        else if (!cache.mask)
            n.snap.failure = SnapFailure::NoGrid;
        else
            n.snap = snapToGrid(*cache.grid, *cache.mask, m_rules, n.position);
    }

    cache.nodes = std::move(nodes);
    if (m_localPaths == LocalPaths::Searched)
        groupByPaths(cache);
    else
        groupByRegions(cache);
}

void TopologyBuilder::groupByPaths(MapCache& cache) {
    const std::vector<MapCache::Node>& nodes = cache.nodes;
    // Keep the paths whose two ends have not moved; search the others.
    QHash<QString, MapCache::Path> kept;
    std::vector<std::vector<int>> needed(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i)
        for (std::size_t j = i + 1; j < nodes.size(); ++j) {
            const QString key = pairKey(nodes[i].id, nodes[j].id);
            const bool iFirst = nodes[i].id < nodes[j].id;
            const Point2D& first = iFirst ? nodes[i].position : nodes[j].position;
            const Point2D& second = iFirst ? nodes[j].position : nodes[i].position;
            const auto it = cache.paths.constFind(key);
            if (it != cache.paths.constEnd() && it->first == first && it->second == second) {
                kept.insert(key, *it);
                ++m_stats.pathsReused;
            } else {
                needed[i].push_back(int(j));
                needed[j].push_back(int(i));
            }
        }
    cache.paths = std::move(kept);
    computePaths(cache, needed);

    cache.edges.clear();
    UnionFind groups(cache.nodes.size());
    std::vector<int> standing;
    for (std::size_t i = 0; i < cache.nodes.size(); ++i) {
        if (cache.nodes[i].snap.cell)
            standing.push_back(int(i));
        for (std::size_t j = i + 1; j < cache.nodes.size(); ++j) {
            const MapCache::Path& p = cache.paths[pairKey(cache.nodes[i].id, cache.nodes[j].id)];
            if (!p.lengthM)
                continue;
            const bool iFirst = cache.nodes[i].id < cache.nodes[j].id;
            cache.edges.push_back({iFirst ? int(i) : int(j), iFirst ? int(j) : int(i), *p.lengthM, p.points});
            groups.unite(int(i), int(j));
        }
    }
    cache.components = groups.groups(standing);
}

void TopologyBuilder::groupByRegions(MapCache& cache) {
    cache.paths.clear();
    cache.edges.clear();
    UnionFind groups(cache.nodes.size());
    std::vector<int> standing;
    if (cache.mask) {
        FreeRegions regions(*cache.mask);
        QHash<int, int> firstInRegion;
        for (std::size_t i = 0; i < cache.nodes.size(); ++i) {
            const auto& cell = cache.nodes[i].snap.cell;
            if (!cell)
                continue;
            standing.push_back(int(i));
            const int region = regions.regionOf(*cell);
            const auto first = firstInRegion.constFind(region);
            if (first == firstInRegion.constEnd())
                firstInRegion.insert(region, int(i));
            else
                groups.unite(*first, int(i));
        }
    }
    cache.components = groups.groups(standing);
}

void TopologyBuilder::computePaths(MapCache& cache, const std::vector<std::vector<int>>& neededLists) {
    const std::size_t n = cache.nodes.size();
    std::vector<std::vector<char>> needed(n, std::vector<char>(n, 0));
    std::vector<int> count(n, 0);
    for (std::size_t i = 0; i < n; ++i)
        for (const int j : neededLists[i]) {
            needed[i][std::size_t(j)] = 1;
            ++count[i];
        }
    const double resolution = cache.grid ? cache.grid->resolution() : 0.0;

    for (;;) {
        // The node with the most missing paths first: a moved node's paths are all searched from it.
        const std::size_t source = std::size_t(std::max_element(count.begin(), count.end()) - count.begin());
        if (n == 0 || count[source] == 0)
            break;
        std::vector<std::size_t> partners;
        for (std::size_t j = 0; j < n; ++j)
            if (needed[source][j])
                partners.push_back(j);

        const MapCache::Node& from = cache.nodes[source];
        std::vector<std::optional<GridPath>> found(partners.size());
        if (from.snap.cell && cache.mask) {
            std::vector<CellIndex> targets;
            std::vector<std::size_t> slot;
            for (std::size_t k = 0; k < partners.size(); ++k)
                if (const auto& cell = cache.nodes[partners[k]].snap.cell) {
                    targets.push_back(*cell);
                    slot.push_back(k);
                }
            if (targets.size() <= std::size_t(kJumpPointSearchLimit)) {
                for (std::size_t k = 0; k < targets.size(); ++k) {
                    found[slot[k]] = m_planner.findPath(*cache.mask, *from.snap.cell, targets[k]);
                    ++m_stats.searches;
                    m_stats.cellsExpanded += m_planner.lastExpansions();
                }
            } else {
                auto results = m_planner.findPaths(*cache.mask, *from.snap.cell, targets);
                for (std::size_t k = 0; k < results.size(); ++k)
                    found[slot[k]] = std::move(results[k]);
                ++m_stats.searches;
                m_stats.cellsExpanded += m_planner.lastExpansions();
            }
        }

        for (std::size_t k = 0; k < partners.size(); ++k) {
            const std::size_t j = partners[k];
            const MapCache::Node& to = cache.nodes[j];
            MapCache::Path path;
            const bool sourceFirst = from.id < to.id;
            path.first = sourceFirst ? from.position : to.position;
            path.second = sourceFirst ? to.position : from.position;
            if (found[k]) {
                auto points = std::make_shared<std::vector<Point2D>>();
                points->push_back(from.position);
                for (const CellIndex& c : found[k]->corners) {
                    const Point2D p = cache.grid->cellCenter(c.col, c.row);
                    if (p != points->back())
                        points->push_back(p);
                }
                if (to.position != points->back())
                    points->push_back(to.position);
                if (!sourceFirst)
                    std::reverse(points->begin(), points->end());
                // Summed in an order that does not depend on which end the search started from, so a
                // path searched from either end has the very same length.
                path.lengthM = (from.snap.offsetM + to.snap.offsetM) + found[k]->lengthCells() * resolution;
                path.points = std::move(points);
            }
            cache.paths.insert(pairKey(from.id, to.id), std::move(path));
            ++m_stats.pathsComputed;
            needed[source][j] = needed[j][source] = 0;
            --count[j];
        }
        count[source] = 0;
    }
}

Topology TopologyBuilder::build(const Project& project, const QSet<QString>* changedMaps) {
    m_stats = {};
    Topology t;
    QHash<QString, const Poi*> pois;
    for (const Poi& p : project.pois)
        pois.insert(p.id, &p);
    QHash<QString, const SwitchingNode*> switchingNodes;
    for (const SwitchingNode& s : project.switchingNodes)
        switchingNodes.insert(s.id, &s);
    const auto nameOf = [&](const MapCache::Node& n) {
        if (n.kind == TopologyNode::Kind::Poi) {
            const Poi* p = pois.value(n.id);
            return p ? p->name : n.id;
        }
        const SwitchingNode* s = switchingNodes.value(n.id);
        return !s ? n.id : s->name.isEmpty() ? QStringLiteral("tag %1").arg(s->tagId) : s->name;
    };

    QSet<QString> present;
    QHash<QString, std::vector<int>> nodesOfObject;
    for (const LocalMap& map : project.maps) {
        present.insert(map.id);
        auto& slot = m_cache[map.id];
        if (!slot)
            slot = std::make_shared<MapCache>();
        MapCache& cache = *slot;
        if (!changedMaps || changedMaps->contains(map.id) || !cache.examined)
            examineMap(project, map, cache);

        const int mapIndex = int(t.maps.size());
        TopologyMap tm{map.id, map.name, map.floorId, map.scheduleId, map.grid != nullptr, {}};
        const int offset = int(t.nodes.size());
        for (const MapCache::Node& n : cache.nodes) {
            TopologyNode node{n.kind, n.id, nameOf(n), mapIndex, n.position, std::nullopt};
            if (map.floorPlacement)
                node.floorPosition = transformPoint(*map.floorPlacement, n.position);
            tm.nodes.push_back(int(t.nodes.size()));
            nodesOfObject[n.id].push_back(int(t.nodes.size()));
            t.nodes.push_back(std::move(node));
        }
        for (const MapCache::Edge& e : cache.edges) {
            TopologyEdge edge;
            edge.kind = TopologyEdge::Kind::Local;
            edge.a = offset + e.a;
            edge.b = offset + e.b;
            edge.map = mapIndex;
            edge.lengthM = e.lengthM;
            edge.path = e.points;
            t.edges.push_back(std::move(edge));
        }
        t.maps.push_back(std::move(tm));

        // Problems are worded now, from the cached structure, so that they carry the current names.
        constexpr auto Warning = Problem::Severity::Warning;
        const QString mapName = QStringLiteral("“%1”").arg(map.name.isEmpty() ? map.id : map.name);
        if (!map.grid) {
            if (!cache.nodes.empty())
                t.problems.push_back(
                    {Warning, ObjectKind::Map, map.id,
                     QStringLiteral("has no grid loaded, so its %1 node(s) have no paths on it")
                         .arg(cache.nodes.size())});
            continue;
        }
        const QString radius = QStringLiteral("%1 m").arg(m_rules.robotRadiusM, 0, 'f', 2);
        const QString limit =
            QStringLiteral("%1 m").arg(snapLimitM(m_rules, map.grid->resolution()), 0, 'f', 2);
        for (const MapCache::Node& n : cache.nodes) {
            QString why;
            switch (n.snap.failure) {
            case SnapFailure::None:
            case SnapFailure::NoGrid:
                continue;
            case SnapFailure::Outside:
                why = QStringLiteral("lies outside map %1, so it has no paths on it").arg(mapName);
                break;
            case SnapFailure::Blocked:
                why = QStringLiteral(
                          "is on an obstacle or unknown cell of map %1, and no cell where a robot of "
                          "radius %2 fits is within %3")
                          .arg(mapName, radius, limit);
                break;
            case SnapFailure::TooClose:
                why = QStringLiteral(
                          "is closer to an obstacle on map %1 than the robot radius (%2), and no cell "
                          "where the robot fits is within %3")
                          .arg(mapName, radius, limit);
                break;
            }
            t.problems.push_back({Warning, objectKindOf(n.kind), n.id, why});
        }
        // The largest group is named in every other group's problem: worded once.
        std::vector<QString> main;
        if (cache.components.size() > 1)
            for (const int m : cache.components[0])
                main.push_back(describeNode(t.nodes[std::size_t(offset + m)]));
        for (std::size_t c = 1; c < cache.components.size(); ++c) {
            const std::vector<int>& group = cache.components[c];
            std::vector<QString> others;
            for (std::size_t k = 1; k < group.size(); ++k)
                others.push_back(describeNode(t.nodes[std::size_t(offset + group[k])]));
            const MapCache::Node& first = cache.nodes[std::size_t(group[0])];
            t.problems.push_back(
                {Warning, objectKindOf(first.kind), first.id,
                 QStringLiteral("%1 no grid path on map %2 to %3 (robot radius %4)")
                     .arg(others.empty() ? QStringLiteral("has")
                                         : QStringLiteral("and %1 have").arg(listNames(others)),
                          mapName, listNames(main), radius)});
        }
    }
    for (auto it = m_cache.begin(); it != m_cache.end();)
        it = present.contains(it.key()) ? std::next(it) : m_cache.erase(it);

    // Symbolic links: every pair of placements of one switching node.
    for (const SwitchingNode& s : project.switchingNodes) {
        const std::vector<int>& placed = nodesOfObject.value(s.id);
        for (std::size_t i = 0; i < placed.size(); ++i)
            for (std::size_t j = i + 1; j < placed.size(); ++j) {
                TopologyEdge link;
                link.kind = TopologyEdge::Kind::Link;
                link.a = placed[i];
                link.b = placed[j];
                t.edges.push_back(std::move(link));
            }
    }
    // Connectors: any two of their switching nodes, from any placement to any placement.
    for (const Connector& c : project.connectors) {
        const int connector = int(t.connectors.size());
        t.connectors.push_back({c.id, c.name, c.scheduleId, c.travelTimeS});
        for (qsizetype i = 0; i < c.nodeIds.size(); ++i)
            for (qsizetype j = i + 1; j < c.nodeIds.size(); ++j)
                for (const int a : nodesOfObject.value(c.nodeIds[i]))
                    for (const int b : nodesOfObject.value(c.nodeIds[j])) {
                        TopologyEdge edge;
                        edge.kind = TopologyEdge::Kind::Connector;
                        edge.a = a;
                        edge.b = b;
                        edge.connector = connector;
                        t.edges.push_back(std::move(edge));
                    }
    }

    // Maps that no switching node or connector joins to the rest.
    UnionFind mapGroups(t.maps.size());
    std::vector<int> mapsWithNodes;
    for (int m = 0; m < int(t.maps.size()); ++m)
        if (!t.maps[std::size_t(m)].nodes.empty())
            mapsWithNodes.push_back(m);
    for (const TopologyEdge& e : t.edges)
        if (e.kind != TopologyEdge::Kind::Local)
            mapGroups.unite(t.nodes[std::size_t(e.a)].map, t.nodes[std::size_t(e.b)].map);
    const auto groups = mapGroups.groups(mapsWithNodes);
    for (std::size_t g = 1; g < groups.size(); ++g) {
        std::vector<QString> others;
        for (std::size_t k = 1; k < groups[g].size(); ++k)
            others.push_back(QStringLiteral("“%1”").arg(t.maps[std::size_t(groups[g][k])].id));
        t.problems.push_back(
            {Problem::Severity::Warning, ObjectKind::Map, t.maps[std::size_t(groups[g][0])].id,
             others.empty() ? QStringLiteral("is not connected to the rest of the topology: no switching "
                                             "node on it is placed on another map or served by a connector")
                            : QStringLiteral("and map(s) %1 are not connected to the rest of the topology: "
                                             "no switching node or connector joins them to it")
                                  .arg(listNames(others))});
    }
    t.reindex();
    return t;
}

} // namespace waymark
