// Live robots in the editor: a robot on the embedded socket link shows up in the Fleet dock and on its
// map, turns grey when it falls silent, and can be sent to a POI.
#include "gui_test_helpers.h"

#include "app/gui/fleet_dock.h"
#include "app/gui/live_session.h"
#include "io/live/link_client.h"
#include "io/live/vda5050_order.h"
#include "widgets/map_editor/map_scene.h"
#include "widgets/map_editor/map_view.h"
#include "widgets/map_editor/robot_layer_item.h"

#include <QMenu>
#include <QMessageBox>
#include <QSignalSpy>
#include <QTabBar>
#include <QTabWidget>
#include <QTableView>
#include <QTest>
#include <QTimer>

#include <gtest/gtest.h>

#include <algorithm>
#include <vector>

using namespace waymark;
using namespace waymark::test;

namespace {

bool waitFor(const std::function<bool()>& condition, int timeoutMs = 8000) {
    QElapsedTimer timer;
    timer.start();
    while (!condition() && timer.elapsed() < timeoutMs)
        QTest::qWait(20);
    return condition();
}

StateReport robotOn(const char* map, double x, double y, std::uint64_t headerId = 1) {
    StateReport s;
    s.header = {qint64(headerId),
                QDateTime::currentDateTimeUtc(),
                QStringLiteral("2.0.0"),
                {QStringLiteral("sim"), QStringLiteral("r1")}};
    s.position = AgvPosition{x, y, 0.5, QString::fromLatin1(map), true};
    s.batteryCharge = 64;
    s.driving = true;
    return s;
}

class LiveGuiTest : public ::testing::Test {
protected:
    void SetUp() override {
        window = makeWindow(prompts);
        ASSERT_TRUE(window->openProject(demo.projectPath()));
        window->openMap(QStringLiteral("waiting"));
        const quint16 port = window->liveSession()->linkPort();
        ASSERT_GT(port, 0);
        robot = std::make_unique<LinkClient>(QUrl(QStringLiteral("ws://127.0.0.1:%1").arg(port)));
        robot->open();
        ASSERT_TRUE(waitFor([&] { return robot->isConnected(); }));
    }

    DemoCopy demo;
    RecordedPrompts prompts;
    std::unique_ptr<MainWindow> window;
    std::unique_ptr<LinkClient> robot;
};

} // namespace

TEST_F(LiveGuiTest, ARobotAppearsInTheFleetAndOnItsMap) {
    const Poi* waiting = window->document()->project().poiByName(QStringLiteral("Waiting Room"));
    robot->send(QStringLiteral("uagv/v2/sim/r1/state"),
                encodeState(robotOn("waiting", waiting->pose.x, waiting->pose.y)));
    ASSERT_TRUE(waitFor([&] { return window->mapScene()->robot(QStringLiteral("sim/r1")) != nullptr; }));
    const RobotMarker* marker = window->mapScene()->robot(QStringLiteral("sim/r1"));
    EXPECT_DOUBLE_EQ(marker->pose.x, waiting->pose.x);
    EXPECT_DOUBLE_EQ(marker->pose.y, waiting->pose.y);
    EXPECT_EQ(marker->look, RobotLook::Normal);
    EXPECT_EQ(marker->label, QStringLiteral("r1"));
    QAbstractItemModel* table = window->fleetDock()->table()->model();
    ASSERT_EQ(table->rowCount(), 1);
    EXPECT_EQ(table->index(0, 0).data().toString(), QStringLiteral("sim/r1"));
    EXPECT_EQ(table->index(0, 1).data().toString(), QStringLiteral("driving"));
    EXPECT_EQ(table->index(0, 2).data().toString(), QStringLiteral("64 %"));
    EXPECT_EQ(table->index(0, 3).data().toString(), QStringLiteral("Waiting Room"));
    EXPECT_EQ(table->index(0, 4).data().toString(), QStringLiteral("1st floor"));

    // On another map, it leaves this one; on a map the project lacks, it is listed as unknown.
    robot->send(QStringLiteral("uagv/v2/sim/r1/state"), encodeState(robotOn("icu", 2, 2, 2)));
    ASSERT_TRUE(waitFor([&] { return window->mapScene()->robotCount() == 0; }));
    robot->send(QStringLiteral("uagv/v2/sim/r1/state"), encodeState(robotOn("parking-deck", 2, 2, 3)));
    EXPECT_TRUE(waitFor(
        [&] { return table->index(0, 3).data().toString().contains(QStringLiteral("unknown map")); }));
}

TEST_F(LiveGuiTest, ASilentRobotTurnsGrey) {
    window->liveSession()->fleet().setStaleAfterMs(300);
    robot->send(QStringLiteral("uagv/v2/sim/r1/state"), encodeState(robotOn("waiting", 1, 1)));
    ASSERT_TRUE(waitFor([&] { return window->mapScene()->robot(QStringLiteral("sim/r1")) != nullptr; }));
    EXPECT_TRUE(waitFor(
        [&] { return window->mapScene()->robot(QStringLiteral("sim/r1"))->look == RobotLook::Stale; }, 3000));
    EXPECT_TRUE(window->fleetDock()->table()->model()->index(0, 1).data().toString().startsWith(
        QStringLiteral("stale")));
}

