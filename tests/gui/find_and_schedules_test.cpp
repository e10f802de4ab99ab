// "Find anything" and the schedule editor of issue 14, driven through the window as a user does.
#include "gui_test_helpers.h"

#include "app/gui/find_dialog.h"
#include "app/gui/properties_dock.h"
#include "app/gui/schedule_editor.h"
#include "widgets/map_editor/map_scene.h"
#include "widgets/map_editor/map_view.h"
#include "widgets/map_editor/route_panel.h"

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QListWidget>
#include <QTableWidget>
#include <QTest>
#include <QTimeEdit>
#include <QTreeWidget>

#include <gtest/gtest.h>

using namespace waymark;
using namespace waymark::test;

namespace {

class FindAndSchedulesTest : public ::testing::Test {
protected:
    void SetUp() override {
        window = makeWindow(prompts);
        ASSERT_TRUE(window->openProject(demo.projectPath()));
        QApplication::processEvents();
    }
    const Project& project() const { return window->document()->project(); }

    DemoCopy demo;
    RecordedPrompts prompts;
    std::unique_ptr<MainWindow> window;
};

QTreeWidgetItem* findItem(QTreeWidgetItem* root, const QString& text) {
    if (root->text(0) == text)
        return root;
    for (int i = 0; i < root->childCount(); ++i)
        if (QTreeWidgetItem* hit = findItem(root->child(i), text))
            return hit;
    return nullptr;
}

} // namespace

TEST_F(FindAndSchedulesTest, CtrlKFindsARoomAndEnterJumpsToIt) {
    window->openMap(QStringLiteral("entrance"));
    window->mapView()->setFocus();
    QTest::keyClick(window->mapView(), Qt::Key_K, Qt::ControlModifier);
    auto* find = window->findChild<FindDialog*>();
    ASSERT_TRUE(find);
    ASSERT_TRUE(find->isVisible());
    QTest::keyClicks(find->query(), QStringLiteral("60.1.46")); // a room number
    ASSERT_GE(find->results()->count(), 1);
    EXPECT_TRUE(find->results()->item(0)->text().startsWith(QStringLiteral("Mammography Reception")));
    QTest::keyClick(find->query(), Qt::Key_Return);
    const Poi* target = project().poiByName(QStringLiteral("Mammography Reception"));
    EXPECT_FALSE(find->isVisible());
    EXPECT_EQ(window->mapScene()->mapId(), target->mapId);
    EXPECT_TRUE(window->selection()->isSelected({ObjectKind::Poi, target->id}));

    // By department, and a map by name.
    window->showFind();
    QTest::keyClicks(find->query(), QStringLiteral("biochem"));
    ASSERT_EQ(find->results()->count(), 1);
    EXPECT_TRUE(find->results()->item(0)->text().startsWith(QStringLiteral("Clinical Laboratory")));
    find->query()->clear();
    QTest::keyClicks(find->query(), QStringLiteral("supply tun"));
    ASSERT_GE(find->results()->count(), 1);
    EXPECT_TRUE(find->results()->item(0)->text().startsWith(QStringLiteral("Supply Tunnel")));
    QTest::keyClick(find->query(), Qt::Key_Return);
    EXPECT_EQ(window->mapScene()->mapId(), QStringLiteral("tunnel"));
}

TEST_F(FindAndSchedulesTest, TheDirectoryListsFloorsDepartmentsAndRooms) {
    FindDialog* find = window->showFind();
    QTreeWidget* directory = find->directory();
    ASSERT_EQ(directory->topLevelItemCount(), 1);
    QTreeWidgetItem* building = directory->topLevelItem(0);
    EXPECT_EQ(building->text(0), project().name);
    ASSERT_GE(building->childCount(), 2);
    EXPECT_EQ(building->child(0)->text(0), QStringLiteral("1st floor")); // the top floor first
    QTreeWidgetItem* radiology = findItem(building->child(0), QStringLiteral("Radiology"));
    ASSERT_TRUE(radiology);
    ASSERT_EQ(radiology->childCount(), 1);
    EXPECT_EQ(radiology->child(0)->text(0), QStringLiteral("60.1.46 · Mammography Reception"));
    Q_EMIT directory->itemActivated(radiology->child(0), 0);
    EXPECT_TRUE(window->selection()->isSelected(
        {ObjectKind::Poi, project().poiByName(QStringLiteral("Mammography Reception"))->id}));
}

