// The main window's file handling: open, save, reopen, recover after a crash, refuse broken input.
#include "gui_test_helpers.h"

#include "app/gui/annotations_dock.h"
#include "app/gui/autosaver.h"
#include "app/gui/project_session.h"
#include "support/test_files.h"
#include "widgets/map_editor/map_scene.h"

#include <QFile>
#include <QListWidget>
#include <QTableView>
#include <QTest>

#include <gtest/gtest.h>

using namespace waymark;
using namespace waymark::test;

namespace {

void expectSameAnnotations(const Project& a, const Project& b) {
    EXPECT_EQ(a.floors, b.floors);
    EXPECT_EQ(a.pois, b.pois);
    EXPECT_EQ(a.switchingNodes, b.switchingNodes);
    EXPECT_EQ(a.connectors, b.connectors);
    ASSERT_EQ(a.maps.size(), b.maps.size());
    for (std::size_t i = 0; i < a.maps.size(); ++i) {
        EXPECT_EQ(a.maps[i].id, b.maps[i].id);
        EXPECT_EQ(a.maps[i].floorId, b.maps[i].floorId);
        ASSERT_TRUE(a.maps[i].grid && b.maps[i].grid);
        EXPECT_EQ(*a.maps[i].grid, *b.maps[i].grid);
    }
}

Poi newPoi(Document& doc, const char* name) {
    Poi poi;
    poi.id = doc.newId(ObjectKind::Poi);
    poi.name = QString::fromUtf8(name);
    poi.mapId = QStringLiteral("icu");
    poi.pose = {1.5, 2.5, 0.25};
    return poi;
}

} // namespace

TEST(MainWindow, OpensTheDemoAndShowsAMap) {
    RecordedPrompts prompts;
    auto window = makeWindow(prompts);
    DemoCopy demo;
    ASSERT_TRUE(window->openProject(demo.projectPath()));
    ASSERT_TRUE(window->mapScene());
    EXPECT_EQ(window->mapScene()->map()->floorId, QStringLiteral("ground")); // the lowest floor first
    EXPECT_TRUE(window->windowTitle().startsWith(QStringLiteral("bispebjerg.waymark")));
    EXPECT_FALSE(window->isWindowModified());
    EXPECT_EQ(window->annotationsDock()->table()->model()->rowCount(), 14 + 15); // POIs + placements
    EXPECT_TRUE(prompts.errors.isEmpty());
}

TEST(MainWindow, SaveCloseReopenGivesTheSameProject) {
    RecordedPrompts prompts;
    DemoCopy demo;
    Project saved;
    {
        auto window = makeWindow(prompts);
        ASSERT_TRUE(window->openProject(demo.projectPath()));
        window->document()->addPoi(newPoi(*window->document(), "Blood bank"));
        window->document()->setProperty(ObjectKind::Poi, QStringLiteral("poi-1"), Property::Name,
                                        QStringLiteral("ICU Station"));
        EXPECT_TRUE(window->isWindowModified());
        const QString copy = demo.dir() + QStringLiteral("/elsewhere/copy.waymark");
        QDir().mkpath(demo.dir() + QStringLiteral("/elsewhere"));
        ASSERT_TRUE(window->saveAs(copy));
        EXPECT_FALSE(window->isWindowModified());
        EXPECT_TRUE(window->windowTitle().startsWith(QStringLiteral("copy.waymark")));
        saved = window->document()->project();
        window->close();
        EXPECT_EQ(prompts.saveQuestions, 0);
    }
    auto reopened = makeWindow(prompts);
    ASSERT_TRUE(reopened->openProject(demo.dir() + QStringLiteral("/elsewhere/copy.waymark")));
    expectSameAnnotations(reopened->document()->project(), saved);
    EXPECT_TRUE(reopened->document()->project().poiByName(QStringLiteral("Blood bank")));
}

TEST(MainWindow, ClosingWithUnsavedChangesAsks) {
    RecordedPrompts prompts;
    DemoCopy demo;
    auto window = makeWindow(prompts);
    ASSERT_TRUE(window->openProject(demo.projectPath()));
    window->document()->addPoi(newPoi(*window->document(), "Lab"));
    prompts.save = UserPrompts::Answer::Cancel;
    window->close();
    EXPECT_EQ(prompts.saveQuestions, 1);
    EXPECT_TRUE(window->isVisible());
    prompts.save = UserPrompts::Answer::Yes;
    window->close();
    EXPECT_FALSE(window->isVisible());
    auto project = readFile(demo.projectPath());
    EXPECT_TRUE(project.contains("\"Lab\""));
}

TEST(MainWindow, ABrokenProjectShowsOneErrorAndKeepsWhatWasOpen) {
    RecordedPrompts prompts;
    DemoCopy demo;
    auto window = makeWindow(prompts);
    ASSERT_TRUE(window->openProject(demo.projectPath()));
    window->document()->addPoi(newPoi(*window->document(), "Unsaved"));
    prompts.save = UserPrompts::Answer::No;
    Document* before = window->document();
    writeFile(demo.dir() + QStringLiteral("/broken.waymark"),
              R"({"format": "waymark-project", "version": 1, "pois": 3})");
    EXPECT_FALSE(window->openProject(demo.dir() + QStringLiteral("/broken.waymark")));
    ASSERT_EQ(prompts.errors.size(), 1);
    EXPECT_TRUE(prompts.errors[0].contains(QStringLiteral("broken.waymark")));
    EXPECT_TRUE(prompts.errors[0].contains(QStringLiteral("field pois")));
    EXPECT_EQ(window->document(), before);
    EXPECT_TRUE(window->document()->project().poiByName(QStringLiteral("Unsaved")));

    writeFile(demo.dir() + QStringLiteral("/newer.waymark"),
              R"({"format": "waymark-project", "version": 42})");
    EXPECT_FALSE(window->openProject(demo.dir() + QStringLiteral("/newer.waymark")));
    EXPECT_TRUE(prompts.errors.last().contains(QStringLiteral("newer Waymark")));
}

