#include "floor_stack_scene.h"

#include "label_declutter.h"
#include "map_texture.h"
#include "stack_quantity_layer.h"

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCallbackCommand.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkConeSource.h>
#include <vtkCubeSource.h>
#include <vtkMatrix4x4.h>
#include <vtkPlaneSource.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkScalarBarActor.h>
#include <vtkTextProperty.h>
#include <vtkTexture.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace waymark {

namespace {

constexpr double kPoiColor[3] = {0.0, 0.478, 0.8};
constexpr double kSelectedColor[3] = {0.84, 0.15, 0.16};
constexpr double kNodeColor[3] = {0.9, 0.47, 0.0};
constexpr double kConnectorColor[3] = {0.49, 0.23, 0.75};
constexpr double kRouteColor[3] = {0.1, 0.65, 0.25};
constexpr double kRobotLabelColor[3] = {0.05, 0.4, 0.2};

// Floors, bottom-up: a light tint multiplied into the map's colours (white free space takes the tint,
// walls stay black), and a stronger one for the floor's frame and label.
constexpr double kFloorTints[6][3] = {{0.78, 0.89, 1.0}, {1.0, 0.90, 0.72}, {0.80, 0.97, 0.80},
                                      {1.0, 0.82, 0.88}, {0.88, 0.83, 1.0}, {0.80, 0.97, 0.97}};

const double* floorTint(int index) {
    return kFloorTints[std::size_t(index) % 6];
}

vtkSmartPointer<vtkMatrix4x4> toVtk(const glm::dmat4& m) {
    auto out = vtkSmartPointer<vtkMatrix4x4>::New();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            out->SetElement(r, c, m[c][r]); // glm is column-major
    return out;
}

vtkSmartPointer<vtkBillboardTextActor3D> makeLabel(const double color[3], int fontSize) {
    auto label = vtkSmartPointer<vtkBillboardTextActor3D>::New();
    vtkTextProperty* t = label->GetTextProperty();
    t->SetFontSize(fontSize);
    t->SetColor(color[0] * 0.6, color[1] * 0.6, color[2] * 0.6);
    t->SetBackgroundColor(1, 1, 1);
    t->SetBackgroundOpacity(1.0);
    t->SetFrame(true);
    t->SetFrameColor(color[0], color[1], color[2]);
    t->SetJustificationToCentered();
    t->SetVerticalJustificationToBottom();
    t->SetBold(true);
    return label;
}

vtkPolyDataMapper* sharedMapper(vtkPolyDataAlgorithm* source) {
    auto* mapper = vtkPolyDataMapper::New();
    mapper->SetInputConnection(source->GetOutputPort());
    return mapper;
}

/// A tube through `points` (world), as one actor.
vtkSmartPointer<vtkActor> tubeActor(const std::vector<glm::dvec3>& points, double radius,
                                    const double color[3]) {
    auto pts = vtkSmartPointer<vtkPoints>::New();
    auto lines = vtkSmartPointer<vtkCellArray>::New();
    lines->InsertNextCell(vtkIdType(points.size()));
    for (const glm::dvec3& p : points)
        lines->InsertCellPoint(pts->InsertNextPoint(p.x, p.y, p.z));
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(pts);
    poly->SetLines(lines);
    auto tube = vtkSmartPointer<vtkTubeFilter>::New();
    tube->SetInputData(poly);
    tube->SetRadius(radius);
    tube->SetNumberOfSides(12);
    tube->CappingOn();
    auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
    mapper->SetInputConnection(tube->GetOutputPort());
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(color[0], color[1], color[2]);
    actor->PickableOff();
    return actor;
}

} // namespace

QString toString(CameraPreset preset) {
    switch (preset) {
    case CameraPreset::Isometric:
        return QStringLiteral("iso");
    case CameraPreset::Side:
        return QStringLiteral("side");
    case CameraPreset::Top:
        return QStringLiteral("top");
    }
    return {};
}

std::optional<CameraPreset> cameraPresetFromString(const QString& text) {
    for (CameraPreset p : {CameraPreset::Isometric, CameraPreset::Side, CameraPreset::Top})
        if (text == toString(p))
            return p;
    return std::nullopt;
}

