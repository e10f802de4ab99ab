// The floor stack widget under Xvfb: VTK really renders into its QOpenGLWindow (not black), the scene
// follows the document item by item, a click on a pin picks the POI, camera presets.
#include "screenshot.h"

#include "widgets/floor_stack/floor_stack_view.h"
#include "widgets/floor_stack/vtk_gl_widget.h"

#include "io/project_file.h"
#include "model/document.h"
#include "model/floor_segmentation.h"
#include "model/pressure_map.h"
#include "sim/route_run.h"

#include "support/test_files.h"

#include <QSignalSpy>
#include <QTest>

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCoordinate.h>
#include <vtkMatrix4x4.h>
#include <vtkPropCollection.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkRendererCollection.h>
#include <vtkScalarBarActor.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

#include <gtest/gtest.h>

#include <cmath>

using namespace waymark;

namespace {

std::unique_ptr<Document> demoDocument() {
    const QString path = test::sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark"));
    auto p = readProjectFile(path);
    EXPECT_TRUE(p);
    Project project = std::move(p).value();
    EXPECT_TRUE(loadProjectMaps(project, path).empty());
    return std::make_unique<Document>(std::move(project), path);
}

struct Shown {
    std::unique_ptr<Document> doc = demoDocument();
    FloorStackView view{doc.get()};
    Shown() {
        view.resize(1200, 800);
        view.show();
        EXPECT_TRUE(QTest::qWaitForWindowExposed(&view));
        QTest::qWait(50);
    }
    QImage grab() { return view.glWidget()->grabFrame(); }
    /// Display position (device pixels, y up) of a world point.
    std::pair<int, int> display(const glm::dvec3& p) {
        auto c = vtkSmartPointer<vtkCoordinate>::New();
        c->SetCoordinateSystemToWorld();
        c->SetValue(p.x, p.y, p.z);
        const int* d = c->GetComputedDisplayValue(view.glWidget()->renderer());
        return {d[0], d[1]};
    }
};

} // namespace

TEST(FloorStackView, RendersTheDemoHospitalNotBlack) {
    Shown s;
    const QImage image = s.grab();
    ASSERT_FALSE(image.isNull());
    const QString path = test::saveScreenshot(image, QStringLiteral("floor_stack_view_iso.png"));
    EXPECT_GT(test::distinctColors(image), 50) << path.toStdString();
    EXPECT_LT(test::blackShare(image), 0.2) << path.toStdString();
    // The tinted floors are there: light blue (ground) and light amber (1st floor) free space.
    int blue = 0, amber = 0;
    for (int y = 0; y < image.height(); y += 2)
        for (int x = 0; x < image.width(); x += 2) {
            const QColor c = image.pixelColor(x, y);
            blue += c.blue() > 230 && c.red() < 215 && c.red() > 170;
            amber += c.red() > 240 && c.blue() < 200 && c.blue() > 150 && c.green() > 210;
        }
    EXPECT_GT(blue, 100) << path.toStdString();
    EXPECT_GT(amber, 100) << path.toStdString();
    s.view.setCamera(CameraPreset::Side);
    test::saveScreenshot(s.grab(), QStringLiteral("floor_stack_view_side.png"));
    s.view.setCamera(CameraPreset::Top);
    test::saveScreenshot(s.grab(), QStringLiteral("floor_stack_view_top.png"));
}

