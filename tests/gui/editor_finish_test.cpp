// What issue 14 left open: dialog titles cut by the window manager, floor orders with gaps after a floor is
// removed, and the empty map area after a project that would not open.
#include "gui_test_helpers.h"

#include "floor_stack/screenshot.h"
#include "support/test_files.h"

#include "app/gui/maps_floors_dock.h"
#include "io/project_file.h"
#include "widgets/map_editor/map_scene.h"
#include "widgets/map_editor/map_view.h"
#include "widgets/map_editor/tools/tag_id_dialog.h"

#include <QDialog>
#include <QFontMetrics>
#include <QMenuBar>
#include <QPushButton>
#include <QTest>
#include <QTimer>
#include <QToolButton>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <functional>
#include <map>
#include <set>

using namespace waymark;
using namespace waymark::test;

namespace {

/// The title bar a window manager draws: the title in Qt's title bar font, bold as most draw it, beside a
/// window menu icon and three buttons (about 24 px each with their paddings) — 120 px of controls.
int titleBarWidth(const QString& title) {
    QFont font = QApplication::font("QMdiSubWindowTitleBar");
    font.setBold(true);
    return QFontMetrics(font).horizontalAdvance(title) + 120;
}

/// Runs `open` and, for every dialog it shows (modal or not, except those in `ignore`), records the
/// dialog's width by its title once it has been shown a moment, then closes it.
std::map<QString, int> dialogsOpenedBy(const std::function<void()>& open,
                                       const std::set<QWidget*>& ignore = {}) {
    std::map<QString, int> seen;
    std::set<QWidget*> shownOnce;
    QTimer watcher;
    watcher.setInterval(40);
    QObject::connect(&watcher, &QTimer::timeout, [&] {
        for (QWidget* w : QApplication::topLevelWidgets()) {
            auto* dialog = qobject_cast<QDialog*>(w);
            if (!dialog || !dialog->isVisible() || ignore.count(dialog))
                continue;
            if (shownOnce.insert(dialog).second)
                continue; // its own show handling may still be running: look at it on the next tick
            seen[dialog->windowTitle()] = dialog->width();
            dialog->reject();
        }
    });
    watcher.start();
    open();
    QTest::qWait(200); // dialogs that were only shown, not run modally
    watcher.stop();
    return seen;
}

class EditorFinishTest : public ::testing::Test {
protected:
    void SetUp() override {
        window = makeWindow(prompts);
        ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
        ASSERT_TRUE(window->openProject(demo.projectPath()));
        QApplication::processEvents();
    }

    QToolButton* dockButton(const QString& text) const {
        for (auto* b : window->mapsFloorsDock()->findChildren<QToolButton*>())
            if (b->text() == text)
                return b;
        return nullptr;
    }

    DemoCopy demo;
    RecordedPrompts prompts;
    std::unique_ptr<MainWindow> window;
};

/// The orders of a project's floors, sorted.
std::vector<int> ordersOf(const Project& p) {
    std::vector<int> out;
    for (const Floor& f : p.floors)
        out.push_back(f.order);
    std::sort(out.begin(), out.end());
    return out;
}

} // namespace