TEST(MainWindow, AMissingMapOpensWithAWarningAndSurvivesSaving) {
    RecordedPrompts prompts;
    DemoCopy demo;
    QFile::remove(demo.dir() + QStringLiteral("/maps/offices.pgm"));
    auto window = makeWindow(prompts);
    ASSERT_TRUE(window->openProject(demo.projectPath()));
    ASSERT_EQ(prompts.warnings.size(), 1);
    EXPECT_TRUE(prompts.warnings[0].contains(QStringLiteral("offices")));
    window->openMap(QStringLiteral("offices"));
    ASSERT_TRUE(window->mapScene());
    EXPECT_FALSE(window->mapScene()->gridLayer());
    window->document()->addPoi(newPoi(*window->document(), "Lab"));
    ASSERT_TRUE(window->save());
    EXPECT_TRUE(readFile(demo.projectPath()).contains("maps/offices.yaml"));
}

TEST(MainWindow, RecoversAnAutosaveAfterACrash) {
    RecordedPrompts prompts;
    DemoCopy demo;
    {
        auto window = makeWindow(prompts);
        ASSERT_TRUE(window->openProject(demo.projectPath()));
        window->document()->addPoi(newPoi(*window->document(), "Recovered POI"));
        ASSERT_TRUE(window->autosaver()->saveNow());
        EXPECT_FALSE(window->autosaver()->saveNow()); // nothing new since
        ASSERT_TRUE(QFile::exists(autosavePath(demo.projectPath())));
        // A crash: the window goes without closing, the autosave stays.
        window->setPrompts(prompts.prompts());
        window.release()->deleteLater();
    }
    auto window = makeWindow(prompts);
    prompts.recover = UserPrompts::Answer::Yes;
    ASSERT_TRUE(window->openProject(demo.projectPath()));
    EXPECT_EQ(prompts.recoverQuestions, 1);
    EXPECT_TRUE(window->document()->project().poiByName(QStringLiteral("Recovered POI")));
    EXPECT_TRUE(window->document()->isModified());
    EXPECT_EQ(window->document()->filePath(), QFileInfo(demo.projectPath()).absoluteFilePath());
    ASSERT_TRUE(window->save());
    EXPECT_FALSE(QFile::exists(autosavePath(demo.projectPath())));
    EXPECT_TRUE(readFile(demo.projectPath()).contains("Recovered POI"));
}

TEST(MainWindow, DiscardingTheAutosaveOpensTheSavedFile) {
    RecordedPrompts prompts;
    DemoCopy demo;
    writeFile(autosavePath(demo.projectPath()),
              readFile(demo.projectPath()).replace("Waiting Room", "Autosaved name"));
    auto window = makeWindow(prompts);
    prompts.recover = UserPrompts::Answer::No;
    ASSERT_TRUE(window->openProject(demo.projectPath()));
    EXPECT_TRUE(window->document()->project().poiByName(QStringLiteral("Waiting Room")));
    EXPECT_FALSE(QFile::exists(autosavePath(demo.projectPath())));
}

TEST(MainWindow, ImportAMap) {
    RecordedPrompts prompts;
    DemoCopy demo;
    auto window = makeWindow(prompts);
    ASSERT_TRUE(window->openProject(demo.projectPath()));
    prompts.chosenFile = dataPath(QStringLiteral("maps/nav2/depot.yaml"));
    window->setPrompts(prompts.prompts());
    QMetaObject::invokeMethod(window.get(), [&] {
        for (QAction* a : window->findChildren<QAction*>())
            if (a->text() == QStringLiteral("&Import Map…"))
                a->trigger();
    });
    const LocalMap* depot = window->document()->project().find<LocalMap>(QStringLiteral("depot"));
    ASSERT_TRUE(depot);
    EXPECT_EQ(window->mapScene()->mapId(), QStringLiteral("depot"));
    EXPECT_EQ(depot->grid->width(), 604);
    ASSERT_TRUE(window->save());
    EXPECT_TRUE(readFile(demo.projectPath()).contains("data/maps/nav2/depot.yaml")); // stored relative
    window->document()->undoStack()->undo();
    EXPECT_FALSE(window->document()->project().find<LocalMap>(QStringLiteral("depot")));
}

TEST(MainWindow, ProblemsAreListedAndJumpable) {
    RecordedPrompts prompts;
    DemoCopy demo;
    auto window = makeWindow(prompts);
    ASSERT_TRUE(window->openProject(demo.projectPath()));
    window->document()->setProperty(ObjectKind::Poi, QStringLiteral("poi-2"), Property::Name,
                                    QStringLiteral("Waiting Room"));
    window->annotationsDock()->checkNow();
    QListWidget* problems = window->annotationsDock()->problems();
    ASSERT_GE(problems->count(), 1);
    EXPECT_TRUE(problems->item(0)->text().contains(QStringLiteral("same name")));
    // The second POI of that name is the one flagged: the original Waiting Room.
    Q_EMIT problems->itemDoubleClicked(problems->item(0));
    EXPECT_EQ(window->mapScene()->mapId(), QStringLiteral("waiting"));
    EXPECT_TRUE(window->selection()->isSelected({ObjectKind::Poi, QStringLiteral("poi-4")}));
}
