// The import dialog: a simulated log in, floors out as one undoable step.
#include "screenshot.h"

#include "widgets/floor_stack/floor_import_dialog.h"
#include "widgets/floor_stack/pressure_plot.h"

#include "io/pressure_log.h"
#include "model/document.h"
#include "sim/pressure_simulator.h"

#include <QChartView>
#include <QComboBox>
#include <QGraphicsSimpleTextItem>
#include <QGraphicsTextItem>
#include <QLineEdit>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTest>

#include <gtest/gtest.h>

#include <set>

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

namespace {

/// The log of the thesis's Steinman Hall run, written as a phone app writes it.
QString steinmanLog(const QTemporaryDir& dir, sim::SimulatedRun* run = nullptr) {
    sim::PressureSimOptions o;
    o.seed = 9;
    const sim::SimulatedRun simulated = sim::simulateSteinmanHall(o);
    const QString path = dir.filePath(QStringLiteral("log.csv"));
    EXPECT_FALSE(writePressureLog(path, simulated.log, PressureLogFormat::SensorLogger));
    if (run)
        *run = simulated;
    return path;
}

/// Every text a chart shows: title, axis titles, tick labels, legend.
QStringList chartTexts(const FloorImportDialog& dialog) {
    QStringList texts;
    for (const QChartView* view : dialog.findChildren<QChartView*>())
        for (const QGraphicsItem* item : view->scene()->items()) {
            if (!item->isVisible())
                continue;
            if (const auto* text = dynamic_cast<const QGraphicsTextItem*>(item))
                texts << text->toPlainText();
            else if (const auto* simple = dynamic_cast<const QGraphicsSimpleTextItem*>(item))
                texts << simple->text();
        }
    texts.removeAll(QString());
    return texts;
}

} // namespace

// Issue 14, fault 5: a path typed into the field is read, as one picked with Browse is.
TEST(FloorImportDialog, ReadsATypedPath) {
    QTemporaryDir dir;
    const QString log = steinmanLog(dir);
    Document doc;
    FloorImportDialog dialog(&doc);
    dialog.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&dialog));
    auto* path = dialog.findChildren<QLineEdit*>().first();
    path->setFocus();
    QTest::keyClicks(path, log);
    QTest::keyClick(path, Qt::Key_Return);
    ASSERT_TRUE(dialog.segmentation()) << dialog.problem().toStdString();
    EXPECT_EQ(dialog.segmentation()->floors.size(), 6u);
}

// Fault 5: at the size the dialog opens with, no title, axis title or label of either chart is cut.
TEST(FloorImportDialog, ChartTextsAreReadableAtTheDefaultSize) {
    QTemporaryDir dir;
    const QString log = steinmanLog(dir);
    Document doc;
    FloorImportDialog dialog(&doc);
    dialog.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&dialog));
    ASSERT_TRUE(dialog.loadLog(log));
    QTest::qWait(50);
    test::saveScreenshot(dialog.grab().toImage(), QStringLiteral("floor_import_dialog_default_size.png"));
    const QStringList texts = chartTexts(dialog);
    for (const QString& expected :
         {QStringLiteral("Pressure"),
          QStringLiteral("ΔP of the smoothed pressure, and the threshold (dashed)"),
          QStringLiteral("time (min)"), QStringLiteral("hPa"), QStringLiteral("Pa per sample")})
        EXPECT_TRUE(texts.contains(expected))
            << expected.toStdString() << " in " << texts.join(" | ").toStdString();
    for (const QString& t : texts)
        EXPECT_FALSE(t.contains(QChar(0x2026)) || t.contains(QStringLiteral("..."))) << t.toStdString();
}

// Fault 5: detected floors at the elevations of the project's floors are those floors, names kept;
// accepting updates them instead of adding duplicates.
TEST(FloorImportDialog, DetectedFloorsMatchTheProjectsFloorsByElevation) {
    QTemporaryDir dir;
    sim::SimulatedRun run;
    const QString log = steinmanLog(dir, &run);
    Project project;
    int order = 0;
    for (int number = 1; number <= 6; ++number) {
        const sim::SimulatedFloor& truth = run.building.floors[std::size_t(sim::steinmanFloorIndex(number))];
        project.floors.push_back(
            Floor{QStringLiteral("f%1").arg(number),
                  number == 1 ? QStringLiteral("Ground floor") : QStringLiteral("Floor %1").arg(number),
                  order++, truth.elevationM, std::nullopt});
    }
    Document doc(project, QString());
    FloorImportDialog dialog(&doc);
    ASSERT_TRUE(dialog.loadLog(log));
    auto* table = dialog.findChild<QTableWidget*>();
    ASSERT_EQ(table->rowCount(), 6);
    for (int row = 0; row < 6; ++row) {
        const int number = 6 - row; // the highest floor on top
        const auto* target = qobject_cast<QComboBox*>(table->cellWidget(row, 4));
        EXPECT_EQ(target->currentData().toString(), QStringLiteral("f%1").arg(number)) << row;
        EXPECT_EQ(table->item(row, 5)->text(), project.floors[std::size_t(number - 1)].name) << row;
    }
    dialog.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&dialog));
    QTest::qWait(50);
    test::saveScreenshot(dialog.grab().toImage(), QStringLiteral("floors_from_pressure_matched.png"));
    dialog.accept();
    ASSERT_EQ(doc.project().floors.size(), 6u);
    EXPECT_EQ(doc.project().find<Floor>(QStringLiteral("f1"))->name, QStringLiteral("Ground floor"));
    EXPECT_TRUE(doc.project().find<Floor>(QStringLiteral("f4"))->meanPressureHpa);
}

// Fault 5: pointing a detected floor at a project floor takes that floor's name, not "Level n".
TEST(FloorImportDialog, ChoosingAProjectFloorKeepsItsName) {
    QTemporaryDir dir;
    const QString log = steinmanLog(dir);
    Project project;
    project.floors = {Floor{QStringLiteral("ground"), QStringLiteral("Ground floor"), 0, 0.0, std::nullopt},
                      Floor{QStringLiteral("roof"), QStringLiteral("Roof plant"), 1, 60.0, std::nullopt}};
    Document doc(project, QString());
    FloorImportDialog dialog(&doc);
    ASSERT_TRUE(dialog.loadLog(log));
    auto* table = dialog.findChild<QTableWidget*>();
    ASSERT_EQ(table->rowCount(), 6);
    // The lowest detected floor is the ground floor already; the top one is pointed at the roof by hand.
    EXPECT_EQ(table->item(5, 5)->text(), QStringLiteral("Ground floor"));
    auto* top = qobject_cast<QComboBox*>(table->cellWidget(0, 4));
    EXPECT_EQ(top->currentData().toString(), QString());
    top->setCurrentIndex(top->findData(QStringLiteral("roof")));
    Q_EMIT top->activated(top->currentIndex());
    EXPECT_EQ(table->item(0, 5)->text(), QStringLiteral("Roof plant"));
    dialog.accept();
    EXPECT_EQ(doc.project().floors.size(), 6u); // 4 new, 2 updated
    EXPECT_EQ(doc.project().find<Floor>(QStringLiteral("ground"))->name, QStringLiteral("Ground floor"));
    EXPECT_EQ(doc.project().find<Floor>(QStringLiteral("roof"))->name, QStringLiteral("Roof plant"));
    // Every floor has an order of its own.
    std::set<int> orders;
    for (const Floor& f : doc.project().floors)
        orders.insert(f.order);
    EXPECT_EQ(orders.size(), 6u);
}
