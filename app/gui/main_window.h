#pragma once

#include "user_prompts.h"

#include "io/grid_image.h"
#include "model/document.h"
#include "model/pressure_map.h"
#include "model/result.h"
#include "model/robot_report.h"
#include "widgets/map_editor/selection_model.h"

#include <QMainWindow>
#include <QPointer>

#include <map>
#include <memory>
#include <optional>

class QAction;
class QLabel;
class QTabWidget;
class QUndoView;

namespace waymark {

class AnnotationsDock;
class Autosaver;
class ConnectionsDock;
class FindDialog;
class FleetDock;
class FloorStackView;
class LiveSession;
class SimulatedFleet;
class LiveTopology;
class RoutePanel;
class MapScene;
class MapView;
class MapsFloorsDock;
class PropertiesDock;
class RecentFiles;
class ScheduleEditor;
class ToolManager;

/// The editor window: one local map in the centre, docks for maps and floors, annotations, properties
/// and the undo history; file handling with autosave and crash recovery.
class MainWindow : public QMainWindow {
    Q_OBJECT

public:
    /// Listens for robots on `linkPort`, or on the port in the settings (`live/linkPort`, default 7505).
    explicit MainWindow(std::optional<quint16> linkPort = std::nullopt, QWidget* parent = nullptr);
    ~MainWindow() override;

    /// Replaces the dialogs and questions (tests).
    void setPrompts(UserPrompts prompts) { m_prompts = std::move(prompts); }

    /// Opens a project (asking first about unsaved changes and offering to recover an autosave).
    /// On failure shows one dialog and leaves the open project as it was.
    bool openProject(const QString& path);
    void newProject();
    bool save();
    bool saveAs(const QString& path = {});
    /// Asks about unsaved changes; false when the user cancels.
    bool maybeSave();

    void openMap(const QString& mapId);
    void setTopologyVisible(bool visible);
    void setColorScheme(ColorScheme scheme);
    /// Shows an object: opens its map, selects it, centres the view on it.
    void jumpTo(const ObjectRef& ref, const QString& preferredMapId = {});
    /// "Find anything" (Ctrl+K): opens the search over the project and the robots.
    FindDialog* showFind();
    /// The edge-cost schedule editor (Project → Edge-Cost Schedules…).
    ScheduleEditor* showSchedules();

    Document* document() const { return m_document.get(); }
    MapView* mapView() const { return m_view; }
    MapScene* mapScene() const { return m_scene.get(); }
    SelectionModel* selection() const { return m_selection; }
    ToolManager* tools() const { return m_tools; }
    PropertiesDock* propertiesDock() const { return m_properties; }
    AnnotationsDock* annotationsDock() const { return m_annotations; }
    MapsFloorsDock* mapsFloorsDock() const { return m_mapsFloors; }
    Autosaver* autosaver() const { return m_autosaver; }
    LiveTopology* topology() const { return m_topology; }
    RoutePanel* routePanel() const { return m_routePanel; }
    /// Shows the 3D floor stack (created the first time it is shown for a document).
    FloorStackView* showFloorStack();
    FloorStackView* floorStack() const { return m_floorStack; }
    LiveSession* liveSession() const { return m_live; }
    FleetDock* fleetDock() const { return m_fleetDock; }
    /// Plans a route from where the robot is to a POI and sends it as a VDA 5050 order; false (with the
    /// reason in the status bar) when there is no route or no link to the robot.
    bool sendRobotTo(const RobotKey& robot, const QString& poiId);
    /// Runs the fleet simulator on the saved project, its robots connecting to this window's socket link
    /// (the reason in the status bar when it cannot start).
    Status startSimulatedRobots(int robots);
    SimulatedFleet* simulatedFleet() const { return m_simulator; }

protected:
    void closeEvent(QCloseEvent* event) override;
    void showEvent(QShowEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void createActions();
    /// Dock sizes for the window's size (when no saved layout was restored).
    void applyDefaultLayout();
    void createDocks();
    void setDocument(std::unique_ptr<Document> document);
    void updateTitle();
    void importMapInteractively();
    void importMapFile(const QString& path);
    void deleteSelection();
    void createProjectMenu();
    /// Builds what belongs to one document: its live topology, the route panel.
    void attachDocumentTools();
    void detachDocumentTools();
    void updateTopologyOverlay();
    void updateRouteOverlays();
    void showLeg(const QString& mapId, const QVector<QPointF>& path);
    void createLiveDocks(std::optional<quint16> linkPort);
    void updateRobots();
    /// Opens the robot's map and centres it; `showMap` also switches to the Map tab.
    void centreOnRobot(const RobotKey& robot, bool showMap = true);
    void askWhereToSend(const RobotKey& robot);
    /// The context menu of a robot on the map: follow it, send it to a POI, its details.
    void showRobotMenu(const QString& robotId, const QPoint& globalPos);
    void showRobotDetails(const RobotKey& robot);
    QString lastDirectory() const;
    void rememberDirectory(const QString& file);

    UserPrompts m_prompts;
    std::unique_ptr<Document> m_document;
    std::unique_ptr<MapScene> m_scene;
    SelectionModel* m_selection;
    ToolManager* m_tools;
    MapView* m_view;
    QTabWidget* m_centralTabs;
    FloorStackView* m_floorStack = nullptr;
    LiveTopology* m_topology = nullptr;
    RoutePanel* m_routePanel = nullptr;
    QDockWidget* m_routeDock = nullptr;
    QPointer<QWidget> m_doorplates;
    QPointer<FindDialog> m_find;
    QPointer<ScheduleEditor> m_schedules;
    LiveSession* m_live = nullptr;
    FleetDock* m_fleetDock = nullptr;
    ConnectionsDock* m_connectionsDock = nullptr;
    SimulatedFleet* m_simulator = nullptr;
    QAction* m_simulateAction = nullptr;
    qint64 m_lastStackRobotsMs = 0;
    /// The pressure or temperature layers built this session, by map: shown on the floor stack too.
    struct QuantityLayer {
        QuantityGrid grid;
        MapQuantity quantity = MapQuantity::Pressure;
    };
    std::map<QString, QuantityLayer> m_quantityLayers;
    MapsFloorsDock* m_mapsFloors = nullptr;
    AnnotationsDock* m_annotations = nullptr;
    PropertiesDock* m_properties = nullptr;
    QUndoView* m_undoView = nullptr;
    Autosaver* m_autosaver;
    RecentFiles* m_recent = nullptr;
    QLabel* m_cursorLabel;
    QLabel* m_zoomLabel;
    QAction* m_undo = nullptr;
    QAction* m_redo = nullptr;
    QAction* m_topologyToggle = nullptr;
    ColorScheme m_scheme = ColorScheme::Map;
    bool m_layoutRestored = false;
    bool m_layoutApplied = false;
};

} // namespace waymark
