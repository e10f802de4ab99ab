// The pressure/temperature layer in the map editor's scene: drawn where the robot drove, at its opacity,
// toggled, with the elevator candidate ringed, over the grid and under the annotations.
#include "widgets/map_editor/map_scene.h"
#include "widgets/map_editor/quantity_layer_item.h"

#include "io/project_file.h"
#include "model/floor_segmentation.h"
#include "sim/route_run.h"

#include "support/test_files.h"

#include <QDir>
#include <QImage>
#include <QPainter>

#include <cmath>

#include <gtest/gtest.h>

using namespace waymark;

namespace {

Project loadDemo() {
    const QString path = test::sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark"));
    auto project = readProjectFile(path);
    EXPECT_TRUE(project);
    Project p = project ? std::move(project).value() : Project{};
    EXPECT_TRUE(loadProjectMaps(p, path).empty());
    return p;
}

QImage render(MapScene& scene) {
    QImage image(scene.sceneRect().size().toSize(), QImage::Format_ARGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    scene.render(&painter, QRectF(QPointF(0, 0), image.size()), scene.sceneRect());
    return image;
}

bool coloured(QRgb c) {
    return std::abs(qRed(c) - qGreen(c)) > 30 || std::abs(qGreen(c) - qBlue(c)) > 30;
}

} // namespace

TEST(QuantityLayer, ShowsTheTemperatureWhereTheRobotDroveAndTheElevator) {
    Document doc{loadDemo(), QString()};
    SelectionModel selection;
    MapScene scene(&doc, &selection, QStringLiteral("entrance"));
    auto route = sim::simulateRouteRun(doc.project(), QStringLiteral("entrance"), sim::PressureSimOptions{});
    ASSERT_TRUE(route);
    auto segmentation = segmentPressure(route.value().run.log);
    ASSERT_TRUE(segmentation);
    PressureMapParameters p;
    p.quantity = MapQuantity::Temperature;
    auto layer = buildPressureMap(route.value().run.log, route.value().path, segmentation.value(), p);
    ASSERT_TRUE(layer);
    ASSERT_EQ(layer.value().candidates.size(), 1u);

    const QImage before = render(scene);
    scene.setQuantityLayer(layer.value(), MapQuantity::Temperature);
    ASSERT_TRUE(scene.quantityLayer());
    const QImage with = render(scene);
    const QString dir = qEnvironmentVariable("WAYMARK_SCREENSHOT_DIR");
    if (!dir.isEmpty())
        with.save(QDir(dir).filePath(QStringLiteral("quantity-layer.png")));
    // Along the path, away from the annotations, the map turns from grey to colour.
    QPoint at;
    for (const StampedPose& pose : route.value().path.samples()) {
        const Eigen::Vector3d& q = pose.position;
        bool clear = true;
        for (const Poi* poi : doc.project().poisOnMap(QStringLiteral("entrance")))
            clear = clear && std::hypot(q.x() - poi->pose.x, q.y() - poi->pose.y) > 3.0;
        for (const SwitchingNode* node : doc.project().switchingNodesOnMap(QStringLiteral("entrance"))) {
            const Pose2D p = node->placements.value(QStringLiteral("entrance"));
            clear = clear && std::hypot(q.x() - p.x, q.y() - p.y) > 3.0;
        }
        if (clear) {
            at = (scene.toScene({q.x(), q.y()}) - scene.sceneRect().topLeft()).toPoint();
            break;
        }
    }
    ASSERT_FALSE(at.isNull());
    EXPECT_FALSE(coloured(before.pixel(at)));
    EXPECT_TRUE(coloured(with.pixel(at)));
    // The elevator candidate's ring, 20 px around its place (the switching node's tag is in the middle).
    const ElevatorCandidate& c = layer.value().candidates.front();
    const QPointF centre = scene.toScene({c.x, c.y}) - scene.sceneRect().topLeft();
    int magenta = 0;
    for (int degrees = 0; degrees < 360; degrees += 15) {
        const double a = degrees * M_PI / 180;
        const QRgb px = with.pixel((centre + 20 * QPointF(std::cos(a), std::sin(a))).toPoint());
        magenta += qRed(px) > 180 && qGreen(px) < 90 && qBlue(px) > 100;
    }
    EXPECT_GT(magenta, 12); // most of the ring shows
    EXPECT_EQ(scene.quantityLayer()->layer().candidates.size(), 1u);

    // Opacity 0 leaves the grid as it was there; hidden, the layer is gone; cleared, it is deleted.
    scene.setQuantityLayerOpacity(0.0);
    EXPECT_FALSE(coloured(render(scene).pixel(at)));
    scene.setQuantityLayerOpacity(0.8);
    scene.setQuantityLayerVisible(false);
    EXPECT_FALSE(coloured(render(scene).pixel(at)));
    scene.setQuantityLayerVisible(true);
    EXPECT_TRUE(coloured(render(scene).pixel(at)));
    scene.clearQuantityLayer();
    EXPECT_EQ(scene.quantityLayer(), nullptr);
    EXPECT_FALSE(coloured(render(scene).pixel(at)));
}
