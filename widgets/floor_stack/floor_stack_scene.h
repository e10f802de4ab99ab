#pragma once

#include "stack_layout.h"

#include "model/document_change.h"
#include "model/pressure_map.h"
#include "model/project.h"

#include <QString>

#include <vtkSmartPointer.h>
#include <vtkType.h>

#include <array>
#include <map>
#include <optional>
#include <vector>

class vtkActor;
class vtkBillboardTextActor3D;
class vtkCallbackCommand;
class vtkPolyData;
class vtkPolyDataMapper;
class vtkProp;
class vtkRenderer;
class vtkTexture;
class vtkScalarBarActor;

namespace waymark {

class OccupancyGrid;

/// One leg of a route: the map it runs on and its points in that map's frame. Consecutive legs are
/// joined (vertically when they change floor).
struct StackRouteLeg {
    QString mapId;
    std::vector<Point2D> points;
};

/// A live robot on a map of the stack.
struct StackRobot {
    QString id;
    QString label;
    QString mapId;
    Pose2D pose;        ///< map frame
    bool live = true;   ///< fresh data; grey otherwise
    bool fatal = false; ///< a FATAL error: red
};

enum class CameraPreset { Isometric, Side, Top };

QString toString(CameraPreset preset);
std::optional<CameraPreset> cameraPresetFromString(const QString& text); ///< "iso", "side", "top"

struct FloorStackOptions {
    double exaggeration = 1.0; ///< vertical scale; 1 = true scale
    double mapOpacity = 1.0;   ///< of the map planes, 0..1
    bool unknownTransparent = false;
    bool labels = true;
    int textureLimitPx = 2048;
};

/// The 2.1D floor stack as VTK props in a renderer: each floor's maps as textured planes at the floor's
/// elevation, POIs (pins) and switching nodes (tags) as labelled glyphs, connectors as vertical links,
/// a route drawn through the floors. It follows a Document: `apply` updates only what a change touches
/// (a POI moved: that pin; a floor's elevation: positions only — textures are built once per grid).
/// No Qt Widgets: the floor stack widget and the headless renderer share it.
class FloorStackScene {
public:
    explicit FloorStackScene(vtkRenderer* renderer);
    ~FloorStackScene();
    FloorStackScene(const FloorStackScene&) = delete;
    FloorStackScene& operator=(const FloorStackScene&) = delete;

    /// Shows a project (everything created afresh).
    void reset(const Project& project);
    /// Brings the scene up to date after one change of `project`.
    void apply(const Project& project, const Change& change);
    void setOptions(const Project& project, const FloorStackOptions& options);
    const FloorStackOptions& options() const { return m_options; }
    void setRoute(const Project& project, std::vector<StackRouteLeg> route);
    /// The live robots: one actor for all of them, rebuilt on each call (a few hundred triangles).
    void setRobots(std::vector<StackRobot> robots);
    std::size_t robotCount() const { return m_robots.size(); }
    void setSelectedPoi(const Project& project, const QString& poiId);

    /// While the camera moves, the names of POIs, tags and maps are hidden (floor names stay): dozens of
    /// text billboards cost software OpenGL more than the maps do.
    void setInteracting(bool interacting);

    /// Puts the camera at a preset looking at the whole stack.
    void applyCamera(CameraPreset preset);

    /// The POI a pick hit: its pin (the pins are one actor; `cellId` tells which) or its label.
    QString poiForPick(vtkProp* prop, vtkIdType cellId) const;
    const StackLayout& layout() const { return m_layout; }
    std::optional<glm::dvec3> poiPosition(const QString& poiId) const;

    /// Counters for tests and benchmarks: how much work the updates did.
    struct Stats {
        int texturesBuilt = 0;
        int layouts = 0;
        int poiUpdates = 0;
    };
    const Stats& stats() const { return m_stats; }
    /// The actor of a map's plane (null if the map is not shown), for tests.
    vtkActor* mapActor(const QString& mapId) const;

    /// Puts a pressure or temperature layer (thesis §4.5) over a map's plane, in place of the one it had,
    /// with its colour legend (the last layer set); null removes it. A map leaving the stack hides it.
    void setQuantityLayer(const QString& mapId, const QuantityGrid* grid, MapQuantity quantity);
    /// The actor of a map's layer (null if it has none), for tests.
    vtkActor* quantityLayerActor(const QString& mapId) const;

private:
    struct MapProps {
        vtkSmartPointer<vtkActor> plane;
        vtkSmartPointer<vtkTexture> texture;
        const OccupancyGrid* grid = nullptr;
        vtkSmartPointer<vtkBillboardTextActor3D> label;
    };
    struct Marker {
        vtkSmartPointer<vtkActor> glyph;
        vtkSmartPointer<vtkBillboardTextActor3D> label;
    };
    struct PoiMarker {
        glm::dvec3 at{0.0};
        double size = 1.0;
        bool selected = false;
        vtkSmartPointer<vtkBillboardTextActor3D> label;
    };

    void relayout(const Project& project);
    void syncMaps(const Project& project);
    void syncFloorLabels(const Project& project);
    void syncPoi(const Project& project, const QString& id);
    void syncNode(const Project& project, const QString& id);
    void syncConnector(const Project& project, const QString& id);
    void syncAllMarkers(const Project& project);
    void rebuildRoute();
    /// Puts a map's layer on its plane (when both exist).
    void placeLayer(const QString& mapId);
    void rebuildRobots();
    void removeMarker(Marker& marker);
    /// All pins as one actor (one draw for hundreds of POIs); a cell array says whose each cone is.
    void rebuildPins();
    bool markerLabelsVisible() const { return m_options.labels && !m_interacting; }
    /// Places the labels for the current camera (before every frame): see declutterLabels.
    void declutter();

    vtkRenderer* m_renderer;
    vtkSmartPointer<vtkRenderer>
        m_labelLayer; ///< the names, over everything (the scene's renderer without a window)
    vtkSmartPointer<vtkPolyData> m_pinTemplate;
    vtkSmartPointer<vtkActor> m_pins;
    std::vector<QString> m_pinCells; ///< cell id -> POI id
    bool m_deferPins = false;
    bool m_interacting = false;
    vtkSmartPointer<vtkPolyDataMapper> m_tagMapper;
    FloorStackOptions m_options;
    StackLayout m_layout;
    std::map<QString, MapProps> m_maps;
    std::map<QString, PoiMarker> m_pois;
    std::map<QString, std::vector<Marker>> m_nodes; ///< one per placement
    std::map<QString, vtkSmartPointer<vtkActor>> m_connectors;
    std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> m_floorLabels;
    std::vector<std::vector<std::array<double, 3>>> m_floorCorners; ///< other places for each floor's label
    std::vector<vtkSmartPointer<vtkActor>> m_floorFrames;
    std::vector<StackRouteLeg> m_route;
    vtkSmartPointer<vtkActor> m_routeActor;
    std::vector<StackRobot> m_robots;
    vtkSmartPointer<vtkActor> m_robotActor;
    std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> m_robotLabels;
    QString m_selectedPoi;
    double m_glyphSize = 1.0;
    Stats m_stats;
    vtkSmartPointer<vtkCallbackCommand> m_declutter;
    std::map<QString, vtkSmartPointer<vtkActor>> m_layers; ///< pressure or temperature layers, by map
    vtkSmartPointer<vtkScalarBarActor> m_legend;
};

} // namespace waymark