TEST_F(LiveGuiTest, AThousandRobotsUpdateTheFleetDockInOneStepAndKeepTheSelection) {
    FleetModel& fleet = window->liveSession()->fleet();
    const auto feed = [&](int robots, std::uint64_t id) {
        for (int i = 0; i < robots; ++i) {
            StateReport s = robotOn("waiting", 1 + i * 0.01, 1, id);
            s.header.robot.serialNumber = QStringLiteral("r%1").arg(i, 4, 10, QLatin1Char('0'));
            fleet.apply(s);
        }
        window->liveSession()->publish();
    };
    feed(1000, 1);
    QAbstractItemModel* table = window->fleetDock()->table()->model();
    ASSERT_EQ(table->rowCount(), 1000);
    window->fleetDock()->table()->selectRow(500);
    EXPECT_EQ(table->index(500, 0).data().toString(), QStringLiteral("sim/r0500"));

    // The same robots again: one change for the whole table, no reset, the selection where it was.
    QSignalSpy changed(table, &QAbstractItemModel::dataChanged);
    QSignalSpy reset(table, &QAbstractItemModel::modelReset);
    feed(1000, 2);
    EXPECT_EQ(changed.count(), 1);
    EXPECT_EQ(reset.count(), 0);
    // A new robot sorted in before the selected one: the rows move, the selection stays on r0500.
    StateReport first = robotOn("waiting", 1, 1, 3);
    first.header.robot.serialNumber = QStringLiteral("a-new-one");
    fleet.apply(first);
    window->liveSession()->publish();
    ASSERT_EQ(table->rowCount(), 1001);
    const QModelIndexList selected = window->fleetDock()->table()->selectionModel()->selectedRows();
    ASSERT_EQ(selected.size(), 1);
    EXPECT_EQ(selected.first().data().toString(), QStringLiteral("sim/r0500"));
}

TEST_F(LiveGuiTest, RepaintsAreCoalescedWhateverTheMessageRate) {
    QElapsedTimer timer;
    timer.start();
    std::vector<qint64> updates; // when each fleetUpdated came, in ms
    const QObject receiver;      // disconnects when the test ends
    QObject::connect(window->liveSession(), &LiveSession::fleetUpdated, &receiver,
                     [&] { updates.push_back(timer.elapsed()); });
    for (int i = 0; i < 400; ++i)
        robot->send(QStringLiteral("uagv/v2/sim/r1/state"),
                    encodeState(robotOn("waiting", 1 + i * 0.01, 1, std::uint64_t(i + 1))));
    ASSERT_TRUE(waitFor([&] {
        const auto r = window->liveSession()->fleet().robot({QStringLiteral("sim"), QStringLiteral("r1")});
        return r && r->messages == 400;
    }));
    const double seconds = timer.elapsed() / 1000.0;
    // The messages came at more than twice the cap, so updates per message would break the bound below.
    ASSERT_LT(seconds, 400 / (2 * 30.0)) << "400 messages took " << seconds << " s";
    // In any second: at most one update per 33 ms (a coarse timer may fire 5 % early: 31.35 ms), the
    // once-a-second refresh, and one at the window's edge -- a fixed bound, whatever the test's duration.
    const int bound = int(1000 / 31.35) + 1 + 1;
    for (std::size_t i = 0; i < updates.size(); ++i) {
        const auto end =
            std::lower_bound(updates.begin() + std::ptrdiff_t(i), updates.end(), updates[i] + 1000);
        EXPECT_LE(end - (updates.begin() + std::ptrdiff_t(i)), bound)
            << "updates in the second from " << updates[i] << " ms";
    }
}

TEST_F(LiveGuiTest, SendingARobotToAPoiSendsTheRouteAsAnOrder) {
    QSignalSpy frames(robot.get(), &LinkClient::frameReceived);
    const Poi* station = window->document()->project().poiByName(QStringLiteral("Intensive Care Station"));
    robot->send(QStringLiteral("uagv/v2/sim/r1/state"),
                encodeState(robotOn("icu", station->pose.x + 1, station->pose.y)));
    ASSERT_TRUE(waitFor([&] {
        return window->liveSession()
            ->fleet()
            .robot({QStringLiteral("sim"), QStringLiteral("r1")})
            .has_value();
    }));
    const Poi* goal = window->document()->project().poiByName(QStringLiteral("AMA Entrance"));
    ASSERT_TRUE(window->sendRobotTo({QStringLiteral("sim"), QStringLiteral("r1")}, goal->id));
    ASSERT_TRUE(waitFor([&] { return frames.count() == 1; }));
    const auto decoded = decodeOrder(frames.at(0).at(0).toString(), frames.at(0).at(1).toJsonObject());
    ASSERT_TRUE(std::holds_alternative<Order>(decoded))
        << std::get<DecodeFailure>(decoded).toString().toStdString();
    const Order& order = std::get<Order>(decoded);
    QStringList visits;
    for (const OrderNode& n : order.nodes)
        visits << n.nodeId + QLatin1Char('@') + n.position->mapId;
    // From where it stands, through the three switching nodes (each on both maps), to the entrance.
    EXPECT_EQ(visits, (QStringList{QStringLiteral("start@icu"), QStringLiteral("sn-1@icu"),
                                   QStringLiteral("sn-1@waiting"), QStringLiteral("sn-2@waiting"),
                                   QStringLiteral("sn-2@offices"), QStringLiteral("sn-3@offices"),
                                   QStringLiteral("sn-3@ama"), goal->id + QStringLiteral("@ama")}));
    EXPECT_NEAR(*order.nodes.back().position->theta, goal->pose.theta, 1e-9);
    EXPECT_FALSE(order.nodes.front().position->theta);
    EXPECT_EQ(order.edges.size(), order.nodes.size() - 1);
}

