#pragma once

#include "model/geometry.h"
#include "model/project.h"

#include <QString>

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <map>
#include <optional>
#include <vector>

namespace waymark {

/// Where one local map sits in the 3D stack.
struct StackMapPlacement {
    QString mapId;
    QString floorId;
    glm::dmat4 mapToWorld{1.0};      ///< map-frame metres (x, y, 0) -> world (z up, metres)
    bool fromFloorPlacement = false; ///< placed by LocalMap::floorPlacement, else laid out side by side
};

struct StackFloorLevel {
    QString floorId;
    QString name;
    double elevationM = 0; ///< true elevation
    double z = 0;          ///< elevation times the exaggeration
    glm::dvec2 min{0.0};   ///< world xy bounds of its maps
    glm::dvec2 max{0.0};
};

/// The geometry of the floor stack, computed from a project (pure math, no VTK): each map's transform
/// into the world, each floor's height. Floors sit at elevation × exaggeration. A map with a floor
/// placement is put there; maps without one are laid out side by side, in rows, next to the placed ones.
/// Each floor is then shifted in xy so that the switching nodes its connectors share with the floors
/// below line up (elevators are vertical); a floor with no such link is centred on the lowest one.
/// Maps with no floor or no grid are left out.
class StackLayout {
public:
    static StackLayout compute(const Project& project, double exaggeration = 1.0);

    const std::vector<StackFloorLevel>& floors() const { return m_floors; }
    const StackMapPlacement* map(const QString& mapId) const;
    const std::map<QString, StackMapPlacement>& maps() const { return m_maps; }
    const StackFloorLevel* floor(const QString& floorId) const;

    /// A map-frame point in the world, nullopt when the map is not in the stack.
    std::optional<glm::dvec3> toWorld(const QString& mapId, const Point2D& p, double lift = 0.0) const;
    /// A map-frame heading as a world xy direction.
    glm::dvec2 headingToWorld(const QString& mapId, double theta) const;

    glm::dvec3 boundsMin() const { return m_min; }
    glm::dvec3 boundsMax() const { return m_max; }
    /// The largest horizontal side of the stack, metres (sizes glyphs and the camera).
    double extent() const;

    /// The world corners of a map's grid (lower-left, lower-right, upper-right, upper-left).
    static std::vector<glm::dvec2> gridCornersInMap(const OccupancyGrid& grid);

    /// The vertical scale at which the stack is about a third as tall as it is wide (at least 1, true
    /// scale): buildings are far wider than tall, and at true scale floors of a side-by-side layout
    /// blur into one another.
    static double autoExaggeration(const Project& project);

private:
    std::vector<StackFloorLevel> m_floors;
    std::map<QString, StackMapPlacement> m_maps;
    glm::dvec3 m_min{0.0};
    glm::dvec3 m_max{0.0};
};

} // namespace waymark
