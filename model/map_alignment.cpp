#include "map_alignment.h"

#include "document.h"

#include <Eigen/Dense>

#include <QHash>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace waymark {

namespace {

constexpr double kSideBySideGapM = 2.0;

// One switching node placed on two maps of a floor: T_{m1<-m2} = P1 ∘ P2⁻¹.
struct Observation {
    int m1, m2;
    Pose2D p1, p2; ///< the tag's pose in each map
};

struct Box {
    double x0 = std::numeric_limits<double>::infinity(), y0 = x0, x1 = -x0, y1 = -x0;
    void add(const Point2D& p) {
        x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
    }
    bool empty() const { return x0 > x1; }
};

// What a map covers in its own frame: the grid's corners, or its annotations when no grid is loaded.
std::vector<Point2D> outline(const Project& project, const LocalMap& map) {
    std::vector<Point2D> points;
    if (map.grid && !map.grid->isEmpty()) {
        const OccupancyGrid& g = *map.grid;
        const double w = g.width() * g.resolution(), h = g.height() * g.resolution();
        for (const Point2D c : {Point2D{0, 0}, Point2D{w, 0}, Point2D{0, h}, Point2D{w, h}})
            points.push_back(transformPoint(g.origin(), c));
        return points;
    }
    for (const Poi* p : project.poisOnMap(map.id))
        points.push_back({p->pose.x, p->pose.y});
    for (const SwitchingNode* s : project.switchingNodesOnMap(map.id))
        points.push_back({s->placements.value(map.id).x, s->placements.value(map.id).y});
    if (points.empty())
        points.push_back({0, 0});
    return points;
}

int find(std::vector<int>& parent, int x) {
    while (parent[std::size_t(x)] != x)
        x = parent[std::size_t(x)] = parent[std::size_t(parent[std::size_t(x)])];
    return x;
}

// Solves a component with `members[0]` fixed at the identity; fills poses[m] for its members.
void solveComponent(const std::vector<int>& members, const std::vector<Observation>& observations,
                    std::vector<Pose2D>& poses) {
    const std::size_t k = members.size();
    if (k == 1) {
        poses[std::size_t(members[0])] = {};
        return;
    }
    QHash<int, int> column; // map -> unknown index; the anchor has none
    for (std::size_t i = 1; i < k; ++i)
        column.insert(members[i], int(i - 1));
    std::vector<const Observation*> used; // both ends of an observation are in the same component
    for (const Observation& o : observations)
        if (std::find(members.begin(), members.end(), o.m1) != members.end())
            used.push_back(&o);

    // Initial headings along a spanning tree, so each observed angle can be unwrapped next to them.
    QHash<int, double> theta{{members[0], 0.0}};
    for (bool grew = true; grew;) {
        grew = false;
        for (const Observation* o : used) {
            const double phi = o->p1.theta - o->p2.theta;
            if (theta.contains(o->m1) && !theta.contains(o->m2)) {
                theta.insert(o->m2, theta.value(o->m1) + phi);
                grew = true;
            } else if (theta.contains(o->m2) && !theta.contains(o->m1)) {
                theta.insert(o->m1, theta.value(o->m2) - phi);
                grew = true;
            }
        }
    }

    const Eigen::Index rows = Eigen::Index(used.size()), cols = Eigen::Index(k - 1);
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(rows, cols);
    for (Eigen::Index r = 0; r < rows; ++r) {
        const Observation& o = *used[std::size_t(r)];
        if (column.contains(o.m2))
            a(r, column.value(o.m2)) += 1.0;
        if (column.contains(o.m1))
            a(r, column.value(o.m1)) -= 1.0;
    }
    const auto qr = a.colPivHouseholderQr();

    // Rotations: theta_m2 - theta_m1 = phi (mod 2 pi).
    Eigen::VectorXd b(rows);
    for (Eigen::Index r = 0; r < rows; ++r) {
        const Observation& o = *used[std::size_t(r)];
        const double guess = theta.value(o.m2) - theta.value(o.m1);
        b(r) = guess + normalizeAngle(o.p1.theta - o.p2.theta - guess);
    }
    const Eigen::VectorXd angles = qr.solve(b);
    const auto angleOf = [&](int m) { return column.contains(m) ? angles(column.value(m)) : 0.0; };

    // Translations: t_m2 - t_m1 = R_m1 p1 - R_m2 p2, x and y separately.
    Eigen::VectorXd bx(rows), by(rows);
    for (Eigen::Index r = 0; r < rows; ++r) {
        const Observation& o = *used[std::size_t(r)];
        const Point2D q1 = transformPoint({0, 0, angleOf(o.m1)}, {o.p1.x, o.p1.y});
        const Point2D q2 = transformPoint({0, 0, angleOf(o.m2)}, {o.p2.x, o.p2.y});
        bx(r) = q1.x - q2.x;
        by(r) = q1.y - q2.y;
    }
    const Eigen::VectorXd tx = qr.solve(bx), ty = qr.solve(by);
    for (const int m : members) {
        const bool free = column.contains(m);
        poses[std::size_t(m)] = {free ? tx(column.value(m)) : 0.0, free ? ty(column.value(m)) : 0.0,
                                 normalizeAngle(angleOf(m))};
    }
}

} // namespace