FloorStackScene::FloorStackScene(vtkRenderer* renderer)
    : m_renderer(renderer) {
    // Unit-size glyphs, one mapper per kind shared by the scene's markers (actors scale them).
    auto cone = vtkSmartPointer<vtkConeSource>::New();
    cone->SetHeight(1.0);
    cone->SetRadius(0.32);
    cone->SetResolution(24);
    cone->SetDirection(0, 0, -1);
    cone->SetCenter(0, 0, 0.5); // the tip on the floor
    cone->Update();
    m_pinTemplate = cone->GetOutput();
    auto cube = vtkSmartPointer<vtkCubeSource>::New();
    cube->SetXLength(0.8);
    cube->SetYLength(0.8);
    cube->SetZLength(0.25);
    cube->SetCenter(0, 0, 0.125);
    m_tagMapper.TakeReference(sharedMapper(cube));
    // The names are drawn in a layer of their own over the scene, so that no map plane hides them; it
    // shares the scene's camera and takes no interaction.
    if (vtkRenderWindow* window = m_renderer->GetRenderWindow()) {
        m_labelLayer = vtkSmartPointer<vtkRenderer>::New();
        m_labelLayer->SetLayer(1);
        m_labelLayer->InteractiveOff();
        m_labelLayer->SetActiveCamera(m_renderer->GetActiveCamera());
        window->SetNumberOfLayers(std::max(2, window->GetNumberOfLayers()));
        window->AddRenderer(m_labelLayer);
    } else {
        m_labelLayer = m_renderer;
    }
    // The labels are placed for the camera of each frame, just before it is drawn.
    m_declutter = vtkSmartPointer<vtkCallbackCommand>::New();
    m_declutter->SetClientData(this);
    m_declutter->SetCallback([](vtkObject*, unsigned long, void* scene, void*) {
        static_cast<FloorStackScene*>(scene)->declutter();
    });
    m_renderer->AddObserver(vtkCommand::StartEvent, m_declutter);
}

void FloorStackScene::declutter() {
    std::vector<LabelCandidate> labels;
    const auto want = [&](vtkBillboardTextActor3D* actor, bool wanted, int priority, const double* color,
                          std::vector<std::array<double, 3>> anchors = {}) {
        if (!actor)
            return;
        if (wanted)
            labels.push_back({actor, priority, color, std::move(anchors)});
        else
            actor->SetVisibility(false);
    };
    // Floors first and always (unless labels are off), at any corner of their frame; then the selection
    // and the robots, POIs, tags, and the maps' names last.
    for (std::size_t i = 0; i < m_floorLabels.size(); ++i)
        want(m_floorLabels[i], m_options.labels, 0, nullptr,
             i < m_floorCorners.size() ? m_floorCorners[i] : std::vector<std::array<double, 3>>{});
    for (auto& l : m_robotLabels)
        want(l, markerLabelsVisible(), 1, nullptr);
    for (auto& [id, m] : m_pois)
        want(m.label, markerLabelsVisible(), id == m_selectedPoi ? 1 : 2,
             id == m_selectedPoi ? nullptr : kPoiColor);
    for (auto& [id, markers] : m_nodes)
        for (Marker& m : markers)
            want(m.label, markerLabelsVisible(), 3, kNodeColor);
    for (auto& [id, props] : m_maps)
        want(props.label, markerLabelsVisible(), 4, kConnectorColor);
    declutterLabels(m_renderer, std::move(labels));
}

FloorStackScene::~FloorStackScene() {
    m_renderer->RemoveObserver(m_declutter);
    m_renderer->RemoveAllViewProps();
    if (m_labelLayer != m_renderer) {
        m_labelLayer->RemoveAllViewProps();
        if (vtkRenderWindow* window = m_renderer->GetRenderWindow())
            window->RemoveRenderer(m_labelLayer);
    }
}

void FloorStackScene::reset(const Project& project) {
    m_renderer->RemoveAllViewProps();
    m_labelLayer->RemoveAllViewProps();
    m_maps.clear();
    m_pois.clear();
    m_pins = nullptr;
    m_pinCells.clear();
    m_nodes.clear();
    m_connectors.clear();
    m_floorLabels.clear();
    m_floorCorners.clear();
    m_floorFrames.clear();
    m_routeActor = nullptr;
    relayout(project);
}