TEST(FloorStackView, FollowsTheDocumentWithoutRebuilding) {
    Shown s;
    const auto stats = s.view.scene().stats();
    EXPECT_EQ(stats.texturesBuilt, 8);
    vtkActor* icu = s.view.scene().mapActor(QStringLiteral("icu"));
    ASSERT_TRUE(icu);

    // A POI renamed and moved: that pin only, no texture, no layout.
    const Poi& poi = s.doc->project().pois.front();
    const QString poiId = poi.id;
    const glm::dvec3 before = *s.view.scene().poiPosition(poiId);
    ASSERT_TRUE(s.doc->setProperty(ObjectKind::Poi, poiId, Property::Pose,
                                   QVariant::fromValue(Pose2D{poi.pose.x + 1.0, poi.pose.y, 0.0})));
    const glm::dvec3 after = *s.view.scene().poiPosition(poiId);
    EXPECT_GT(glm::length(after - before), 0.5);
    EXPECT_EQ(s.view.scene().stats().texturesBuilt, stats.texturesBuilt);
    EXPECT_EQ(s.view.scene().stats().layouts, stats.layouts);
    EXPECT_EQ(s.view.scene().stats().poiUpdates, stats.poiUpdates + 1);

    // A floor raised: positions change, the same actors and textures stay.
    const double zBefore = icu->GetUserMatrix()->GetElement(2, 3);
    ASSERT_TRUE(s.doc->setProperty(ObjectKind::Floor, QStringLiteral("first"), Property::ElevationM, 8.0));
    EXPECT_EQ(s.view.scene().mapActor(QStringLiteral("icu")), icu);
    EXPECT_GT(icu->GetUserMatrix()->GetElement(2, 3), zBefore);
    EXPECT_EQ(s.view.scene().stats().texturesBuilt, stats.texturesBuilt);

    // A map removed and the removal undone: one new texture, for that map only.
    ASSERT_TRUE(s.doc->remove(ObjectKind::Map, QStringLiteral("waiting")));
    EXPECT_FALSE(s.view.scene().mapActor(QStringLiteral("waiting")));
    EXPECT_FALSE(s.view.scene().poiPosition(QStringLiteral("poi-4"))); // its POI went with it
    s.doc->undoStack()->undo();
    EXPECT_TRUE(s.view.scene().mapActor(QStringLiteral("waiting")));
    EXPECT_TRUE(s.view.scene().poiPosition(QStringLiteral("poi-4")));
    EXPECT_EQ(s.view.scene().stats().texturesBuilt, stats.texturesBuilt + 1);
    EXPECT_EQ(s.view.scene().mapActor(QStringLiteral("icu")), icu);
}

TEST(FloorStackView, ClickingAPinPicksThePoi) {
    Shown s;
    s.view.setCamera(CameraPreset::Top);
    s.grab();
    const QString id = QStringLiteral("poi-1"); // Intensive Care Station
    const glm::dvec3 at = *s.view.scene().poiPosition(id);
    // Aim at the pin's middle: it stands on the floor, tip down.
    const auto [x, y] = s.display(at + glm::dvec3(0, 0, 1.0));
    EXPECT_EQ(s.view.poiAt(x, y), id);
    EXPECT_TRUE(s.view.poiAt(2, 2).isEmpty());

    QSignalSpy picked(&s.view, &FloorStackView::poiPicked);
    QWindow* gl = s.view.glWidget()->glWindow();
    const qreal dpr = gl->devicePixelRatio();
    const QPoint windowPoint(int(x / dpr), int(gl->height() - y / dpr));
    QTest::mouseClick(gl, Qt::LeftButton, {}, windowPoint);
    ASSERT_EQ(picked.count(), 1);
    EXPECT_EQ(picked.at(0).at(0).toString(), id);
}

TEST(FloorStackView, CameraPresetsAndExaggeration) {
    Shown s;
    vtkCamera* camera = s.view.glWidget()->renderer()->GetActiveCamera();
    s.view.setCamera(CameraPreset::Top);
    double n[3];
    camera->GetDirectionOfProjection(n);
    EXPECT_NEAR(n[2], -1.0, 1e-6);
    s.view.setCamera(CameraPreset::Side);
    camera->GetDirectionOfProjection(n);
    EXPECT_NEAR(n[1], 1.0, 1e-6);
    s.view.setCamera(CameraPreset::Isometric);
    camera->GetDirectionOfProjection(n);
    EXPECT_LT(n[2], -0.5);
    EXPECT_GT(n[0], 0.3);

    s.view.setExaggeration(1.0);
    EXPECT_NEAR(s.view.exaggeration(), 1.0, 1e-9);
    vtkActor* icu = s.view.scene().mapActor(QStringLiteral("icu"));
    EXPECT_NEAR(icu->GetUserMatrix()->GetElement(2, 3), 4.2, 0.1); // true scale
    s.view.setExaggeration(10.0);
    EXPECT_NEAR(s.view.exaggeration(), 10.0, 0.5);
    EXPECT_NEAR(icu->GetUserMatrix()->GetElement(2, 3), 4.2 * s.view.exaggeration(), 0.1);
}

