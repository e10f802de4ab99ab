// Project → Annotate from Exploration Run…: a simulated run of the ICU scanned in the background, the
// findings on the map and in the table, one left out, the rest applied as one undo step.
#include "gui_test_helpers.h"

#include "app/gui/annotate_run_dialog.h"
#include "app/gui/main_window.h"
#include "support/test_files.h"
#include "widgets/map_editor/exploration_overlay_item.h"
#include "widgets/map_editor/map_scene.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QUndoStack>

#include <gtest/gtest.h>

using namespace waymark;

namespace {

QString simulateIcuRun(const QTemporaryDir& dir) {
    const QString out = dir.filePath(QStringLiteral("run"));
    QProcess sim;
    sim.start(QStringLiteral(WAYMARK_EXPLORE_SIM),
              {QStringLiteral("--project"),
               test::sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark")), QStringLiteral("--map"),
               QStringLiteral("icu"), QStringLiteral("--out"), out, QStringLiteral("--seed"),
               QStringLiteral("5"), QStringLiteral("--resolution"), QStringLiteral("1280x800"),
               QStringLiteral("--payload"), QStringLiteral("compact"), QStringLiteral("--fps"),
               QStringLiteral("4")});
    EXPECT_TRUE(sim.waitForFinished(240000));
    EXPECT_EQ(sim.exitCode(), 0) << sim.readAllStandardError().toStdString();
    return out;
}

/// Screenshots for people to look at, when asked for (WAYMARK_SCREENSHOT_DIR).
void screenshotIfAsked(QWidget* widget, const QString& name) {
    const QString dir = qEnvironmentVariable("WAYMARK_SCREENSHOT_DIR");
    if (!dir.isEmpty())
        widget->grab().save(dir + QLatin1Char('/') + name);
}

} // namespace

TEST(AnnotateRunDialog, ScansShowsTheFindingsAndAppliesTheAcceptedOnesAsOneStep) {
    QTemporaryDir dir;
    const QString run = simulateIcuRun(dir);
    test::RecordedPrompts prompts;
    test::DemoCopy demo;
    auto window = test::makeWindow(prompts);
    ASSERT_TRUE(window->openProject(demo.projectPath()));
    // The ICU's POIs removed (one undo step each, then the stack is cleared so that only the
    // annotation's step counts).
    std::vector<std::pair<ObjectKind, QString>> icuPois;
    for (const Poi& p : window->document()->project().pois)
        if (p.mapId == QLatin1String("icu"))
            icuPois.emplace_back(ObjectKind::Poi, p.id);
    ASSERT_FALSE(icuPois.empty());
    window->document()->removeAll(icuPois);
    window->document()->undoStack()->clear();
    window->openMap(QStringLiteral("icu"));

    auto* dialog = new AnnotateRunDialog(window.get());
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->show();
    QSignalSpy finished(dialog, &AnnotateRunDialog::scanFinished);
    dialog->scan(run, QStringLiteral("icu"));
    EXPECT_TRUE(dialog->isScanning());
    ASSERT_TRUE(finished.wait(120000));
    ASSERT_TRUE(finished.first().first().toBool());

    const auto& plans = dialog->plans();
    int created = 0;
    for (const PlannedAnnotation& p : plans)
        created += p.action == AnnotationAction::Created && p.objectKind == ObjectKind::Poi ? 1 : 0;
    EXPECT_GE(created, 1);
    EXPECT_EQ(dialog->table()->rowCount(), int(plans.size()));
    // On the map: the path, rays and one marker per finding.
    ASSERT_TRUE(dialog->overlayItem());
    EXPECT_EQ(dialog->overlayItem()->scene(), window->mapScene());
    EXPECT_EQ(dialog->overlayItem()->overlay().codes.size(), plans.size());
    EXPECT_GT(dialog->overlayItem()->overlay().path.size(), 10);
    EXPECT_FALSE(dialog->overlayItem()->overlay().rays.empty());
    screenshotIfAsked(window.get(), QStringLiteral("annotate-run-map.png"));
    screenshotIfAsked(dialog, QStringLiteral("annotate-run-dialog.png"));

    // The first created POI is left out.
    int leftOut = -1;
    for (int row = 0; row < int(plans.size()) && leftOut < 0; ++row)
        if (plans[std::size_t(row)].action == AnnotationAction::Created &&
            plans[std::size_t(row)].objectKind == ObjectKind::Poi)
            leftOut = row;
    dialog->setAccepted(leftOut, false);
    EXPECT_FALSE(dialog->plans()[std::size_t(leftOut)].accepted);
    EXPECT_FALSE(dialog->overlayItem()->overlay().codes[std::size_t(leftOut)].accepted);
    const QString leftOutId = plans[std::size_t(leftOut)].objectId;

    const int changed = dialog->apply();
    EXPECT_GE(changed, created - 1);
    EXPECT_EQ(window->document()->undoStack()->count(), 1);
    EXPECT_FALSE(window->document()->project().find<Poi>(leftOutId));
    int icuNow = 0;
    for (const Poi& p : window->document()->project().pois)
        icuNow += p.mapId == QLatin1String("icu") ? 1 : 0;
    EXPECT_EQ(icuNow, created - 1);
    window->document()->undoStack()->undo();
    icuNow = 0;
    for (const Poi& p : window->document()->project().pois)
        icuNow += p.mapId == QLatin1String("icu") ? 1 : 0;
    EXPECT_EQ(icuNow, 0);

    // Closing the dialog takes its overlay off the map.
    dialog->close();
    QCoreApplication::processEvents();
    bool overlayLeft = false;
    for (QGraphicsItem* item : window->mapScene()->items())
        overlayLeft = overlayLeft || dynamic_cast<ExplorationOverlayItem*>(item);
    EXPECT_FALSE(overlayLeft);
}

TEST(AnnotateRunDialog, ABrokenRunSaysWhyAndChangesNothing) {
    QTemporaryDir dir;
    test::writeFile(dir.filePath(QStringLiteral("camera.yaml")), "nonsense: [\n");
    test::RecordedPrompts prompts;
    test::DemoCopy demo;
    auto window = test::makeWindow(prompts);
    ASSERT_TRUE(window->openProject(demo.projectPath()));
    auto* dialog = new AnnotateRunDialog(window.get());
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    QSignalSpy finished(dialog, &AnnotateRunDialog::scanFinished);
    dialog->scan(dir.path(), QStringLiteral("icu"));
    ASSERT_TRUE(finished.wait(30000));
    EXPECT_FALSE(finished.first().first().toBool());
    EXPECT_TRUE(dialog->plans().empty());
    EXPECT_EQ(window->document()->undoStack()->count(), 0);
    dialog->close();
}
