// The import dialog: a simulated log in, floors out as one undoable step.
#include "screenshot.h"

#include "widgets/floor_stack/floor_import_dialog.h"
#include "widgets/floor_stack/pressure_plot.h"

#include "io/pressure_log.h"
#include "model/document.h"
#include "sim/pressure_simulator.h"

#include <QComboBox>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

using namespace waymark;

TEST(FloorImportDialog, ImportsTheSimulatedSteinmanHallRun) {
    QTemporaryDir dir;
    sim::PressureSimOptions o;
    o.seed = 9;
    o.driftHpaPerDay = 8;
    const sim::SimulatedRun run = sim::simulateSteinmanHall(o);
    const QString log = dir.filePath(QStringLiteral("log.csv"));
    const QString ref = dir.filePath(QStringLiteral("ref.csv"));
    ASSERT_FALSE(writePressureLog(log, run.log, PressureLogFormat::SensorLogger));
    ASSERT_FALSE(writePressureLog(ref, run.reference, PressureLogFormat::SensorLogger));

    Document doc;
    FloorImportDialog dialog(&doc);
    dialog.resize(1100, 900);
    EXPECT_FALSE(dialog.loadLog(dir.filePath(QStringLiteral("missing.csv"))));
    EXPECT_FALSE(dialog.problem().isEmpty());
    ASSERT_TRUE(dialog.loadLog(log));
    ASSERT_TRUE(dialog.loadReference(ref));
    ASSERT_TRUE(dialog.segmentation());
    EXPECT_EQ(dialog.segmentation()->floors.size(), 6u);
    auto* table = dialog.findChild<QTableWidget*>();
    ASSERT_TRUE(table);
    EXPECT_EQ(table->rowCount(), 6);
    table->item(0, 5)->setText(QStringLiteral("6th floor")); // the top row is the highest floor

    dialog.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&dialog));
    test::saveScreenshot(dialog.grab().toImage(), QStringLiteral("floor_import_dialog.png"));

    dialog.accept();
    EXPECT_EQ(dialog.result(), QDialog::Accepted);
    EXPECT_EQ(doc.undoStack()->count(), 1);
    const auto floors = doc.project().floorsByOrder();
    ASSERT_EQ(floors.size(), 6u);
    EXPECT_EQ(floors.back()->name, QStringLiteral("6th floor"));
    EXPECT_NEAR(floors.back()->elevationM, 21.7, 0.5);
    ASSERT_TRUE(doc.project().pressureReference);
    EXPECT_NEAR(doc.project().pressureReference->baselineHpa, run.reference.pressureHpa.front(), 0.5);
    EXPECT_EQ(doc.project().pressureReference->recordedAt, QStringLiteral("2026-03-02T08:00:00Z"));
    doc.undoStack()->undo();
    EXPECT_TRUE(doc.project().floors.empty());
}

TEST(FloorImportDialog, SwitchingToTheThesisRuleReanalyses) {
    QTemporaryDir dir;
    const sim::SimulatedRun run = sim::simulateSteinmanHall({});
    const QString log = dir.filePath(QStringLiteral("log.csv"));
    ASSERT_FALSE(writePressureLog(log, run.log));
    Document doc;
    FloorImportDialog dialog(&doc);
    ASSERT_TRUE(dialog.loadLog(log));
    const double robust = dialog.segmentation()->threshold;
    auto* method = dialog.findChild<QComboBox*>();
    method->setCurrentIndex(method->findData(QStringLiteral("thesis")));
    ASSERT_TRUE(dialog.segmentation());
    EXPECT_EQ(dialog.segmentation()->parameters.method, ThresholdMethod::Thesis);
    EXPECT_DOUBLE_EQ(*dialog.segmentation()->parameters.k, 2.0);
    EXPECT_NE(dialog.segmentation()->threshold, robust);
}

TEST(FloorImportDialog, ShowsTheDefaultMethodWithItsParameters) {
    // The default is the change-point method: the dialog names it (not the thesis's rule) with its k
    // and its 8 s minimum stay, and the phone climb it analyses has its six floors.
    QTemporaryDir dir;
    const sim::SimulatedRun run = sim::simulateClimb(sim::evenBuilding(6, 0.3), 20, 40, sim::phoneOptions(4));
    const QString log = dir.filePath(QStringLiteral("phone.csv"));
    ASSERT_FALSE(writePressureLog(log, run.log, PressureLogFormat::SensorLogger));
    Document doc;
    FloorImportDialog dialog(&doc);
    ASSERT_TRUE(dialog.loadLog(log));
    auto* method = dialog.findChild<QComboBox*>();
    EXPECT_EQ(method->currentData().toString(), QStringLiteral("changepoint"));
    ASSERT_TRUE(dialog.segmentation());
    EXPECT_EQ(dialog.segmentation()->parameters.method, ThresholdMethod::ChangePoint);
    EXPECT_DOUBLE_EQ(*dialog.segmentation()->parameters.k, 4.0);
    EXPECT_DOUBLE_EQ(*dialog.segmentation()->parameters.minPlateauS, 8.0);
    EXPECT_EQ(dialog.segmentation()->floors.size(), 6u);
}
