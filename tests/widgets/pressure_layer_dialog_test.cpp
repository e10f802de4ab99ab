// The Pressure Map dialog of the map editor: files in, the layer on the scene, problems shown.
#include "widgets/map_editor/map_scene.h"
#include "widgets/map_editor/pressure_layer_dialog.h"
#include "widgets/map_editor/quantity_layer_item.h"

#include "io/pressure_log.h"
#include "io/project_file.h"
#include "io/tum_trajectory.h"
#include "sim/route_run.h"

#include "support/test_files.h"

#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QSignalSpy>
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
    ASSERT_FALSE(writeTumTrajectory(path, route.value().path));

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

TEST(PressureLayerDialog, MakesAnElevatorCandidateAConnectorInOneUndoStep) {
    // The demo route run rides Elevator A (sn-11). With Elevator A removed from the project, its
    // candidate becomes an elevator again: sn-11 and a new node on the 1st floor, one undo step.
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
    ASSERT_FALSE(writeTumTrajectory(path, route.value().path));

    Document doc{std::move(project).value(), QString()};
    SelectionModel selection;
    MapScene scene(&doc, &selection, QStringLiteral("entrance"));
    PressureLayerDialog dialog(&scene);
    QSignalSpy changed(&dialog, &PressureLayerDialog::layerChanged);
    ASSERT_FALSE(dialog.load(log, path, {}, MapQuantity::Pressure));
    ASSERT_EQ(changed.count(), 1);
    EXPECT_EQ(changed.front().front().toString(), QStringLiteral("entrance"));

    auto* list = dialog.findChild<QListWidget*>();
    ASSERT_TRUE(list);
    ASSERT_EQ(list->count(), 1);
    QPushButton* make = nullptr;
    for (QPushButton* b : dialog.findChildren<QPushButton*>())
        if (b->text() == QStringLiteral("Make Elevator Connector"))
            make = b;
    ASSERT_TRUE(make);
    EXPECT_FALSE(make->isEnabled()); // until a candidate is chosen

    // Elevator A is there: nothing to add, and the dialog says why.
    list->setCurrentRow(0);
    ASSERT_TRUE(make->isEnabled());
    make->click();
    EXPECT_EQ(doc.undoStack()->count(), 0);
    auto statusSays = [&](const QString& text) {
        for (const QLabel* label : dialog.findChildren<QLabel*>())
            if (label->text().contains(text))
                return true;
        return false;
    };
    EXPECT_TRUE(statusSays(QStringLiteral("Elevator A already stops on 1st floor")));

    ASSERT_TRUE(doc.remove(ObjectKind::Connector, QStringLiteral("elevator-a")));
    const int before = doc.undoStack()->count();
    const std::size_t nodes = doc.project().switchingNodes.size();
    make->click();
    EXPECT_EQ(doc.undoStack()->count(), before + 1);
    ASSERT_EQ(doc.project().connectors.size(), 1u);
    EXPECT_TRUE(doc.project().connectors.front().nodeIds.contains(QStringLiteral("sn-11")));
    EXPECT_EQ(doc.project().switchingNodes.size(), nodes + 1);
    EXPECT_TRUE(statusSays(QStringLiteral("Added Elevator at Elevator lobby, ground floor")));
    doc.undoStack()->undo();
    EXPECT_TRUE(doc.project().connectors.empty());
    EXPECT_EQ(doc.project().switchingNodes.size(), nodes);
}