// Dialog titles were cut ("Simula…obots"). Xvfb has no window manager to draw them, so each dialog the
// window opens is measured against the title bar one would draw.
TEST_F(EditorFinishTest, EveryDialogIsWideEnoughForItsTitle) {
    std::map<QString, int> seen;
    const auto note = [&](const std::map<QString, int>& more) { seen.insert(more.begin(), more.end()); };
    // Every menu item that opens a dialog ("…"), but those that ask for a file (prompts answer them here).
    const std::set<QString> fileChoosers = {QStringLiteral("&Open…"), QStringLiteral("Save &As…"),
                                            QStringLiteral("&Import Map…")};
    std::function<void(QMenu*)> visit = [&](QMenu* menu) {
        for (QAction* a : menu->actions()) {
            if (a->menu())
                visit(a->menu());
            else if (a->text().endsWith(QString::fromUtf8("…")) && !fileChoosers.count(a->text()) &&
                     a->isEnabled())
                note(dialogsOpenedBy([a] { a->trigger(); }));
        }
    };
    for (QAction* a : window->menuBar()->actions())
        if (a->menu())
            visit(a->menu());
    // The MQTT connection, from its dock.
    for (auto* b : window->findChildren<QPushButton*>())
        if (b->text() == QString::fromUtf8("Connect to MQTT broker…"))
            note(dialogsOpenedBy([b] { b->click(); }));
    // Placing a switching node, and Qt's message boxes as the window shows them.
    note(dialogsOpenedBy([&] {
        TagIdDialog::choose(window.get(), window->document()->project(), window->mapScene()->mapId());
    }));
    note(dialogsOpenedBy([&] {
        UserPrompts::interactive().showError(window.get(), QStringLiteral("Cannot open the project"),
                                             QStringLiteral("x.waymark: not a project"));
    }));
    note(dialogsOpenedBy([&] {
        UserPrompts::interactive().askRecover(window.get(), demo.projectPath(), QDateTime::currentDateTime());
    }));
    // Printing doorplates, from the designer.
    QAction* doorplates = nullptr;
    for (QAction* a : window->findChildren<QAction*>())
        if (a->text() == QString::fromUtf8("&Doorplates and Ceiling Markers…"))
            doorplates = a;
    ASSERT_TRUE(doorplates);
    doorplates->trigger();
    QDialog* designer = nullptr;
    for (QWidget* w : QApplication::topLevelWidgets())
        if (w->isVisible() && w->windowTitle() == QStringLiteral("Doorplates and ceiling markers"))
            designer = qobject_cast<QDialog*>(w);
    ASSERT_TRUE(designer);
    for (auto* b : designer->findChildren<QPushButton*>())
        if (b->text() == QString::fromUtf8("Print…"))
            note(dialogsOpenedBy([b] { b->click(); }, {designer}));
    designer->close();

    for (const char* title :
         {"Simulated robots", "Find anything", "Edge-cost schedules", "Annotate from exploration run",
          "Doorplates and ceiling markers", "Floors from a pressure log", "Pressure Map",
          "Connect to an MQTT broker", "Place a switching node", "Cannot open the project",
          "Recover unsaved changes?", "Print doorplates"})
        EXPECT_TRUE(seen.count(QString::fromUtf8(title))) << "not opened: " << title;
    for (const auto& [title, width] : seen)
        EXPECT_GE(width, titleBarWidth(title)) << title.toStdString();
}

// Minor of issue 14: saved floor orders had gaps (0, 1, 4, 5…) after a floor was removed.
TEST_F(EditorFinishTest, RemovingAFloorSavesContiguousOrdersAndUndoGivesThemBack) {
    QToolButton* add = dockButton(QStringLiteral("Add floor"));
    QToolButton* remove = dockButton(QStringLiteral("Remove"));
    ASSERT_TRUE(add && remove);
    for (int i = 0; i < 3; ++i)
        add->click();
    const std::vector<Floor> before = window->document()->project().floors;
    ASSERT_EQ(ordersOf(window->document()->project()), (std::vector<int>{0, 1, 2, 3, 4}));

    // The floor in the middle, picked in the tree as a user does.
    const Floor* middle = window->document()->project().floorsByOrder()[2];
    MapsFloorsTree* tree = window->mapsFloorsDock()->tree();
    QTreeWidgetItem* item = tree->itemFor(ObjectKind::Floor, middle->id);
    ASSERT_TRUE(item);
    tree->clearSelection();
    QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, tree->visualItemRect(item).center());
    remove->click();
    ASSERT_EQ(window->document()->project().floors.size(), 4u);
    ASSERT_TRUE(window->save());

    auto reopened = readProjectFile(demo.projectPath());
    ASSERT_TRUE(reopened);
    EXPECT_EQ(ordersOf(reopened.value()), (std::vector<int>{0, 1, 2, 3}));

    window->document()->undoStack()->undo();
    EXPECT_EQ(window->document()->project().floors, before);
}

// Minor of issue 14: a project that does not open, as the first thing the window does (the command line),
// left a white map area with no word of what to do.
TEST(EditorFinish, AProjectThatDoesNotOpenLeavesAHintNotAWhiteMapArea) {
    RecordedPrompts prompts;
    DemoCopy demo;
    writeFile(demo.dir() + QStringLiteral("/broken.waymark"),
              R"({"format": "waymark-project", "version": 1, "pois": 3})");
    auto window = std::make_unique<MainWindow>();
    window->setPrompts(prompts.prompts());
    EXPECT_FALSE(window->openProject(demo.dir() + QStringLiteral("/broken.waymark")));
    window->resize(1366, 768);
    window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    QApplication::processEvents();
    EXPECT_EQ(prompts.errors.size(), 1);
    const QImage image = window->mapView()->viewport()->grab().toImage();
    test::saveScreenshot(image, QStringLiteral("broken_first_project.png"));
    EXPECT_GT(test::distinctColors(image, 2), 2); // text on a background, not one flat colour
    int light = 0;
    for (int y = 0; y < image.height(); y += 4)
        for (int x = 0; x < image.width(); x += 4)
            light += qGray(image.pixel(x, y)) > 200;
    EXPECT_LT(light, image.width() * image.height() / 16 / 10) << "mostly white";
}
