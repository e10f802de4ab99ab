// The main window's tools that work on the whole project: the live topology and its overlays, the
// route panel, the 3D floor stack, floors from a pressure log, annotation from an exploration run, map
// alignment and the doorplates.
#include "annotate_run_dialog.h"
#include "annotations_dock.h"
#include "connections_dock.h"
#include "find_dialog.h"
#include "fleet_dock.h"
#include "main_window.h"
#include "topology_views.h"

#include "model/live_topology.h"
#include "model/map_alignment.h"
#include "widgets/floor_stack/floor_import_dialog.h"
#include "widgets/floor_stack/floor_stack_view.h"
#include "widgets/map_editor/map_scene.h"
#include "widgets/map_editor/map_view.h"
#include "widgets/map_editor/route_panel.h"
#include "widgets/tag_designer/tag_designer.h"

#include <QDialog>
#include <QDockWidget>
#include <QMenuBar>
#include <QStatusBar>
#include <QTabWidget>
#include <QVBoxLayout>

namespace waymark {

void MainWindow::createProjectMenu() {
    QMenu* menu = menuBar()->addMenu(QStringLiteral("&Project"));
    menu->addAction(QStringLiteral("&Floors from Pressure Log…"), this, [this] {
        FloorImportDialog dialog(m_document.get(), this);
        dialog.exec();
    });
    menu->addAction(QStringLiteral("A&nnotate from Exploration Run…"), this, [this] {
        auto* dialog = new AnnotateRunDialog(this);
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        dialog->show();
    });
    menu->addAction(QStringLiteral("&Align Maps from Shared Tags"), this, [this] {
        const AlignmentResult result = alignMaps(m_document->project());
        const int changed = applyAlignment(*m_document, result);
        QString message = QStringLiteral("Alignment: %1 map placement(s) changed").arg(changed);
        if (!result.problems.empty())
            message += QStringLiteral("; %1 map(s) share no tag with their floor and were laid out beside it")
                           .arg(result.problems.size());
        statusBar()->showMessage(message, 8000);
    });
    menu->addAction(QStringLiteral("Edge-Cost &Schedules…"), this, &MainWindow::showSchedules);
    menu->addSeparator();
    menu->addAction(QStringLiteral("&Doorplates and Ceiling Markers…"), this, [this] {
        if (m_doorplates) {
            m_doorplates->raise();
            m_doorplates->activateWindow();
            return;
        }
        auto* dialog = new QDialog(this);
        dialog->setWindowTitle(QStringLiteral("Doorplates and ceiling markers"));
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        auto* designer = new TagDesigner(m_document.get(), dialog);
        (new QVBoxLayout(dialog))->addWidget(designer);
        connect(designer, &TagDesigner::statusMessage, this,
                [this](const QString& m) { statusBar()->showMessage(m, 5000); });
        dialog->resize(1400, 900);
        dialog->show();
        m_doorplates = dialog;
    });
    menu->addSeparator();
    QAction* route = m_routeDock->toggleViewAction();
    route->setText(QStringLiteral("&Route Between POIs"));
    menu->addAction(route);

    QMenu* live = menuBar()->addMenu(QStringLiteral("&Live"));
    live->addAction(m_simulateAction);
    live->addSeparator();
    live->addAction(m_fleetDock->toggleViewAction());
    live->addAction(m_connectionsDock->toggleViewAction());
}

void MainWindow::detachDocumentTools() {
    // The designer, the floor stack and the route panel hold the document: they go before it.
    delete m_doorplates;
    delete m_find;
    if (m_floorStack) {
        m_centralTabs->blockSignals(true);
        const bool shown = m_centralTabs->currentIndex() == 1;
        m_centralTabs->removeTab(1);
        delete m_floorStack;
        m_floorStack = nullptr;
        m_centralTabs->insertTab(1, new QWidget, QStringLiteral("Floor stack"));
        if (shown)
            m_centralTabs->setCurrentIndex(1);
        m_centralTabs->blockSignals(false);
    }
    delete m_routePanel;
    m_routePanel = nullptr;
    m_annotations->setTopology(nullptr);
    m_topology = nullptr; // a child of the document: destroyed with it
}

void MainWindow::attachDocumentTools() {
    m_topology = new LiveTopology(m_document.get(), {}, {}, m_document.get());
    m_annotations->setTopology(m_topology);
    connect(m_topology, &LiveTopology::topologyChanged, this, &MainWindow::updateTopologyOverlay);
    m_routePanel = new RoutePanel(m_document.get(), m_topology);
    m_routeDock->setWidget(m_routePanel);
    connect(m_routePanel, &RoutePanel::legActivated, this, &MainWindow::showLeg);
    connect(m_routePanel, &RoutePanel::routeChanged, this, &MainWindow::updateRouteOverlays);
    if (m_centralTabs->currentIndex() == 1)
        showFloorStack();
    updateTopologyOverlay();
}

FloorStackView* MainWindow::showFloorStack() {
    if (!m_floorStack) {
        m_floorStack = new FloorStackView(m_document.get());
        connect(m_floorStack, &FloorStackView::poiPicked, this, [this](const QString& poiId) {
            jumpTo({ObjectKind::Poi, poiId});
        });
        connect(m_selection, &SelectionModel::selectionChanged, m_floorStack, [this] {
            const auto shown = m_selection->shown();
            m_floorStack->setSelectedPoi(shown && shown->kind == ObjectKind::Poi ? shown->id : QString());
        });
        m_centralTabs->blockSignals(true);
        m_centralTabs->removeTab(1);
        m_centralTabs->insertTab(1, m_floorStack, QStringLiteral("Floor stack"));
        m_centralTabs->blockSignals(false);
        updateRouteOverlays();
        for (const auto& [mapId, layer] : m_quantityLayers)
            m_floorStack->setQuantityLayer(mapId, &layer.grid, layer.quantity);
    }
    m_centralTabs->setCurrentIndex(1);
    return m_floorStack;
}

void MainWindow::updateTopologyOverlay() {
    if (!m_scene || !m_topology)
        return;
    const LocalTopologyLines lines = localTopologyLines(m_topology->topology(), m_scene->mapId());
    m_scene->setTopologyPaths(lines.reachable, lines.unreachable);
}

void MainWindow::updateRouteOverlays() {
    const std::optional<Route>* route = m_routePanel ? &m_routePanel->route() : nullptr;
    if (m_scene)
        m_scene->setRoute(route && *route ? routeLegsOn(**route, m_scene->mapId())
                                          : std::vector<std::vector<Point2D>>{});
    if (m_floorStack) {
        std::vector<StackRouteLeg> legs;
        if (route && *route)
            for (const RouteLeg& leg : (*route)->legs)
                if (leg.kind == RouteLeg::Kind::Local)
                    legs.push_back({leg.mapId, leg.path});
        m_floorStack->setRoute(std::move(legs));
    }
}

void MainWindow::showLeg(const QString& mapId, const QVector<QPointF>&) {
    openMap(mapId);
    m_centralTabs->setCurrentIndex(0);
    updateRouteOverlays();
    if (m_scene && m_scene->hasRoute())
        m_view->fitInView(m_scene->routeBounds().adjusted(-30, -30, 30, 30), Qt::KeepAspectRatio);
}

} // namespace waymark