void FloorStackScene::relayout(const Project& project) {
    m_layout = StackLayout::compute(project, m_options.exaggeration);
    ++m_stats.layouts;
    m_glyphSize = std::clamp(m_layout.extent() * 0.012, 0.6, 4.0);
    syncMaps(project);
    syncFloorLabels(project);
    syncAllMarkers(project);
    rebuildRoute();
}

void FloorStackScene::apply(const Project& project, const Change& change) {
    switch (change.kind) {
    case ObjectKind::Floor:
    case ObjectKind::Map:
    case ObjectKind::Connector:
        if (change.type != Change::Type::PressureReferenceChanged &&
            change.type != Change::Type::ScheduleChanged)
            relayout(project);
        return;
    case ObjectKind::Poi:
        syncPoi(project, change.id);
        return;
    case ObjectKind::SwitchingNode: {
        // A node of a connector aligns floors: its move can shift a whole floor.
        for (const Connector& c : project.connectors)
            if (c.nodeIds.contains(change.id)) {
                relayout(project);
                return;
            }
        syncNode(project, change.id);
        return;
    }
    }
}

void FloorStackScene::setOptions(const Project& project, const FloorStackOptions& options) {
    const bool textures = options.unknownTransparent != m_options.unknownTransparent ||
                          options.textureLimitPx != m_options.textureLimitPx;
    m_options = options;
    // Translucent maps need depth peeling to blend in the right order; it costs several passes.
    m_renderer->SetUseDepthPeeling(options.mapOpacity < 1.0);
    if (textures)
        for (auto& [id, props] : m_maps)
            props.grid = nullptr; // rebuilt by syncMaps
    relayout(project);
}

void FloorStackScene::setInteracting(bool interacting) {
    if (interacting == m_interacting)
        return;
    m_interacting = interacting;
    const bool visible = markerLabelsVisible();
    for (auto& [id, props] : m_maps)
        props.label->SetVisibility(visible);
    for (auto& [id, m] : m_pois)
        m.label->SetVisibility(visible);
    for (auto& [id, markers] : m_nodes)
        for (Marker& m : markers)
            m.label->SetVisibility(visible);
}

void FloorStackScene::setRoute(const Project&, std::vector<StackRouteLeg> route) {
    m_route = std::move(route);
    rebuildRoute();
}

void FloorStackScene::setSelectedPoi(const Project& project, const QString& poiId) {
    const QString previous = m_selectedPoi;
    m_selectedPoi = poiId;
    if (!previous.isEmpty())
        syncPoi(project, previous);
    if (!poiId.isEmpty())
        syncPoi(project, poiId);
}