// Issue 14, fault 4: following a robot keeps the map centred, and the Floor stack tab still opens.
TEST_F(LiveGuiTest, FollowingARobotLeavesTheFloorStackTabClickable) {
    robot->send(QStringLiteral("uagv/v2/sim/r1/state"), encodeState(robotOn("waiting", 2, 2)));
    ASSERT_TRUE(waitFor([&] { return window->mapScene()->robot(QStringLiteral("sim/r1")) != nullptr; }));
    window->fleetDock()->follow(QStringLiteral("r1"));
    ASSERT_TRUE(window->fleetDock()->followed());
    auto* tabs = qobject_cast<QTabWidget*>(window->centralWidget());
    ASSERT_TRUE(tabs);
    QTest::mouseClick(tabs->tabBar(), Qt::LeftButton, {}, tabs->tabBar()->tabRect(1).center());
    ASSERT_EQ(tabs->currentIndex(), 1);
    // The robot drives on, across to another map: the user stays on the floor stack.
    for (int i = 1; i <= 5; ++i) {
        robot->send(
            QStringLiteral("uagv/v2/sim/r1/state"),
            encodeState(robotOn(i < 5 ? "waiting" : "offices", 2 + i * 0.2, 2, std::uint64_t(i + 1))));
        QTest::qWait(80);
    }
    ASSERT_TRUE(waitFor([&] { return window->mapScene()->mapId() == QStringLiteral("offices"); }));
    EXPECT_EQ(tabs->currentIndex(), 1);
}

// Issue 14, fault 6: a robot on the map has a context menu: follow, send to a POI, details.
TEST_F(LiveGuiTest, ARobotOnTheMapHasAContextMenu) {
    const Poi* waiting = window->document()->project().poiByName(QStringLiteral("Waiting Room"));
    robot->send(QStringLiteral("uagv/v2/sim/r1/state"),
                encodeState(robotOn("waiting", waiting->pose.x + 1.5, waiting->pose.y)));
    ASSERT_TRUE(waitFor([&] { return window->mapScene()->robot(QStringLiteral("sim/r1")) != nullptr; }));
    QWidget* viewport = window->mapView()->viewport();
    const QPoint at = viewPointOf(*window, {waiting->pose.x + 1.5, waiting->pose.y}) + QPoint(4, -3);
    QStringList entries;
    const auto rightClickAndChoose = [&](const QString& choice) {
        entries.clear();
        QTimer poll;
        QObject::connect(&poll, &QTimer::timeout, [&] {
            auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
            if (!menu)
                return;
            poll.stop();
            for (QAction* a : menu->actions())
                if (!a->isSeparator())
                    entries << a->text();
            for (QAction* a : menu->actions())
                if (a->text().startsWith(choice))
                    a->trigger();
            menu->close();
        });
        poll.start(20);
        QContextMenuEvent event(QContextMenuEvent::Mouse, at, viewport->mapToGlobal(at));
        QApplication::sendEvent(viewport, &event);
        QApplication::processEvents();
    };
    rightClickAndChoose(QStringLiteral("Follow"));
    EXPECT_EQ(entries, (QStringList{QStringLiteral("Follow sim/r1"), QStringLiteral("Send sim/r1 to a POI…"),
                                    QStringLiteral("Details of sim/r1…")}));
    const auto followed = window->fleetDock()->followed();
    ASSERT_TRUE(followed);
    EXPECT_EQ(followed->toString(), QStringLiteral("sim/r1"));

    rightClickAndChoose(QStringLiteral("Details"));
    auto* details = window->findChild<QMessageBox*>(QStringLiteral("RobotDetails"));
    ASSERT_TRUE(details);
    EXPECT_TRUE(details->text().contains(QStringLiteral("Waiting Room"))) << details->text().toStdString();
    EXPECT_TRUE(details->text().contains(QStringLiteral("64 %"))) << details->text().toStdString();
    details->close();
}