TEST(FloorStackView, DrawsARouteThroughTheFloors) {
    Shown s;
    const int before = s.view.glWidget()->renderer()->GetActors()->GetNumberOfItems();
    // From the Entrance Hall (ground) up Elevator A to the Intensive Care Station (1st floor).
    const Project& p = s.doc->project();
    const SwitchingNode* ground = p.find<SwitchingNode>(QStringLiteral("sn-11"));
    const SwitchingNode* first = p.find<SwitchingNode>(QStringLiteral("sn-4"));
    const Pose2D g = ground->placements.first();
    const Pose2D f = first->placements.first();
    const Poi* icu = p.find<Poi>(QStringLiteral("poi-1"));
    s.view.setRoute({{ground->placements.firstKey(), {{g.x - 5, g.y}, {g.x, g.y}}},
                     {first->placements.firstKey(), {{f.x, f.y}, {f.x + 3, f.y}}},
                     {icu->mapId, {{icu->pose.x, icu->pose.y}}}});
    EXPECT_EQ(s.view.glWidget()->renderer()->GetActors()->GetNumberOfItems(), before + 1);
    test::saveScreenshot(s.grab(), QStringLiteral("floor_stack_view_route.png"));
    s.view.setRoute({});
    EXPECT_EQ(s.view.glWidget()->renderer()->GetActors()->GetNumberOfItems(), before);
}

TEST(FloorStackView, DraggingRendersAtHalfSizeWithoutMarkerNames) {
    Shown s;
    auto visibleLabels = [&] {
        int n = 0;
        vtkRendererCollection* layers = s.view.glWidget()->renderWindow()->GetRenderers();
        layers->InitTraversal();
        while (vtkRenderer* layer = layers->GetNextItem()) {
            vtkPropCollection* props = layer->GetViewProps();
            props->InitTraversal();
            while (vtkProp* p = props->GetNextProp())
                n += p->IsA("vtkBillboardTextActor3D") && p->GetVisibility();
        }
        return n;
    };
    const int still = visibleLabels();
    const int fullWidth = s.view.glWidget()->renderWindow()->GetSize()[0];
    QWindow* gl = s.view.glWidget()->glWindow();
    const QPoint centre = QRect(QPoint(), gl->size()).center();
    QTest::mousePress(gl, Qt::LeftButton, {}, centre);
    EXPECT_TRUE(s.view.glWidget()->isInteracting());
    EXPECT_EQ(s.view.glWidget()->renderWindow()->GetSize()[0], fullWidth / 2);
    EXPECT_EQ(visibleLabels(), 2); // the floors' names only
    QTest::mouseMove(gl, centre + QPoint(80, 30));
    QTest::mouseRelease(gl, Qt::LeftButton, {}, centre + QPoint(80, 30));
    EXPECT_FALSE(s.view.glWidget()->isInteracting());
    EXPECT_EQ(s.view.glWidget()->renderWindow()->GetSize()[0], fullWidth);
    // The names are back; how many fit without covering each other depends on the new view.
    EXPECT_GT(still, 20);
    EXPECT_GT(visibleLabels(), 20);
}