void FloorStackScene::syncMaps(const Project& project) {
    for (auto it = m_maps.begin(); it != m_maps.end();) {
        if (!m_layout.map(it->first)) {
            m_renderer->RemoveActor(it->second.plane);
            m_labelLayer->RemoveActor(it->second.label);
            if (const auto layer = m_layers.find(it->first); layer != m_layers.end())
                layer->second->VisibilityOff();
            it = m_maps.erase(it);
        } else {
            ++it;
        }
    }
    std::map<QString, int> perFloor;
    std::map<QString, int> floorIndex;
    for (const StackFloorLevel& f : m_layout.floors())
        floorIndex.emplace(f.floorId, int(floorIndex.size()));
    for (const auto& [mapId, placement] : m_layout.maps()) {
        const LocalMap* map = project.find<LocalMap>(mapId);
        MapProps& props = m_maps[mapId];
        if (!props.plane) {
            props.plane = vtkSmartPointer<vtkActor>::New();
            props.plane->PickableOff();
            m_renderer->AddActor(props.plane);
            props.label = makeLabel(kConnectorColor, 13);
            m_labelLayer->AddActor(props.label);
        }
        if (props.grid != map->grid.get()) {
            // Geometry and texture only when the grid itself is new.
            const std::vector<glm::dvec2> c = StackLayout::gridCornersInMap(*map->grid);
            auto plane = vtkSmartPointer<vtkPlaneSource>::New();
            plane->SetOrigin(c[0].x, c[0].y, 0);
            plane->SetPoint1(c[1].x, c[1].y, 0);
            plane->SetPoint2(c[3].x, c[3].y, 0);
            auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
            mapper->SetInputConnection(plane->GetOutputPort());
            props.plane->SetMapper(mapper);
            props.texture = vtkSmartPointer<vtkTexture>::New();
            props.texture->SetInputData(occupancyTexture(
                *map->grid, MapTextureOptions{m_options.textureLimitPx, m_options.unknownTransparent}));
            // Nearest texel of the nearest mipmap level: software OpenGL (llvmpipe) samples that at a
            // fraction of the cost of trilinear filtering, and the maps are minified anyway.
            props.texture->InterpolateOff();
            props.texture->MipmapOn();
            props.texture->SetColorModeToDirectScalars();
            props.plane->SetTexture(props.texture);
            vtkProperty* p = props.plane->GetProperty();
            p->LightingOff(); // the occupancy colours as they are
            props.grid = map->grid.get();
            ++m_stats.texturesBuilt;
        }
        // Overlapping maps of a floor a hair apart, so they do not z-fight.
        const int index = perFloor[placement.floorId]++;
        glm::dmat4 m = placement.mapToWorld;
        m[3][2] += 0.02 * index;
        props.plane->SetUserMatrix(toVtk(m));
        placeLayer(mapId);
        const double* tint = floorTint(floorIndex[placement.floorId]);
        props.plane->GetProperty()->SetColor(tint[0], tint[1], tint[2]);
        props.plane->GetProperty()->SetOpacity(m_options.mapOpacity);
        // Opaque planes go in the opaque pass even with clear unknown cells: VTK's fragment shader
        // discards texels of alpha 0, so nothing behind them is hidden and no depth peeling is needed.
        props.plane->SetForceOpaque(m_options.mapOpacity >= 1.0);
        props.plane->SetForceTranslucent(m_options.mapOpacity < 1.0);
        // The map's name at its upper edge.
        const std::vector<glm::dvec2> c = StackLayout::gridCornersInMap(*map->grid);
        const glm::dvec2 top = (c[2] + c[3]) / 2.0;
        const glm::dvec3 at = *m_layout.toWorld(mapId, {top.x, top.y}, 0.3);
        props.label->SetInput(map->name.toUtf8().constData());
        props.label->SetPosition(at.x, at.y, at.z);
        props.label->SetVisibility(markerLabelsVisible());
    }
}

void FloorStackScene::syncFloorLabels(const Project&) {
    for (auto& l : m_floorLabels)
        m_labelLayer->RemoveActor(l);
    m_floorLabels.clear();
    m_floorCorners.clear();
    for (auto& a : m_floorFrames)
        m_renderer->RemoveActor(a);
    m_floorFrames.clear();
    // A floor with no maps on the stack is still named, at the corner where the others are.
    glm::dvec2 corner(0.0);
    bool anyBounds = false;
    for (const StackFloorLevel& f : m_layout.floors())
        if (f.min.x < f.max.x) {
            corner = anyBounds ? glm::min(corner, f.min) : f.min;
            anyBounds = true;
        }
    int index = 0;
    for (const StackFloorLevel& f : m_layout.floors()) {
        const double* tint = floorTint(index++);
        const double pad = m_glyphSize * 2;
        if (!(f.min.x < f.max.x)) {
            const double color[3] = {tint[0] * 0.4, tint[1] * 0.4, tint[2] * 0.4};
            auto label = makeLabel(color, 18);
            label->GetTextProperty()->SetJustificationToLeft();
            label->SetInput(QStringLiteral("%1 · %2 m (no maps)")
                                .arg(f.name)
                                .arg(f.elevationM, 0, 'f', 2)
                                .toUtf8()
                                .constData());
            label->SetPosition(corner.x - pad, corner.y - pad, f.z + 0.2);
            m_labelLayer->AddActor(label);
            m_floorLabels.push_back(label);
            m_floorCorners.emplace_back();
            continue;
        }
        // A frame around the floor's maps, in the floor's colour, a little larger than they are.
        const double z = f.z - 0.05;
        const double frameColor[3] = {tint[0] * 0.55, tint[1] * 0.55, tint[2] * 0.55};
        auto frame = tubeActor({{f.min.x - pad, f.min.y - pad, z},
                                {f.max.x + pad, f.min.y - pad, z},
                                {f.max.x + pad, f.max.y + pad, z},
                                {f.min.x - pad, f.max.y + pad, z},
                                {f.min.x - pad, f.min.y - pad, z}},
                               m_glyphSize * 0.12, frameColor);
        m_renderer->AddActor(frame);
        m_floorFrames.push_back(frame);
        const double kFloorColor[3] = {frameColor[0] * 0.7, frameColor[1] * 0.7, frameColor[2] * 0.7};
        auto label = makeLabel(kFloorColor, 18);
        label->GetTextProperty()->SetJustificationToLeft();
        label->SetInput(
            QStringLiteral("%1 · %2 m").arg(f.name).arg(f.elevationM, 0, 'f', 2).toUtf8().constData());
        label->SetPosition(f.min.x - pad, f.min.y - pad, f.z + 0.2);
        label->SetVisibility(m_options.labels);
        m_labelLayer->AddActor(label);
        m_floorLabels.push_back(label);
        m_floorCorners.push_back({{f.max.x + pad, f.min.y - pad, f.z + 0.2},
                                  {f.min.x - pad, f.max.y + pad, f.z + 0.2},
                                  {f.max.x + pad, f.max.y + pad, f.z + 0.2}});
    }
}

