// The main window's live side: the fleet and connection docks, robots drawn on the open map and in the
// floor stack, following a robot, sending a robot to a POI.
#include "connections_dock.h"
#include "fleet_dock.h"
#include "live_session.h"
#include "main_window.h"
#include "simulated_fleet.h"

#include "io/live/route_order.h"
#include "model/live_topology.h"
#include "widgets/floor_stack/floor_stack_view.h"
#include "widgets/map_editor/map_scene.h"
#include "widgets/map_editor/map_view.h"
#include "widgets/map_editor/robot_layer_item.h"

#include <QAction>
#include <QDateTime>
#include <QInputDialog>
#include <QMenu>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QTableView>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace waymark {

namespace {

RobotLook lookOf(const RobotStatus& r, Liveness liveness) {
    if (r.connection && *r.connection != ConnectionState::Online)
        return RobotLook::Offline;
    if (liveness == Liveness::Lost)
        return RobotLook::Lost;
    if (liveness == Liveness::Stale)
        return RobotLook::Stale;
    return r.hasFatalError() ? RobotLook::Fatal : RobotLook::Normal;
}

} // namespace

void MainWindow::createLiveDocks(std::optional<quint16> linkPort) {
    m_live = new LiveSession(this);
    LinkServerSettings link;
    link.port =
        linkPort
            ? *linkPort
            : quint16(
                  QSettings().value(QStringLiteral("live/linkPort"), LiveSession::kDefaultLinkPort).toUInt());
    if (Status s = m_live->listen(link))
        statusBar()->showMessage(QStringLiteral("Live link: %1").arg(s->message), 10000);
    m_fleetDock = new FleetDock(m_live, this);
    m_connectionsDock = new ConnectionsDock(m_live, this);
    // Beside the route and the history rather than under the map: an empty fleet costs no height.
    addDockWidget(Qt::RightDockWidgetArea, m_fleetDock);
    addDockWidget(Qt::RightDockWidgetArea, m_connectionsDock);
    tabifyDockWidget(m_routeDock, m_fleetDock);
    tabifyDockWidget(m_fleetDock, m_connectionsDock);
    m_routeDock->raise();
    connect(m_live, &LiveSession::fleetUpdated, this, &MainWindow::updateRobots);
    connect(m_fleetDock, &FleetDock::robotActivated, this,
            [this](const RobotKey& key) { centreOnRobot(key); });
    connect(m_fleetDock, &FleetDock::sendToPoiRequested, this, &MainWindow::askWhereToSend);
    connect(m_view, &MapView::robotMenuRequested, this, &MainWindow::showRobotMenu);

    m_simulator = new SimulatedFleet(this);
    m_simulateAction = new QAction(QStringLiteral("Simulated Robots…"), this);
    m_simulateAction->setCheckable(true);
    m_simulateAction->setToolTip(QStringLiteral(
        "Runs waymark-sim on the saved project: robots that drive between its POIs, on the socket "
        "link"));
    connect(m_simulateAction, &QAction::triggered, this, [this](bool on) {
        if (!on) {
            m_simulator->stop();
            return;
        }
        m_simulateAction->setChecked(false); // until the simulator runs
        QSettings settings;
        QInputDialog dialog(this);
        dialog.setWindowTitle(QStringLiteral("Simulated robots"));
        dialog.setLabelText(QStringLiteral("How many robots:"));
        dialog.setIntRange(1, 500);
        dialog.setIntValue(settings.value(QStringLiteral("live/simulatedRobots"), 6).toInt());
        if (dialog.exec() != QDialog::Accepted)
            return;
        const int robots = dialog.intValue();
        settings.setValue(QStringLiteral("live/simulatedRobots"), robots);
        startSimulatedRobots(robots);
    });
    connect(m_simulator, &SimulatedFleet::runningChanged, this, [this](bool running) {
        m_simulateAction->setChecked(running);
        m_simulateAction->setText(
            running ? QStringLiteral("Stop the %1 Simulated Robots").arg(m_simulator->robots())
                    : QStringLiteral("Simulated Robots…"));
    });
    connect(m_simulator, &SimulatedFleet::failed, this,
            [this](const QString& why) { statusBar()->showMessage(why, 15000); });
    m_connectionsDock->addLinkAction(m_simulateAction);
}