namespace {

struct ShownLabel {
    QString text;
    QRectF rect; ///< display pixels, as drawn
};

/// Every text label VTK draws in the view, with its rectangle worked out from VTK itself: the anchor
/// projected by the renderer, the display offset, the text's size from VTK's own text renderer and the
/// justification.
std::vector<ShownLabel> shownLabels(vtkRenderer* renderer) {
    std::vector<ShownLabel> out;
    vtkRendererCollection* layers = renderer->GetRenderWindow()->GetRenderers();
    layers->InitTraversal();
    while (vtkRenderer* layer = layers->GetNextItem()) {
        vtkPropCollection* props = layer->GetViewProps();
        props->InitTraversal();
        while (vtkProp* prop = props->GetNextProp()) {
            auto* label = vtkBillboardTextActor3D::SafeDownCast(prop);
            if (!label || !label->GetVisibility() || !label->GetInput())
                continue;
            double p[3];
            label->GetPosition(p);
            renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
            renderer->WorldToDisplay();
            double d[3];
            renderer->GetDisplayPoint(d);
            int bbox[4];
            vtkTextRenderer::GetInstance()->GetBoundingBox(label->GetTextProperty(),
                                                           vtkStdString(label->GetInput()), bbox,
                                                           renderer->GetRenderWindow()->GetDPI());
            const double w = bbox[1] - bbox[0] + 1, h = bbox[3] - bbox[2] + 1;
            double x = d[0] + label->GetDisplayOffset()[0], y = d[1] + label->GetDisplayOffset()[1];
            if (label->GetTextProperty()->GetJustification() == VTK_TEXT_CENTERED)
                x -= w / 2;
            out.push_back({QString::fromUtf8(label->GetInput()), QRectF(x, y, w, h)});
        }
    }
    return out;
}

} // namespace

// Issue 14, fault 7: labels never pile up — none covers another, every floor is named, robots are named
// above the POIs around them.
TEST(FloorStackView, LabelsDoNotOverlapEveryFloorAndRobotIsNamed) {
    Shown s;
    // Robots standing at POIs, where the labels crowd most.
    std::vector<StackRobot> robots;
    for (const Poi& poi : s.doc->project().pois)
        robots.push_back({QStringLiteral("sim/") + poi.id, QStringLiteral("robot ") + poi.id, poi.mapId,
                          poi.pose, true, false});
    s.view.setRobots(robots);
    for (const CameraPreset preset : {CameraPreset::Isometric, CameraPreset::Side, CameraPreset::Top}) {
        s.view.setCamera(preset);
        const QImage image = s.grab();
        test::saveScreenshot(image, QStringLiteral("floor_stack_labels_%1.png").arg(toString(preset)));
        const auto labels = shownLabels(s.view.glWidget()->renderer());
        for (std::size_t i = 0; i < labels.size(); ++i)
            for (std::size_t j = i + 1; j < labels.size(); ++j) {
                const QRectF overlap = labels[i].rect.intersected(labels[j].rect);
                EXPECT_TRUE(overlap.isEmpty() || overlap.width() * overlap.height() < 4)
                    << toString(preset).toStdString() << ": “" << labels[i].text.toStdString() << "” and “"
                    << labels[j].text.toStdString() << "”";
            }
        for (const Floor& f : s.doc->project().floors)
            EXPECT_TRUE(std::any_of(
                labels.begin(), labels.end(),
                [&](const ShownLabel& l) { return l.text.startsWith(f.name + QStringLiteral(" ·")); }))
                << toString(preset).toStdString() << ": no label for " << f.name.toStdString();
        if (preset == CameraPreset::Side) // seen edge-on, the floors' robots stand in one line
            continue;
        for (const StackRobot& r : robots)
            EXPECT_TRUE(std::any_of(labels.begin(), labels.end(),
                                    [&](const ShownLabel& l) { return l.text == r.label; }))
                << toString(preset).toStdString() << ": " << r.label.toStdString() << " hidden";
    }
}