void FloorStackScene::removeMarker(Marker& marker) {
    m_renderer->RemoveActor(marker.glyph);
    m_labelLayer->RemoveActor(marker.label);
}

void FloorStackScene::syncPoi(const Project& project, const QString& id) {
    ++m_stats.poiUpdates;
    const Poi* poi = project.find<Poi>(id);
    const auto at = poi ? m_layout.toWorld(poi->mapId, {poi->pose.x, poi->pose.y}, 0.05) : std::nullopt;
    auto it = m_pois.find(id);
    if (!at) {
        if (it != m_pois.end()) {
            m_labelLayer->RemoveActor(it->second.label);
            m_pois.erase(it);
            rebuildPins();
        }
        return;
    }
    if (it == m_pois.end()) {
        PoiMarker m;
        m.label = makeLabel(kPoiColor, 14);
        m_labelLayer->AddActor(m.label);
        it = m_pois.emplace(id, m).first;
    }
    PoiMarker& m = it->second;
    m.selected = id == m_selectedPoi;
    m.at = *at;
    m.size = m_glyphSize * 1.6 * (m.selected ? 1.4 : 1.0);
    const double* color = m.selected ? kSelectedColor : kPoiColor;
    m.label->SetInput(poi->name.toUtf8().constData());
    m.label->SetPosition(at->x, at->y, at->z + m.size * 1.1);
    m.label->GetTextProperty()->SetFrameColor(color[0], color[1], color[2]);
    m.label->SetVisibility(markerLabelsVisible());
    rebuildPins();
}

void FloorStackScene::rebuildPins() {
    if (m_deferPins)
        return;
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto polys = vtkSmartPointer<vtkCellArray>::New();
    auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
    colors->SetNumberOfComponents(3);
    colors->SetName("colors");
    m_pinCells.clear();
    vtkPoints* templatePoints = m_pinTemplate->GetPoints();
    vtkCellArray* templatePolys = m_pinTemplate->GetPolys();
    for (const auto& [id, m] : m_pois) {
        const vtkIdType base = points->GetNumberOfPoints();
        for (vtkIdType i = 0; i < templatePoints->GetNumberOfPoints(); ++i) {
            double p[3];
            templatePoints->GetPoint(i, p);
            points->InsertNextPoint(m.at.x + p[0] * m.size, m.at.y + p[1] * m.size, m.at.z + p[2] * m.size);
        }
        const double* c = m.selected ? kSelectedColor : kPoiColor;
        const unsigned char rgb[3] = {static_cast<unsigned char>(c[0] * 255),
                                      static_cast<unsigned char>(c[1] * 255),
                                      static_cast<unsigned char>(c[2] * 255)};
        vtkIdType n = 0;
        const vtkIdType* cell = nullptr;
        for (templatePolys->InitTraversal(); templatePolys->GetNextCell(n, cell);) {
            std::vector<vtkIdType> shifted(cell, cell + n);
            for (vtkIdType& v : shifted)
                v += base;
            polys->InsertNextCell(n, shifted.data());
            colors->InsertNextTypedTuple(rgb);
            m_pinCells.push_back(id);
        }
    }
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetPolys(polys);
    poly->GetCellData()->SetScalars(colors);
    if (!m_pins) {
        m_pins = vtkSmartPointer<vtkActor>::New();
        auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
        mapper->SetColorModeToDirectScalars();
        mapper->SetScalarModeToUseCellData();
        m_pins->SetMapper(mapper);
        m_renderer->AddActor(m_pins);
    }
    vtkPolyDataMapper::SafeDownCast(m_pins->GetMapper())->SetInputData(poly);
}