std::optional<Pose2D> relativeTransform(const Project& project, const QString& mapA, const QString& mapB) {
    // Rotation: circular mean of the heading differences; translation: mean of p_a - R p_b.
    double sinSum = 0.0, cosSum = 0.0;
    std::vector<std::pair<Pose2D, Pose2D>> pairs;
    for (const SwitchingNode& s : project.switchingNodes)
        if (s.placements.contains(mapA) && s.placements.contains(mapB) && mapA != mapB) {
            pairs.emplace_back(s.placements.value(mapA), s.placements.value(mapB));
            const double phi = pairs.back().first.theta - pairs.back().second.theta;
            sinSum += std::sin(phi);
            cosSum += std::cos(phi);
        }
    if (pairs.empty())
        return std::nullopt;
    const double theta = std::atan2(sinSum, cosSum);
    Point2D t{0, 0};
    for (const auto& [pa, pb] : pairs) {
        const Point2D rotated = transformPoint({0, 0, theta}, {pb.x, pb.y});
        t.x += (pa.x - rotated.x) / double(pairs.size());
        t.y += (pa.y - rotated.y) / double(pairs.size());
    }
    return Pose2D{t.x, t.y, theta};
}

AlignmentResult alignMaps(const Project& project) {
    AlignmentResult result;
    for (const LocalMap& m : project.maps)
        if (m.floorId.isEmpty())
            result.problems.push_back({Problem::Severity::Warning, ObjectKind::Map, m.id,
                                       QStringLiteral("is not assigned to a floor, so it was not placed")});

    for (const Floor* floor : project.floorsByOrder()) {
        const std::vector<const LocalMap*> maps = project.mapsOnFloor(floor->id);
        if (maps.empty())
            continue;
        QHash<QString, int> index;
        for (int i = 0; i < int(maps.size()); ++i)
            index.insert(maps[std::size_t(i)]->id, i);

        std::vector<Observation> observations;
        std::vector<int> shared(maps.size(), 0);
        for (const SwitchingNode& s : project.switchingNodes) {
            std::vector<std::pair<int, Pose2D>> onFloor;
            for (auto it = s.placements.begin(); it != s.placements.end(); ++it)
                if (index.contains(it.key()))
                    onFloor.emplace_back(index.value(it.key()), it.value());
            for (std::size_t i = 0; i < onFloor.size(); ++i)
                for (std::size_t j = i + 1; j < onFloor.size(); ++j)
                    observations.push_back(
                        {onFloor[i].first, onFloor[j].first, onFloor[i].second, onFloor[j].second});
            if (onFloor.size() >= 2)
                for (const auto& [m, pose] : onFloor)
                    ++shared[std::size_t(m)];
        }

        std::vector<int> parent(maps.size());
        std::iota(parent.begin(), parent.end(), 0);
        for (const Observation& o : observations)
            parent[std::size_t(find(parent, std::max(o.m1, o.m2)))] = find(parent, std::min(o.m1, o.m2));
        std::vector<std::vector<int>> components;
        QHash<int, std::size_t> slot;
        for (int m = 0; m < int(maps.size()); ++m) {
            const int root = find(parent, m);
            if (!slot.contains(root)) {
                slot.insert(root, components.size());
                components.emplace_back();
            }
            components[slot.value(root)].push_back(m);
        }
        std::stable_sort(components.begin(), components.end(),
                         [](const auto& x, const auto& y) { return x.size() > y.size(); });

        std::vector<Pose2D> local(maps.size());
        for (const auto& c : components)
            solveComponent(c, observations, local);

        // The main group keeps its anchor's placement; the others follow to its right, bottoms aligned.
        FloorAlignment floorResult;
        floorResult.floorId = floor->id;
        std::vector<Pose2D> placed(maps.size());
        double nextX = 0.0, baseY = 0.0;
        for (std::size_t c = 0; c < components.size(); ++c) {
            Pose2D shift;
            if (c == 0) {
                shift = maps[std::size_t(components[0][0])]->floorPlacement.value_or(Pose2D{});
            } else {
                Box box;
                for (const int m : components[c])
                    for (const Point2D& p : outline(project, *maps[std::size_t(m)]))
                        box.add(transformPoint(local[std::size_t(m)], p));
                shift = {nextX - box.x0, baseY - box.y0, 0.0};
            }
            Box placedBox;
            for (const int m : components[c]) {
                placed[std::size_t(m)] = compose(shift, local[std::size_t(m)]);
                for (const Point2D& p : outline(project, *maps[std::size_t(m)]))
                    placedBox.add(transformPoint(placed[std::size_t(m)], p));
            }
            if (c == 0)
                baseY = placedBox.y0;
            nextX = placedBox.x1 + kSideBySideGapM;
        }

        for (std::size_t i = 0; i < maps.size(); ++i) {
            AlignedMap a;
            a.mapId = maps[i]->id;
            a.placement = placed[i];
            a.sharedTags = shared[i];
            a.flagged = find(parent, int(i)) != find(parent, components[0][0]);
            floorResult.maps.push_back(a);
        }
        double sumSquares = 0.0;
        for (const Observation& o : observations) {
            const Pose2D a = compose(placed[std::size_t(o.m1)], o.p1),
                         b = compose(placed[std::size_t(o.m2)], o.p2);
            const double dm = std::hypot(a.x - b.x, a.y - b.y),
                         da = std::abs(normalizeAngle(a.theta - b.theta));
            sumSquares += dm * dm;
            for (const int m : {o.m1, o.m2}) {
                AlignedMap& am = floorResult.maps[std::size_t(m)];
                am.maxResidualM = std::max(am.maxResidualM, dm);
                am.maxResidualRad = std::max(am.maxResidualRad, da);
            }
            floorResult.maxResidualM = std::max(floorResult.maxResidualM, dm);
            floorResult.maxResidualRad = std::max(floorResult.maxResidualRad, da);
        }
        floorResult.observations = int(observations.size());
        floorResult.rmsResidualM =
            observations.empty() ? 0.0 : std::sqrt(sumSquares / double(observations.size()));

        for (const AlignedMap& a : floorResult.maps)
            if (a.flagged)
                result.problems.push_back(
                    {Problem::Severity::Warning, ObjectKind::Map, a.mapId,
                     QStringLiteral(
                         "shares no switching node with the maps of floor “%1” it could be aligned "
                         "with, so it is laid out beside them")
                         .arg(floor->name.isEmpty() ? floor->id : floor->name)});
        result.floors.push_back(std::move(floorResult));
    }
    return result;
}

int applyAlignment(Document& document, const AlignmentResult& result) {
    std::vector<std::pair<QString, Pose2D>> changes;
    for (const FloorAlignment& f : result.floors)
        for (const AlignedMap& a : f.maps)
            if (const LocalMap* m = document.project().find<LocalMap>(a.mapId);
                m && m->floorPlacement != a.placement)
                changes.emplace_back(a.mapId, a.placement);
    if (changes.empty())
        return 0;
    document.undoStack()->beginMacro(QStringLiteral("Align %1 map(s) from shared tags").arg(changes.size()));
    for (const auto& [id, pose] : changes)
        document.setProperty(ObjectKind::Map, id, Property::FloorPlacement, QVariant::fromValue(pose));
    document.undoStack()->endMacro();
    return int(changes.size());
}

} // namespace waymark