Status MainWindow::startSimulatedRobots(int robots) {
    Status s = m_simulator->start(m_document->filePath(), m_live->linkPort(), robots);
    if (s)
        statusBar()->showMessage(QStringLiteral("Cannot start simulated robots: %1").arg(s->message), 15000);
    else
        statusBar()->showMessage(
            QStringLiteral("%1 simulated robots connecting to the socket link%2")
                .arg(robots)
                .arg(m_document->isModified() ? QStringLiteral(" (on the saved project)") : QString()),
            8000);
    return s;
}

void MainWindow::updateRobots() {
    const FleetModel& fleet = m_live->fleet();
    QHash<QString, QString> names;
    for (const LocalMap& m : m_document->project().maps)
        names.insert(m.id, m.name);
    for (const Floor& f : m_document->project().floors)
        names.insert(QStringLiteral("floor:") + f.id, f.name);
    m_fleetDock->setMapNames(names);

    std::vector<StackRobot> stackRobots;
    std::vector<RobotMarker> markers;
    for (const RobotStatus& r : m_live->robots()) {
        if (!r.position)
            continue;
        const RobotLook look = lookOf(r, fleet.liveness(r));
        stackRobots.push_back({r.key.toString(), r.key.serialNumber, r.position->mapId,
                               Pose2D{r.position->x, r.position->y, r.position->theta},
                               look == RobotLook::Normal, look == RobotLook::Fatal});
        if (!m_scene || r.position->mapId != m_scene->mapId())
            continue;
        RobotMarker marker;
        marker.id = r.key.toString();
        marker.label = r.key.serialNumber;
        marker.pose = {r.position->x, r.position->y, r.position->theta};
        marker.look = look;
        // The trail since the robot came onto this map.
        auto it = r.trail.end();
        while (it != r.trail.begin() && std::prev(it)->mapId == r.position->mapId)
            --it;
        for (; it != r.trail.end(); ++it)
            marker.trail.push_back({it->x, it->y});
        markers.push_back(std::move(marker));
    }
    if (m_scene)
        m_scene->setRobots(std::move(markers));
    // Following keeps the map centred but never takes the user off the tab they chose.
    if (const auto followed = m_fleetDock->followed())
        centreOnRobot(*followed, false);
    // The 3D view redraws slowly on a software renderer: robots move there at 5 Hz, and only when shown.
    const qint64 now = fleet.now();
    if (m_floorStack && m_floorStack->isVisible() && now - m_lastStackRobotsMs >= 200) {
        m_lastStackRobotsMs = now;
        m_floorStack->setRobots(std::move(stackRobots));
    }
}

void MainWindow::centreOnRobot(const RobotKey& key, bool showMap) {
    const auto robot = m_live->fleet().robot(key);
    if (!robot || !robot->position)
        return;
    if (!m_document->project().find<LocalMap>(robot->position->mapId)) {
        statusBar()->showMessage(QStringLiteral("%1 is on map “%2”, which this project does not have")
                                     .arg(key.toString(), robot->position->mapId),
                                 5000);
        return;
    }
    if (!m_scene || m_scene->mapId() != robot->position->mapId) {
        openMap(robot->position->mapId);
        updateRobots();
    }
    if (showMap && m_centralTabs->currentIndex() != 0)
        m_centralTabs->setCurrentIndex(0);
    m_view->centerOnMapPoint({robot->position->x, robot->position->y});
}

void MainWindow::showRobotMenu(const QString& robotId, const QPoint& globalPos) {
    std::optional<RobotKey> key;
    for (const RobotStatus& r : m_live->robots())
        if (r.key.toString() == robotId)
            key = r.key;
    if (!key)
        return;
    QMenu menu(this);
    QAction* follow = menu.addAction(QStringLiteral("Follow %1").arg(robotId));
    follow->setCheckable(true);
    follow->setChecked(m_fleetDock->followed() == key);
    connect(follow, &QAction::toggled, this, [this, robotId](bool on) {
        if (on)
            m_fleetDock->follow(robotId);
        else
            m_fleetDock->stopFollowing();
    });
    menu.addAction(QStringLiteral("Send %1 to a POI…").arg(robotId), this,
                   [this, k = *key] { askWhereToSend(k); });
    menu.addSeparator();
    menu.addAction(QStringLiteral("Details of %1…").arg(robotId), this,
                   [this, k = *key] { showRobotDetails(k); });
    menu.exec(globalPos);
}