void FloorStackScene::syncNode(const Project& project, const QString& id) {
    auto it = m_nodes.find(id);
    if (it != m_nodes.end()) {
        for (Marker& m : it->second)
            removeMarker(m);
        m_nodes.erase(it);
    }
    const SwitchingNode* node = project.find<SwitchingNode>(id);
    if (!node)
        return;
    std::vector<Marker> markers;
    for (auto p = node->placements.begin(); p != node->placements.end(); ++p) {
        const auto at = m_layout.toWorld(p.key(), {p.value().x, p.value().y}, 0.05);
        if (!at)
            continue;
        Marker m;
        m.glyph = vtkSmartPointer<vtkActor>::New();
        m.glyph->SetMapper(m_tagMapper);
        m.glyph->PickableOff();
        m.glyph->SetPosition(at->x, at->y, at->z);
        m.glyph->SetScale(m_glyphSize * 1.4);
        const glm::dvec2 h = m_layout.headingToWorld(p.key(), p.value().theta);
        m.glyph->SetOrientation(0, 0, std::atan2(h.y, h.x) * 180.0 / std::numbers::pi);
        m.glyph->GetProperty()->SetColor(kNodeColor[0], kNodeColor[1], kNodeColor[2]);
        m.label = makeLabel(kNodeColor, 12);
        m.label->SetInput(QStringLiteral("tag %1").arg(node->tagId).toUtf8().constData());
        m.label->SetPosition(at->x, at->y, at->z + m_glyphSize * 0.8);
        m.label->SetVisibility(markerLabelsVisible());
        m.label->PickableOff();
        m_renderer->AddActor(m.glyph);
        m_labelLayer->AddActor(m.label);
        markers.push_back(m);
    }
    m_nodes[id] = std::move(markers);
}

void FloorStackScene::syncConnector(const Project& project, const QString& id) {
    if (auto it = m_connectors.find(id); it != m_connectors.end()) {
        m_renderer->RemoveActor(it->second);
        m_connectors.erase(it);
    }
    const Connector* c = project.find<Connector>(id);
    if (!c)
        return;
    // One point per served floor (the node's first placement there), bottom to top.
    std::vector<glm::dvec3> points;
    for (const QString& nodeId : c->nodeIds) {
        const SwitchingNode* node = project.find<SwitchingNode>(nodeId);
        if (!node)
            continue;
        for (auto p = node->placements.begin(); p != node->placements.end(); ++p)
            if (const auto at = m_layout.toWorld(p.key(), {p.value().x, p.value().y}, m_glyphSize * 0.3)) {
                points.push_back(*at);
                break;
            }
    }
    if (points.size() < 2)
        return;
    std::sort(points.begin(), points.end(),
              [](const glm::dvec3& a, const glm::dvec3& b) { return a.z < b.z; });
    auto actor = tubeActor(points, m_glyphSize * 0.3, kConnectorColor);
    m_renderer->AddActor(actor);
    m_connectors[id] = actor;
}

void FloorStackScene::syncAllMarkers(const Project& project) {
    for (auto it = m_pois.begin(); it != m_pois.end();)
        if (!project.find<Poi>(it->first)) {
            m_labelLayer->RemoveActor(it->second.label);
            it = m_pois.erase(it);
        } else {
            ++it;
        }
    m_deferPins = true;
    for (const Poi& p : project.pois)
        syncPoi(project, p.id);
    m_deferPins = false;
    rebuildPins();
    for (auto it = m_nodes.begin(); it != m_nodes.end();) {
        if (!project.find<SwitchingNode>(it->first)) {
            for (Marker& m : it->second)
                removeMarker(m);
            it = m_nodes.erase(it);
        } else {
            ++it;
        }
    }
    for (const SwitchingNode& n : project.switchingNodes)
        syncNode(project, n.id);
    for (auto it = m_connectors.begin(); it != m_connectors.end();) {
        m_renderer->RemoveActor(it->second);
        it = m_connectors.erase(it);
    }
    for (const Connector& c : project.connectors)
        syncConnector(project, c.id);
}