TEST(FloorStackView, ShowsAPressureLayerOnItsMapsPlaneWithALegend) {
    // The temperature map of a route run on the 1st floor's Waiting Room map (nothing above it to hide
    // it): coloured cells over the plane (just above it), a legend; removed, the stack is as it was.
    Shown s;
    const QString waiting = QStringLiteral("waiting");
    auto route = sim::simulateRouteRun(s.doc->project(), waiting, sim::PressureSimOptions{});
    ASSERT_TRUE(route);
    auto segmentation = segmentPressure(route.value().run.log);
    ASSERT_TRUE(segmentation);
    PressureMapParameters p;
    p.quantity = MapQuantity::Temperature;
    auto layer = buildPressureMap(route.value().run.log, route.value().path, segmentation.value(), p);
    ASSERT_TRUE(layer);
    s.view.setCamera(CameraPreset::Top);
    FloorStackOptions unlabelled = s.view.scene().options();
    unlabelled.labels = false; // the names would cover cells
    s.view.scene().setOptions(s.doc->project(), unlabelled);
    const QImage before = s.grab();
    s.view.setQuantityLayer(waiting, &layer.value().grid, MapQuantity::Temperature);
    vtkActor* actor = s.view.scene().quantityLayerActor(waiting);
    ASSERT_TRUE(actor);
    EXPECT_TRUE(actor->GetVisibility());
    // Above the floor's planes (five maps on the 1st floor, each 0.02 m over the one before), in the map's
    // frame.
    vtkMatrix4x4* plane = s.view.scene().mapActor(waiting)->GetUserMatrix();
    vtkMatrix4x4* over = actor->GetUserMatrix();
    ASSERT_TRUE(plane && over);
    EXPECT_NEAR(over->GetElement(2, 3), s.view.scene().layout().map(waiting)->mapToWorld[3][2] + 0.1, 1e-9);
    EXPECT_GT(over->GetElement(2, 3), plane->GetElement(2, 3));
    EXPECT_DOUBLE_EQ(over->GetElement(0, 3), plane->GetElement(0, 3));
    EXPECT_DOUBLE_EQ(over->GetElement(0, 0), plane->GetElement(0, 0));
    int legends = 0;
    vtkPropCollection* props = s.view.glWidget()->renderer()->GetViewProps();
    props->InitTraversal();
    while (vtkProp* prop = props->GetNextProp())
        legends += vtkScalarBarActor::SafeDownCast(prop) ? 1 : 0;
    EXPECT_EQ(legends, 1);

    const QImage with = s.grab();
    test::saveScreenshot(with, QStringLiteral("floor_stack_pressure_layer.png"));
    // Where the layer's cells have values, the plane turned from the map's colours to viridis.
    const QuantityGrid& g = layer.value().grid;
    const StackMapPlacement* placement = s.view.scene().layout().map(waiting);
    ASSERT_TRUE(placement);
    int cells = 0, coloured = 0;
    for (int row = 0; row < g.height; row += 2)
        for (int column = 0; column < g.width; column += 2) {
            if (std::isnan(g.at(column, row)))
                continue;
            const glm::dvec4 world =
                placement->mapToWorld *
                glm::dvec4(g.originX + (column + 0.5) * g.cellM, g.originY + (row + 0.5) * g.cellM, 0.0, 1.0);
            const auto [x, y] = s.display({world.x, world.y, world.z});
            const QPoint at(x, with.height() - 1 - y);
            if (!with.rect().contains(at))
                continue;
            ++cells;
            coloured += with.pixelColor(at) != before.pixelColor(at) && with.pixelColor(at).saturation() > 60;
        }
    ASSERT_GT(cells, 100);
    EXPECT_GT(coloured, cells * 8 / 10); // the pins and tags cover some

    s.view.setQuantityLayer(waiting, nullptr, MapQuantity::Temperature);
    EXPECT_FALSE(s.view.scene().quantityLayerActor(waiting));
    const QImage after = s.grab();
    int differing = 0;
    for (int y = 0; y < after.height(); y += 2)
        for (int x = 0; x < after.width(); x += 2)
            differing += after.pixel(x, y) != before.pixel(x, y) ? 1 : 0;
    EXPECT_LT(differing, 20);
}
