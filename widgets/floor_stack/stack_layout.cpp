#include "stack_layout.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace waymark {

namespace {

constexpr double kGapM = 4.0; // between maps laid out side by side

glm::dmat4 poseMatrix(const Pose2D& p) {
    glm::dmat4 m = glm::translate(glm::dmat4(1.0), glm::dvec3(p.x, p.y, 0.0));
    return glm::rotate(m, p.theta, glm::dvec3(0.0, 0.0, 1.0));
}

struct Box {
    glm::dvec2 min{std::numeric_limits<double>::infinity()};
    glm::dvec2 max{-std::numeric_limits<double>::infinity()};
    void add(glm::dvec2 p) {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
    void add(const Box& b) {
        if (b.valid()) {
            add(b.min);
            add(b.max);
        }
    }
    bool valid() const { return min.x <= max.x; }
    glm::dvec2 size() const { return max - min; }
    glm::dvec2 center() const { return (min + max) / 2.0; }
};

Box boxOf(const OccupancyGrid& grid, const glm::dmat4& mapToFrame) {
    Box b;
    for (const glm::dvec2& c : StackLayout::gridCornersInMap(grid)) {
        const glm::dvec4 w = mapToFrame * glm::dvec4(c, 0.0, 1.0);
        b.add(glm::dvec2(w));
    }
    return b;
}

/// The first placement of a switching node on a map of `floorId`, in that map's frame.
std::optional<std::pair<QString, Pose2D>> nodeOnFloor(const Project& p, const QString& nodeId,
                                                      const QString& floorId) {
    const SwitchingNode* node = p.find<SwitchingNode>(nodeId);
    if (!node)
        return std::nullopt;
    for (auto it = node->placements.begin(); it != node->placements.end(); ++it) {
        const LocalMap* m = p.find<LocalMap>(it.key());
        if (m && m->floorId == floorId && m->grid)
            return std::make_pair(it.key(), it.value());
    }
    return std::nullopt;
}

} // namespace

std::vector<glm::dvec2> StackLayout::gridCornersInMap(const OccupancyGrid& grid) {
    const glm::dmat4 origin = poseMatrix(grid.origin());
    const double w = grid.width() * grid.resolution();
    const double h = grid.height() * grid.resolution();
    std::vector<glm::dvec2> out;
    for (const glm::dvec2 c : {glm::dvec2(0, 0), glm::dvec2(w, 0), glm::dvec2(w, h), glm::dvec2(0, h)})
        out.emplace_back(origin * glm::dvec4(c, 0.0, 1.0));
    return out;
}

StackLayout StackLayout::compute(const Project& project, double exaggeration) {
    StackLayout layout;
    std::vector<const Floor*> floors = project.floorsByOrder();
    std::vector<glm::dvec2> offsets;
    std::vector<Box> floorBoxes;
    for (const Floor* floor : floors) {
        // 1. Maps with a placement, in the floor's frame.
        Box placed;
        std::vector<const LocalMap*> loose;
        std::map<QString, glm::dmat4> inFloor;
        for (const LocalMap* m : project.mapsOnFloor(floor->id)) {
            if (!m->grid || m->grid->isEmpty())
                continue;
            if (m->floorPlacement) {
                inFloor[m->id] = poseMatrix(*m->floorPlacement);
                placed.add(boxOf(*m->grid, inFloor[m->id]));
            } else {
                loose.push_back(m);
            }
        }
        // 2. The others side by side, in rows roughly as wide as the floor is deep, right of the placed.
        double area = 0.0;
        for (const LocalMap* m : loose) {
            const glm::dvec2 s = boxOf(*m->grid, glm::dmat4(1.0)).size();
            area += (s.x + kGapM) * (s.y + kGapM);
        }
        const double rowWidth = std::max(std::sqrt(area) * 1.3, placed.valid() ? placed.size().y : 0.0);
        const glm::dvec2 start =
            placed.valid() ? glm::dvec2(placed.max.x + kGapM, placed.min.y) : glm::dvec2(0.0);
        glm::dvec2 cursor = start;
        double rowHeight = 0.0;
        for (const LocalMap* m : loose) {
            const Box own = boxOf(*m->grid, glm::dmat4(1.0));
            const glm::dvec2 s = own.size();
            if (cursor.x > start.x && cursor.x + s.x - start.x > rowWidth) {
                cursor = glm::dvec2(start.x, cursor.y + rowHeight + kGapM);
                rowHeight = 0.0;
            }
            inFloor[m->id] = glm::translate(glm::dmat4(1.0), glm::dvec3(cursor - own.min, 0.0));
            cursor.x += s.x + kGapM;
            rowHeight = std::max(rowHeight, s.y);
        }
        Box box = placed;
        for (const LocalMap* m : loose)
            box.add(boxOf(*m->grid, inFloor[m->id]));

        // 3. Shift the floor so its connectors line up with the floors below.
        glm::dvec2 offset(0.0);
        int links = 0;
        for (const Connector& c : project.connectors) {
            std::optional<glm::dvec2> here;
            std::optional<glm::dvec2> below;
            for (const QString& nodeId : c.nodeIds) {
                if (const auto p = nodeOnFloor(project, nodeId, floor->id);
                    p && !here && inFloor.count(p->first)) {
                    here = glm::dvec2(inFloor[p->first] * glm::dvec4(p->second.x, p->second.y, 0.0, 1.0));
                    continue;
                }
                for (const StackFloorLevel& lower : layout.m_floors)
                    if (const auto p = nodeOnFloor(project, nodeId, lower.floorId); p && !below)
                        if (const StackMapPlacement* mp = layout.map(p->first))
                            below =
                                glm::dvec2(mp->mapToWorld * glm::dvec4(p->second.x, p->second.y, 0.0, 1.0));
            }
            if (here && below) {
                offset += *below - *here;
                ++links;
            }
        }
        if (links > 0)
            offset /= double(links);
        else if (!floorBoxes.empty() && box.valid())
            offset = floorBoxes.front().center() - box.center();
        else if (box.valid())
            offset = -box.center(); // the lowest floor is centred on the world's origin

        StackFloorLevel level;
        level.floorId = floor->id;
        level.name = floor->name;
        level.elevationM = floor->elevationM;
        level.z = floor->elevationM * exaggeration;
        const glm::dmat4 toWorld = glm::translate(glm::dmat4(1.0), glm::dvec3(offset, level.z));
        Box worldBox;
        for (const auto& [mapId, m] : inFloor) {
            StackMapPlacement placement;
            placement.mapId = mapId;
            placement.floorId = floor->id;
            placement.mapToWorld = toWorld * m;
            placement.fromFloorPlacement = project.find<LocalMap>(mapId)->floorPlacement.has_value();
            layout.m_maps[mapId] = placement;
        }
        if (box.valid()) {
            level.min = box.min + offset;
            level.max = box.max + offset;
            worldBox.add(level.min);
            worldBox.add(level.max);
        }
        floorBoxes.push_back(worldBox.valid() ? worldBox : box);
        layout.m_floors.push_back(level);
    }

    bool any = false;
    for (const StackFloorLevel& f : layout.m_floors) {
        if (!(f.min.x < f.max.x))
            continue;
        const glm::dvec3 lo(f.min, f.z);
        const glm::dvec3 hi(f.max, f.z);
        layout.m_min = any ? glm::min(layout.m_min, lo) : lo;
        layout.m_max = any ? glm::max(layout.m_max, hi) : hi;
        any = true;
    }
    return layout;
}

const StackMapPlacement* StackLayout::map(const QString& mapId) const {
    const auto it = m_maps.find(mapId);
    return it == m_maps.end() ? nullptr : &it->second;
}

const StackFloorLevel* StackLayout::floor(const QString& floorId) const {
    for (const StackFloorLevel& f : m_floors)
        if (f.floorId == floorId)
            return &f;
    return nullptr;
}

std::optional<glm::dvec3> StackLayout::toWorld(const QString& mapId, const Point2D& p, double lift) const {
    const StackMapPlacement* m = map(mapId);
    if (!m)
        return std::nullopt;
    return glm::dvec3(m->mapToWorld * glm::dvec4(p.x, p.y, 0.0, 1.0)) + glm::dvec3(0.0, 0.0, lift);
}

glm::dvec2 StackLayout::headingToWorld(const QString& mapId, double theta) const {
    const StackMapPlacement* m = map(mapId);
    const glm::dvec4 d(std::cos(theta), std::sin(theta), 0.0, 0.0);
    return m ? glm::dvec2(m->mapToWorld * d) : glm::dvec2(d);
}

double StackLayout::autoExaggeration(const Project& project) {
    const StackLayout flat = compute(project, 1.0);
    double lo = 0.0, hi = 0.0;
    bool any = false;
    for (const StackFloorLevel& f : flat.m_floors) {
        lo = any ? std::min(lo, f.elevationM) : f.elevationM;
        hi = any ? std::max(hi, f.elevationM) : f.elevationM;
        any = true;
    }
    if (hi - lo < 0.5)
        return 1.0;
    return std::clamp(0.35 * flat.extent() / (hi - lo), 1.0, 50.0);
}

double StackLayout::extent() const {
    return std::max({m_max.x - m_min.x, m_max.y - m_min.y, 1.0});
}

} // namespace waymark