void FloorStackScene::rebuildRoute() {
    if (m_routeActor) {
        m_renderer->RemoveActor(m_routeActor);
        m_routeActor = nullptr;
    }
    std::vector<glm::dvec3> points;
    const double lift = m_glyphSize * 0.25;
    for (const StackRouteLeg& leg : m_route)
        for (const Point2D& p : leg.points)
            if (const auto at = m_layout.toWorld(leg.mapId, p, lift)) {
                if (!points.empty() && std::abs(points.back().z - at->z) > 1e-6) {
                    // A change of floor: up or down from where the last leg ended, then across.
                    points.push_back(glm::dvec3(points.back().x, points.back().y, at->z));
                }
                points.push_back(*at);
            }
    if (points.size() < 2)
        return;
    m_routeActor = tubeActor(points, m_glyphSize * 0.22, kRouteColor);
    m_renderer->AddActor(m_routeActor);
}

void FloorStackScene::setRobots(std::vector<StackRobot> robots) {
    m_robots = std::move(robots);
    rebuildRobots();
}

void FloorStackScene::rebuildRobots() {
    for (auto& label : m_robotLabels)
        m_labelLayer->RemoveActor(label);
    m_robotLabels.clear();
    // Each robot an arrowhead lying on its floor, pointing along its heading.
    auto points = vtkSmartPointer<vtkPoints>::New();
    auto polys = vtkSmartPointer<vtkCellArray>::New();
    auto colors = vtkSmartPointer<vtkUnsignedCharArray>::New();
    colors->SetNumberOfComponents(3);
    const double size = m_glyphSize * 1.5, lift = m_glyphSize * 0.6;
    for (const StackRobot& r : m_robots) {
        const auto at = m_layout.toWorld(r.mapId, {r.pose.x, r.pose.y}, lift);
        if (!at)
            continue; // not on a map of the stack
        const glm::dvec2 h = m_layout.headingToWorld(r.mapId, r.pose.theta);
        const glm::dvec2 side(-h.y, h.x);
        const glm::dvec3 tip = *at + glm::dvec3(h * size, 0.0);
        const glm::dvec3 left = *at + glm::dvec3(-h * size * 0.6 + side * size * 0.6, 0.0);
        const glm::dvec3 right = *at + glm::dvec3(-h * size * 0.6 - side * size * 0.6, 0.0);
        const glm::dvec3 top = *at + glm::dvec3(0.0, 0.0, size * 0.5);
        const vtkIdType base = points->GetNumberOfPoints();
        for (const glm::dvec3& p : {tip, left, right, top})
            points->InsertNextPoint(p.x, p.y, p.z);
        const unsigned char rgb[3] = {static_cast<unsigned char>(r.fatal  ? 220
                                                                 : r.live ? 30
                                                                          : 150),
                                      static_cast<unsigned char>(r.fatal  ? 30
                                                                 : r.live ? 160
                                                                          : 150),
                                      static_cast<unsigned char>(r.fatal  ? 30
                                                                 : r.live ? 80
                                                                          : 150)};
        for (const auto& face : {std::array<vtkIdType, 3>{0, 1, 2}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}}) {
            const vtkIdType ids[3] = {base + face[0], base + face[1], base + face[2]};
            polys->InsertNextCell(3, ids);
            colors->InsertNextTypedTuple(rgb);
        }
        if (markerLabelsVisible() && m_robotLabels.size() < 50) {
            auto label = makeLabel(kRobotLabelColor, 12);
            label->SetInput(r.label.toUtf8().constData());
            label->SetPosition(top.x, top.y, top.z + size * 0.3);
            m_labelLayer->AddActor(label);
            m_robotLabels.push_back(label);
        }
    }
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetPolys(polys);
    poly->GetCellData()->SetScalars(colors);
    if (!m_robotActor) {
        m_robotActor = vtkSmartPointer<vtkActor>::New();
        auto mapper = vtkSmartPointer<vtkPolyDataMapper>::New();
        mapper->SetColorModeToDirectScalars();
        mapper->SetScalarModeToUseCellData();
        m_robotActor->SetMapper(mapper);
        m_robotActor->PickableOff();
        m_renderer->AddActor(m_robotActor);
    }
    vtkPolyDataMapper::SafeDownCast(m_robotActor->GetMapper())->SetInputData(poly);
}