void MainWindow::showRobotDetails(const RobotKey& key) {
    // What the Fleet dock's row says, one line per column, in a window that stays open beside the map.
    const QAbstractItemModel* table = m_fleetDock->table()->model();
    QStringList lines;
    for (int row = 0; row < table->rowCount(); ++row) {
        if (table->index(row, 0).data().toString() != key.toString())
            continue;
        for (int column = 0; column < table->columnCount(); ++column)
            lines << QStringLiteral("%1: %2").arg(table->headerData(column, Qt::Horizontal).toString(),
                                                  table->index(row, column).data().toString());
    }
    if (const auto robot = m_live->fleet().robot(key); robot && robot->position)
        lines << QStringLiteral("Pose: x %1 m, y %2 m, heading %3°")
                     .arg(robot->position->x, 0, 'f', 2)
                     .arg(robot->position->y, 0, 'f', 2)
                     .arg(robot->position->theta * 180 / std::numbers::pi, 0, 'f', 0);
    auto* box = new QMessageBox(QMessageBox::Information, key.toString(), lines.join(QLatin1Char('\n')),
                                QMessageBox::Close, this);
    box->setObjectName(QStringLiteral("RobotDetails"));
    box->setAttribute(Qt::WA_DeleteOnClose);
    box->setModal(false);
    box->show();
}

void MainWindow::askWhereToSend(const RobotKey& robot) {
    QStringList names;
    for (const Poi& p : m_document->project().pois)
        names << p.name;
    names.sort(Qt::CaseInsensitive);
    QInputDialog dialog(this);
    dialog.setWindowTitle(QStringLiteral("Send %1").arg(robot.toString()));
    dialog.setLabelText(QStringLiteral("Destination:"));
    dialog.setComboBoxItems(names);
    dialog.setComboBoxEditable(false);
    if (dialog.exec() == QDialog::Accepted)
        if (const Poi* poi = m_document->project().poiByName(dialog.textValue()))
            sendRobotTo(robot, poi->id);
}

bool MainWindow::sendRobotTo(const RobotKey& key, const QString& poiId) {
    const auto fail = [this](const QString& why) {
        statusBar()->showMessage(why, 10000);
        return false;
    };
    const Poi* goal = m_document->project().find<Poi>(poiId);
    const auto robot = m_live->fleet().robot(key);
    if (!goal || !robot || !robot->position)
        return fail(QStringLiteral("Cannot send %1: its position is not known").arg(key.toString()));
    // The route starts at the POI of the robot's map nearest to it (routes run between POIs); the order
    // then takes the robot from where it is straight into the route.
    const Poi* start = nullptr;
    double best = std::numeric_limits<double>::infinity();
    for (const Poi* p : m_document->project().poisOnMap(robot->position->mapId))
        if (const double d = std::hypot(p->pose.x - robot->position->x, p->pose.y - robot->position->y);
            d < best) {
            best = d;
            start = p;
        }
    if (!start)
        return fail(QStringLiteral("Cannot send %1: no POI on its map “%2” to start a route from")
                        .arg(key.toString(), robot->position->mapId));
    const QDateTime now = QDateTime::currentDateTime();
    const auto route = m_topology->route(
        start->id, goal->id,
        weekTime(now.date().dayOfWeek(), now.time().hour(), now.time().minute(), now.time().second()));
    if (!route)
        return fail(QStringLiteral("No route for %1 to “%2”: %3")
                        .arg(key.toString(), goal->name, route.error().message));
    const QString orderId = QStringLiteral("waymark-%1").arg(QDateTime::currentMSecsSinceEpoch());
    if (!m_live->sendOrder(orderForRoute(key, *robot->position, route.value(), goal->pose.theta, orderId)))
        return fail(QStringLiteral("Cannot reach %1 to send the order: it is on no link that can take one")
                        .arg(key.toString()));
    statusBar()->showMessage(QStringLiteral("Sent %1 to “%2” (order %3, %4 m)")
                                 .arg(key.toString(), goal->name, orderId)
                                 .arg(route.value().lengthM, 0, 'f', 0),
                             8000);
    return true;
}

} // namespace waymark
