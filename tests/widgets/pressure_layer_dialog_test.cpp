// The Pressure Map dialog of the map editor: files in, the layer on the scene, problems shown.
#include "widgets/map_editor/map_scene.h"
#include "widgets/map_editor/pressure_layer_dialog.h"
#include "widgets/map_editor/quantity_layer_item.h"

#include "io/pressure_log.h"
#include "io/pressure_trajectory.h"
#include "io/project_file.h"
#include "sim/route_run.h"

#include "support/test_files.h"

#include <QLabel>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace waymark;

TEST(PressureLayerDialog, PutsTheMapOfALogAndAPathOnTheScene) {
    const QString projectPath = test::sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark"));
    auto project = readProjectFile(projectPath);
    ASSERT_TRUE(project);
    ASSERT_TRUE(loadProjectMaps(project.value(), projectPath).empty());
    auto route =
        sim::simulateRouteRun(project.value(), QStringLiteral("entrance"), sim::PressureSimOptions{});
    ASSERT_TRUE(route);
    QTemporaryDir dir;
    const QString log = dir.filePath(QStringLiteral("route.csv"));
    const QString path = dir.filePath(QStringLiteral("route.txt"));
    ASSERT_FALSE(writePressureLog(log, route.value().run.log));
    ASSERT_FALSE(writePressureTrajectory(path, route.value().path));

    Document doc{std::move(project).value(), QString()};
    SelectionModel selection;
    MapScene scene(&doc, &selection, QStringLiteral("entrance"));
    PressureLayerDialog dialog(&scene);
    // A path that cannot be read: the dialog says so, the scene keeps no layer.
    test::writeFile(dir.filePath(QStringLiteral("bad.txt")), "0 1 2\n");
    const Status bad = dialog.load(log, dir.filePath(QStringLiteral("bad.txt")), {}, MapQuantity::Pressure);
    ASSERT_TRUE(bad);
    EXPECT_EQ(bad->location, QStringLiteral("line 1"));
    EXPECT_EQ(scene.quantityLayer(), nullptr);
    bool shown = false;
    for (const QLabel* label : dialog.findChildren<QLabel*>())
        shown |= label->text().contains(QStringLiteral("bad.txt: line 1"));
    EXPECT_TRUE(shown);

    ASSERT_FALSE(dialog.load(log, path, {}, MapQuantity::Temperature));
    ASSERT_TRUE(scene.quantityLayer());
    EXPECT_EQ(scene.quantityLayer()->quantity(), MapQuantity::Temperature);
    EXPECT_EQ(scene.quantityLayer()->layer().candidates.size(), 1u);
    EXPECT_DOUBLE_EQ(scene.quantityLayer()->layerOpacity(), 0.8);
    EXPECT_GT(dialog.layer()->grid.cellsWithValue, 100u);
}