void FloorStackScene::applyCamera(CameraPreset preset) {
    vtkCamera* camera = m_renderer->GetActiveCamera();
    const glm::dvec3 lo = m_layout.boundsMin();
    const glm::dvec3 hi = m_layout.boundsMax() + glm::dvec3(0, 0, m_glyphSize * 3);
    const glm::dvec3 center = (lo + hi) / 2.0;
    glm::dvec3 direction;
    glm::dvec3 up(0, 0, 1);
    switch (preset) {
    case CameraPreset::Isometric:
        direction = glm::normalize(glm::dvec3(-1.0, -1.0, 1.3)); // from the south-west, 43° up
        break;
    case CameraPreset::Side:
        direction = glm::dvec3(0, -1, 0);
        break;
    case CameraPreset::Top:
        direction = glm::dvec3(0, 0, 1);
        up = glm::dvec3(0, 1, 0);
        break;
    }
    camera->SetFocalPoint(center.x, center.y, center.z);
    camera->SetPosition(center.x + direction.x, center.y + direction.y, center.z + direction.z);
    camera->SetViewUp(up.x, up.y, up.z);
    camera->SetViewAngle(30.0);
    m_renderer->ResetCamera(lo.x, hi.x, lo.y, hi.y, lo.z, hi.z);
    camera->Zoom(preset == CameraPreset::Isometric ? 1.35 : 1.15);
    m_renderer->ResetCameraClippingRange();
}

QString FloorStackScene::poiForPick(vtkProp* prop, vtkIdType cellId) const {
    if (m_pins && prop == m_pins.Get())
        return cellId >= 0 && std::size_t(cellId) < m_pinCells.size() ? m_pinCells[std::size_t(cellId)]
                                                                      : QString();
    for (const auto& [id, m] : m_pois)
        if (prop == m.label.Get())
            return id;
    return {};
}

std::optional<glm::dvec3> FloorStackScene::poiPosition(const QString& poiId) const {
    const auto it = m_pois.find(poiId);
    if (it == m_pois.end())
        return std::nullopt;
    return it->second.at;
}

vtkActor* FloorStackScene::mapActor(const QString& mapId) const {
    const auto it = m_maps.find(mapId);
    return it == m_maps.end() ? nullptr : it->second.plane.Get();
}

void FloorStackScene::setQuantityLayer(const QString& mapId, const QuantityGrid* grid, MapQuantity quantity) {
    if (const auto old = m_layers.find(mapId); old != m_layers.end()) {
        m_renderer->RemoveActor(old->second);
        m_layers.erase(old);
    }
    if (m_legend) {
        m_renderer->RemoveViewProp(m_legend);
        m_legend = nullptr;
    }
    if (!grid || grid->cellsWithValue == 0)
        return;
    vtkSmartPointer<vtkActor> layer = makeQuantityLayerActor(*grid);
    layer->VisibilityOff(); // until its map's plane places it
    m_renderer->AddActor(layer);
    m_layers[mapId] = layer;
    m_legend = makeQuantityLegend(*grid, quantity);
    m_renderer->AddViewProp(m_legend);
    placeLayer(mapId);
}

void FloorStackScene::placeLayer(const QString& mapId) {
    const auto layer = m_layers.find(mapId);
    const StackMapPlacement* placement = m_layout.map(mapId);
    if (layer == m_layers.end() || !placement)
        return;
    // Over every map plane of the floor (syncMaps lifts each 0.02 m above the one before), so that the
    // other maps' unknown cells do not hide it.
    int onFloor = 0;
    for (const auto& [id, other] : m_layout.maps())
        onFloor += other.floorId == placement->floorId ? 1 : 0;
    glm::dmat4 m = placement->mapToWorld;
    m[3][2] += 0.02 * onFloor;
    layer->second->SetUserMatrix(toVtk(m));
    layer->second->VisibilityOn();
}

vtkActor* FloorStackScene::quantityLayerActor(const QString& mapId) const {
    const auto it = m_layers.find(mapId);
    return it == m_layers.end() ? nullptr : it->second.Get();
}

} // namespace waymark
