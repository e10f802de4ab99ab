// The editor's simulated fleet (Live → Simulated Robots, `waymark --simulate N`): waymark-sim run as a
// child process on the window's own socket link, its robots in the Fleet dock, signing off when stopped.
#include "gui_test_helpers.h"

#include "app/gui/fleet_dock.h"
#include "app/gui/live_session.h"
#include "app/gui/simulated_fleet.h"

#include <QSignalSpy>
#include <QTableView>
#include <QTest>

#include <gtest/gtest.h>

using namespace waymark;
using namespace waymark::test;

namespace {

bool waitFor(const std::function<bool()>& condition, int timeoutMs = 15000) {
    QElapsedTimer timer;
    timer.start();
    while (!condition() && timer.elapsed() < timeoutMs)
        QTest::qWait(50);
    return condition();
}

/// Points the editor at the simulator built next to it.
class SimulatedFleetTest : public ::testing::Test {
protected:
    void SetUp() override {
        qputenv("WAYMARK_SIM", WAYMARK_SIM_PROGRAM);
        window = makeWindow(prompts);
    }
    void TearDown() override { qunsetenv("WAYMARK_SIM"); }

    int robotsOnline() const {
        int n = 0;
        for (const RobotStatus& r : window->liveSession()->robots())
            n += r.connection == ConnectionState::Online && r.position ? 1 : 0;
        return n;
    }

    DemoCopy demo;
    RecordedPrompts prompts;
    std::unique_ptr<MainWindow> window;
};

} // namespace

TEST_F(SimulatedFleetTest, RobotsDriveOnTheProjectAndSignOffWhenStopped) {
    ASSERT_TRUE(window->openProject(demo.projectPath()));
    const Status started = window->startSimulatedRobots(3);
    ASSERT_FALSE(started) << started->message.toStdString();
    ASSERT_TRUE(waitFor([&] { return robotsOnline() == 3; })) << robotsOnline() << " robots online";
    EXPECT_TRUE(window->simulatedFleet()->isRunning());
    // They are on the project's maps, and they move.
    const Project& project = window->document()->project();
    std::map<QString, AgvPosition> first;
    for (const RobotStatus& r : window->liveSession()->robots()) {
        EXPECT_EQ(r.key.manufacturer, QStringLiteral("waymark-sim"));
        EXPECT_TRUE(project.find<LocalMap>(r.position->mapId)) << r.position->mapId.toStdString();
        first.emplace(r.key.toString(), *r.position);
    }
    ASSERT_TRUE(waitFor([&] {
        for (const RobotStatus& r : window->liveSession()->robots()) {
            const AgvPosition& p = first.at(r.key.toString());
            if (r.position->mapId != p.mapId || std::hypot(r.position->x - p.x, r.position->y - p.y) > 0.5)
                return true;
        }
        return false;
    }));
    QAbstractItemModel* table = window->fleetDock()->table()->model();
    EXPECT_EQ(table->rowCount(), 3);
    for (int row = 0; row < table->rowCount(); ++row)
        EXPECT_FALSE(table->index(row, 3).data().toString().contains(QStringLiteral("unknown map")));

    window->simulatedFleet()->stop();
    EXPECT_FALSE(window->simulatedFleet()->isRunning());
    ASSERT_TRUE(waitFor([&] {
        const auto& robots = window->liveSession()->robots();
        return std::all_of(robots.begin(), robots.end(),
                           [](const RobotStatus& r) { return r.connection == ConnectionState::Offline; });
    })) << "the robots sign off OFFLINE when the simulator is stopped";
}

TEST_F(SimulatedFleetTest, OpeningAnotherProjectStopsTheRobots) {
    ASSERT_TRUE(window->openProject(demo.projectPath()));
    ASSERT_FALSE(window->startSimulatedRobots(1));
    ASSERT_TRUE(waitFor([&] { return robotsOnline() == 1; }));
    window->newProject();
    EXPECT_FALSE(window->simulatedFleet()->isRunning());
}

TEST_F(SimulatedFleetTest, AnUnsavedProjectOrAMissingSimulatorIsRefusedWithTheReason) {
    const Status unsaved = window->startSimulatedRobots(2); // the empty project a window starts with
    ASSERT_TRUE(unsaved);
    EXPECT_TRUE(unsaved->message.contains(QStringLiteral("save the project first")));

    ASSERT_TRUE(window->openProject(demo.projectPath()));
    qputenv("WAYMARK_SIM", "/nonexistent/waymark-sim");
    const Status missing = window->startSimulatedRobots(2);
    ASSERT_TRUE(missing);
    EXPECT_TRUE(missing->message.contains(QStringLiteral("WAYMARK_SIM"))) << missing->message.toStdString();
    EXPECT_FALSE(window->simulatedFleet()->isRunning());
}

TEST_F(SimulatedFleetTest, ASimulatorThatGivesUpSaysWhy) {
    // A saved project with no POIs gives the robots nowhere to go: waymark-sim exits 1 and says so.
    const QString empty = demo.dir() + QStringLiteral("/empty.waymark");
    ASSERT_TRUE(window->saveAs(empty));
    QSignalSpy failed(window->simulatedFleet(), &SimulatedFleet::failed);
    ASSERT_FALSE(window->startSimulatedRobots(2));
    ASSERT_TRUE(waitFor([&] { return !failed.isEmpty(); }));
    const QString why = failed.first().first().toString();
    EXPECT_TRUE(why.contains(QStringLiteral("exit code 1"))) << why.toStdString();
    EXPECT_TRUE(why.contains(QStringLiteral("POI"))) << why.toStdString();
    EXPECT_FALSE(window->simulatedFleet()->isRunning());
}