TEST_F(FindAndSchedulesTest, EditAScheduleUndoItAndSeeItOnTheRoute) {
    ScheduleEditor* editor = window->showSchedules();
    ASSERT_EQ(editor->schedules()->count(), 1);
    EXPECT_EQ(editor->currentId(), QStringLiteral("tunnel-rush"));
    QTableWidget* windows = editor->windows();
    ASSERT_EQ(windows->rowCount(), 1);
    // The window as the file has it: weekdays 9–10 h, ×3.
    for (int day = 0; day < 7; ++day)
        EXPECT_EQ(windows->item(0, ScheduleEditor::FirstDay + day)->checkState(),
                  day < 5 ? Qt::Checked : Qt::Unchecked);
    auto* multiplier = qobject_cast<QDoubleSpinBox*>(windows->cellWidget(0, ScheduleEditor::Multiplier));
    ASSERT_TRUE(multiplier);
    EXPECT_EQ(multiplier->value(), 3.0);

    // The route from the entrance to the goods reception at Tue 09:30 goes round by the corridor...
    RoutePanel* route = window->routePanel();
    route->setStart(project().poiByName(QStringLiteral("Main Entrance"))->id);
    route->setGoal(project().poiByName(QStringLiteral("Goods Reception"))->id);
    route->setDeparture(weekTime(2, 9, 30));
    const auto mapsOf = [&] {
        QStringList maps;
        for (const RouteLeg& leg : route->route()->legs)
            maps << leg.mapId;
        return maps;
    };
    ASSERT_TRUE(route->route());
    EXPECT_FALSE(mapsOf().contains(QStringLiteral("tunnel")));
    // ... until the rush is made mild: then through the tunnel, its leg showing the multiplier.
    const int steps = window->document()->undoStack()->count();
    multiplier->setValue(1.5);
    multiplier->setValue(1.01); // one step while it is dragged
    QApplication::processEvents();
    EXPECT_EQ(window->document()->undoStack()->count(), steps + 1);
    EXPECT_EQ(project().schedule(QStringLiteral("tunnel-rush"))->windows[0].multiplier, 1.01);
    ASSERT_TRUE(route->route());
    EXPECT_TRUE(mapsOf().contains(QStringLiteral("tunnel")));
    auto* legs = route->findChild<QTreeWidget*>();
    bool shown = false;
    for (int i = 0; i < legs->topLevelItemCount(); ++i)
        shown |= legs->topLevelItem(i)->text(4).contains(QStringLiteral("(×1.01)"));
    EXPECT_TRUE(shown);

    // Undo brings ×3 back, in the editor as in the project.
    window->document()->undoStack()->undo();
    QApplication::processEvents();
    EXPECT_EQ(project().schedule(QStringLiteral("tunnel-rush"))->windows[0].multiplier, 3.0);
    multiplier = qobject_cast<QDoubleSpinBox*>(editor->windows()->cellWidget(0, ScheduleEditor::Multiplier));
    EXPECT_EQ(multiplier->value(), 3.0);
    EXPECT_FALSE(mapsOf().contains(QStringLiteral("tunnel")));
}

TEST_F(FindAndSchedulesTest, AssignAScheduleInTheEditorAndInProperties) {
    ScheduleEditor* editor = window->showSchedules();
    const QString id = editor->addSchedule();
    QApplication::processEvents();
    EXPECT_EQ(editor->currentId(), id);
    ASSERT_TRUE(project().schedule(id));
    // Tick the Offices map in the list of what it applies to.
    QTreeWidgetItem* offices = nullptr;
    for (int g = 0; g < editor->assignments()->topLevelItemCount(); ++g)
        for (int i = 0; i < editor->assignments()->topLevelItem(g)->childCount(); ++i)
            if (editor->assignments()->topLevelItem(g)->child(i)->text(0).startsWith(
                    QStringLiteral("Offices")))
                offices = editor->assignments()->topLevelItem(g)->child(i);
    ASSERT_TRUE(offices);
    offices->setCheckState(0, Qt::Checked);
    EXPECT_EQ(project().find<LocalMap>(QStringLiteral("offices"))->scheduleId, id);
    // Properties of a map offer the schedules too.
    window->jumpTo({ObjectKind::Map, QStringLiteral("waiting")});
    QApplication::processEvents();
    auto* combo = qobject_cast<QComboBox*>(window->propertiesDock()->editor(Property::Schedule));
    ASSERT_TRUE(combo);
    const int index = combo->findData(id);
    ASSERT_GE(index, 0);
    combo->setCurrentIndex(index);
    Q_EMIT combo->activated(index);
    EXPECT_EQ(project().find<LocalMap>(QStringLiteral("waiting"))->scheduleId, id);
    // A broken window is refused with the reason.
    auto* to = editor->windows()->cellWidget(0, ScheduleEditor::To);
    ASSERT_TRUE(to);
    const auto before = *project().schedule(id);
    qobject_cast<QTimeEdit*>(to)->setTime(QTime(8, 0)); // before its start at 9:00
    EXPECT_EQ(*project().schedule(id), before);
    // Removing it unassigns it, in one step that undo takes back.
    editor->removeCurrent();
    EXPECT_FALSE(project().schedule(id));
    EXPECT_TRUE(project().find<LocalMap>(QStringLiteral("offices"))->scheduleId.isEmpty());
    window->document()->undoStack()->undo();
    EXPECT_EQ(project().find<LocalMap>(QStringLiteral("offices"))->scheduleId, id);
}
