#include "main_window.h"
#include "simulated_fleet.h"

#include "annotations_dock.h"
#include "autosaver.h"
#include "dialog_title_width.h"
#include "find_dialog.h"
#include "live_session.h"
#include "maps_floors_dock.h"
#include "project_session.h"
#include "properties_dock.h"
#include "recent_files.h"
#include "schedule_editor.h"
#include "undo_shortcuts.h"

#include "widgets/floor_stack/floor_stack_view.h"
#include "widgets/map_editor/annotation_item.h"
#include "widgets/map_editor/map_scene.h"
#include "widgets/map_editor/map_view.h"
#include "widgets/map_editor/pressure_layer_dialog.h"
#include "widgets/map_editor/tools/annotation_editing.h"
#include "widgets/map_editor/tools/tool_manager.h"

#include <QActionGroup>
#include <QApplication>
#include <QCloseEvent>
#include <QFileInfo>
#include <QLabel>
#include <QMenuBar>
#include <QMimeData>
#include <QSettings>
#include <QShowEvent>
#include <QStatusBar>
#include <QTabWidget>
#include <QToolBar>
#include <QUndoView>

#include <algorithm>

namespace waymark {

namespace {
const QString kProjectFilter = QStringLiteral("Waymark projects (*.waymark)");
const QString kMapFilter = QStringLiteral("ROS maps (*.yaml *.yml)");
// Bumped when the set of docks changes: a layout saved by an older build is then not restored.
constexpr int kWindowStateVersion = 3;
} // namespace

MainWindow::MainWindow(std::optional<quint16> linkPort, QWidget* parent)
    : QMainWindow(parent)
    , m_prompts(UserPrompts::interactive())
    , m_selection(new SelectionModel(this))
    , m_tools(new ToolManager(this))
    , m_view(new MapView)
    , m_centralTabs(new QTabWidget)
    , m_autosaver(new Autosaver(this))
    , m_cursorLabel(new QLabel)
    , m_zoomLabel(new QLabel) {
    setObjectName(QStringLiteral("MainWindow"));
    setAcceptDrops(true);
    // The 2D editor of one map, and the 3D stack of all floors (built when first shown).
    m_centralTabs->addTab(m_view, QStringLiteral("Map"));
    m_centralTabs->addTab(new QWidget, QStringLiteral("Floor stack"));
    m_centralTabs->setDocumentMode(true);
    connect(m_centralTabs, &QTabWidget::currentChanged, this, [this](int index) {
        if (index == 1)
            showFloorStack();
    });
    setCentralWidget(m_centralTabs);
    m_tools->addStandardTools();
    m_tools->setView(m_view);
    m_view->setToolManager(m_tools);
    // Every dialog wide enough for its title, whichever library opens it.
    qApp->installEventFilter(new DialogTitleWidth(this));
    statusBar()->addPermanentWidget(m_cursorLabel);
    statusBar()->addPermanentWidget(m_zoomLabel);
    connect(m_view, &MapView::cursorMoved, m_cursorLabel, &QLabel::setText);
    connect(m_view, &MapView::zoomChanged, this,
            [this](double ppc) { m_zoomLabel->setText(QStringLiteral("%1 px/cell").arg(ppc, 0, 'g', 3)); });
    connect(m_tools, &ToolManager::statusMessage, this,
            [this](const QString& m) { statusBar()->showMessage(m, 6000); });
    connect(m_autosaver, &Autosaver::autosaved, this, [this](const QString& path) {
        statusBar()->showMessage(QStringLiteral("Autosaved to %1").arg(path), 4000);
    });
    connect(m_autosaver, &Autosaver::failed, this, [this](const QString& why) {
        statusBar()->showMessage(QStringLiteral("Autosave failed: %1").arg(why));
    });

    createDocks();
    createLiveDocks(linkPort);
    createActions();
    createProjectMenu();
    resize(1400, 900);
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    m_layoutRestored =
        restoreState(settings.value(QStringLiteral("window/state")).toByteArray(), kWindowStateVersion);
    newProject();
}

MainWindow::~MainWindow() {
    m_simulator->stop(); // its robots sign off while the link still listens
    delete m_schedules;
    // Everything that looks at the document lets go of it before it is destroyed (the docks are
    // destroyed later, with the widget tree, and may still paint on the way).
    detachDocumentTools();
    m_view->setMapScene(nullptr);
    m_scene.reset();
    m_mapsFloors->setDocument(nullptr);
    m_annotations->setDocument(nullptr);
    m_properties->setDocument(nullptr);
    m_undoView->setStack(nullptr);
    m_autosaver->setDocument(nullptr);
    m_selection->setDocument(nullptr);
}

void MainWindow::createDocks() {
    m_mapsFloors = new MapsFloorsDock(m_selection, this);
    m_annotations = new AnnotationsDock(m_selection, this);
    m_properties = new PropertiesDock(m_selection, this);
    auto* history = new QDockWidget(QStringLiteral("Undo history"), this);
    history->setObjectName(QStringLiteral("UndoHistoryDock"));
    m_undoView = new QUndoView;
    m_undoView->setEmptyLabel(QStringLiteral("<opened>"));
    history->setWidget(m_undoView);
    addDockWidget(Qt::LeftDockWidgetArea, m_mapsFloors);
    addDockWidget(Qt::LeftDockWidgetArea, m_annotations);
    addDockWidget(Qt::RightDockWidgetArea, m_properties);
    addDockWidget(Qt::RightDockWidgetArea, history);
    m_routeDock = new QDockWidget(QStringLiteral("Route"), this);
    m_routeDock->setObjectName(QStringLiteral("RouteDock"));
    addDockWidget(Qt::RightDockWidgetArea, m_routeDock);
    tabifyDockWidget(history, m_routeDock);

    connect(m_mapsFloors, &MapsFloorsDock::mapActivated, this, &MainWindow::openMap);
    connect(m_mapsFloors, &MapsFloorsDock::importMapRequested, this, &MainWindow::importMapInteractively);
    connect(m_annotations, &AnnotationsDock::activated, this, &MainWindow::jumpTo);
    connect(m_properties, &PropertiesDock::editingDone, m_view,
            [this] { m_view->setFocus(Qt::OtherFocusReason); });
}

void MainWindow::createActions() {
    QMenu* file = menuBar()->addMenu(QStringLiteral("&File"));
    QAction* newAction = file->addAction(QStringLiteral("&New"), this, &MainWindow::newProject);
    newAction->setShortcut(QKeySequence::New);
    QAction* open = file->addAction(QStringLiteral("&Open…"), this, [this] {
        const QString path = m_prompts.chooseFile(this, QStringLiteral("Open project"), lastDirectory(),
                                                  kProjectFilter, false);
        if (!path.isEmpty())
            openProject(path);
    });
    open->setShortcut(QKeySequence::Open);
    m_recent = new RecentFiles(file->addMenu(QStringLiteral("Open &Recent")), this);
    connect(m_recent, &RecentFiles::openRequested, this, &MainWindow::openProject);
    QAction* saveAction = file->addAction(QStringLiteral("&Save"), this, &MainWindow::save);
    saveAction->setShortcut(QKeySequence::Save);
    QAction* saveAsAction = file->addAction(QStringLiteral("Save &As…"), this, [this] { saveAs(); });
    saveAsAction->setShortcut(QKeySequence::SaveAs);
    file->addSeparator();
    QAction* import =
        file->addAction(QStringLiteral("&Import Map…"), this, &MainWindow::importMapInteractively);
    import->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_I));
    file->addSeparator();
    QAction* quit = file->addAction(QStringLiteral("&Quit"), this, &QWidget::close);
    quit->setShortcut(QKeySequence::Quit);

    QMenu* edit = menuBar()->addMenu(QStringLiteral("&Edit"));
    // What was typed into Properties and not committed is dropped first: the step is the project's.
    m_undo = edit->addAction(QStringLiteral("&Undo"), this, [this] {
        m_properties->revertFields();
        m_document->undoStack()->undo();
    });
    m_undo->setShortcut(QKeySequence::Undo);
    m_redo = edit->addAction(QStringLiteral("&Redo"), this, [this] {
        m_properties->revertFields();
        m_document->undoStack()->redo();
    });
    m_redo->setShortcuts({QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::Key_Y)});
    new UndoShortcuts(this, m_undo, m_redo, this);
    edit->addSeparator();
    QAction* remove = edit->addAction(QStringLiteral("&Delete"), this, &MainWindow::deleteSelection);
    remove->setShortcuts({QKeySequence::Delete, QKeySequence(Qt::Key_Backspace)});
    remove->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    m_view->addAction(remove);
    QAction* selectAll = edit->addAction(QStringLiteral("Select &All"), this, [this] {
        if (!m_scene)
            return;
        QList<ObjectRef> refs;
        for (const auto* item : m_scene->annotationItems())
            refs << item->ref();
        m_selection->setSelection(refs);
    });
    edit->addSeparator();
    QAction* find = edit->addAction(QStringLiteral("&Find Anything…"), this, &MainWindow::showFind);
    find->setShortcuts({QKeySequence(Qt::CTRL | Qt::Key_K), QKeySequence::Find});
    selectAll->setShortcut(QKeySequence::SelectAll);
    selectAll->setShortcutContext(Qt::WidgetWithChildrenShortcut);
    m_view->addAction(selectAll);

    QMenu* view = menuBar()->addMenu(QStringLiteral("&View"));
    QAction* zoomIn = view->addAction(QStringLiteral("Zoom &In"), m_view, &MapView::zoomIn);
    zoomIn->setShortcuts({QKeySequence::ZoomIn, QKeySequence(Qt::CTRL | Qt::Key_Equal)});
    QAction* zoomOut = view->addAction(QStringLiteral("Zoom &Out"), m_view, &MapView::zoomOut);
    zoomOut->setShortcut(QKeySequence::ZoomOut);
    QAction* fit = view->addAction(QStringLiteral("&Fit Map"), m_view, &MapView::fitMap);
    fit->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_0));
    view->addSeparator();
    m_topologyToggle = view->addAction(QStringLiteral("Show Local &Topology"));
    m_topologyToggle->setCheckable(true);
    m_topologyToggle->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_T));
    connect(m_topologyToggle, &QAction::toggled, this, [this](bool on) {
        if (m_scene)
            m_scene->setTopologyVisible(on);
    });
    // The pressure or temperature map of the open map (thesis §4.5), from a log and the robot's path.
    view->addAction(QStringLiteral("&Pressure Map…"), this, [this] {
        if (!m_scene)
            return;
        auto* dialog = new PressureLayerDialog(m_scene.get(), this);
        dialog->setAttribute(Qt::WA_DeleteOnClose);
        connect(dialog, &PressureLayerDialog::layerChanged, this, [this, dialog](const QString& mapId) {
            QuantityLayer& layer = m_quantityLayers[mapId];
            layer.grid = dialog->layer()->grid;
            layer.quantity = dialog->quantity();
            if (m_floorStack)
                m_floorStack->setQuantityLayer(mapId, &layer.grid, layer.quantity);
        });
        connect(m_scene.get(), &QObject::destroyed, dialog, &QWidget::close); // another map opened
        dialog->show();
    });
    QAction* layerToggle = view->addAction(QStringLiteral("Show Pressure &Map"));
    layerToggle->setCheckable(true);
    layerToggle->setChecked(true);
    connect(layerToggle, &QAction::toggled, this, [this](bool on) {
        if (m_scene)
            m_scene->setQuantityLayerVisible(on);
    });
    QMenu* colours = view->addMenu(QStringLiteral("&Colours"));
    auto* schemes = new QActionGroup(this);
    for (const auto& [scheme, label] :
         {std::pair{ColorScheme::Map, "&Map"}, std::pair{ColorScheme::HighContrast, "&High contrast"},
          std::pair{ColorScheme::Costmap, "&Costmap"}}) {
        QAction* a =
            colours->addAction(QString::fromUtf8(label), this, [this, s = scheme] { setColorScheme(s); });
        a->setCheckable(true);
        a->setChecked(scheme == m_scheme);
        schemes->addAction(a);
    }
    view->addSeparator();
    for (QDockWidget* dock : findChildren<QDockWidget*>())
        view->addAction(dock->toggleViewAction());

    QMenu* toolsMenu = menuBar()->addMenu(QStringLiteral("&Tools"));
    toolsMenu->addActions(m_tools->actions());

    QToolBar* mainBar = addToolBar(QStringLiteral("File"));
    mainBar->setObjectName(QStringLiteral("FileToolBar"));
    mainBar->addActions({newAction, open, saveAction});
    mainBar->addSeparator();
    mainBar->addActions({m_undo, m_redo});
    QToolBar* toolBar = addToolBar(QStringLiteral("Tools"));
    toolBar->setObjectName(QStringLiteral("ToolsToolBar"));
    toolBar->addActions(m_tools->actions());
    toolBar->addSeparator();
    toolBar->addActions({zoomIn, zoomOut, fit, m_topologyToggle});
}

void MainWindow::setDocument(std::unique_ptr<Document> document) {
    m_simulator->stop(); // its robots drive on the project that is being closed
    delete m_schedules;
    detachDocumentTools();
    m_view->setMapScene(nullptr);
    m_scene.reset();
    m_mapsFloors->setOpenMap(QString());
    m_selection->setDocument(document.get());
    m_mapsFloors->setDocument(document.get());
    m_annotations->setDocument(document.get());
    m_properties->setDocument(document.get());
    m_undoView->setStack(document->undoStack());
    m_autosaver->setDocument(document.get());
    std::swap(m_document,
              document); // the old one (if any) is destroyed on return, after its listeners moved on

    QUndoStack* stack = m_document->undoStack();
    m_undo->setEnabled(stack->canUndo());
    m_redo->setEnabled(stack->canRedo());
    connect(stack, &QUndoStack::canUndoChanged, m_undo, &QAction::setEnabled);
    connect(stack, &QUndoStack::canRedoChanged, m_redo, &QAction::setEnabled);
    // The step goes into the tooltip and status tip: a changing text would make the toolbar jump.
    connect(stack, &QUndoStack::undoTextChanged, this, [this](const QString& t) {
        m_undo->setToolTip(t.isEmpty() ? QStringLiteral("Undo") : QStringLiteral("Undo %1").arg(t));
        m_undo->setStatusTip(m_undo->toolTip());
    });
    connect(stack, &QUndoStack::redoTextChanged, this, [this](const QString& t) {
        m_redo->setToolTip(t.isEmpty() ? QStringLiteral("Redo") : QStringLiteral("Redo %1").arg(t));
        m_redo->setStatusTip(m_redo->toolTip());
    });
    connect(m_document.get(), &Document::modifiedChanged, this, &MainWindow::updateTitle);
    connect(m_document.get(), &Document::filePathChanged, this, &MainWindow::updateTitle);
    updateTitle();
    attachDocumentTools();
    m_live->setProject(m_document.get());

    // Start on the first map of the lowest floor.
    const Project& project = m_document->project();
    for (const Floor* f : project.floorsByOrder())
        if (const auto maps = project.mapsOnFloor(f->id); !maps.empty()) {
            openMap(maps.front()->id);
            return;
        }
    if (!project.maps.empty())
        openMap(project.maps.front().id);
}

void MainWindow::showEvent(QShowEvent* event) {
    QMainWindow::showEvent(event);
    if (m_layoutRestored || m_layoutApplied)
        return;
    m_layoutApplied = true;
    applyDefaultLayout();
    // Once more when the window manager has given the window its final (say, maximised) size.
    QMetaObject::invokeMethod(
        this, [this] { applyDefaultLayout(); }, Qt::QueuedConnection);
}

void MainWindow::applyDefaultLayout() {
    // Proportions that hold from 1366 × 768 to 1920 × 1080: the map keeps about half the width; the
    // Properties column is wide enough for a pose's three fields; the floors tree shows a six-floor
    // building without scrolling where there is room; Properties and the route share the right column.
    const int w = width();
    const int docksHeight = std::max(300, height() - menuBar()->height() - statusBar()->height() - 40);
    const int left = std::clamp(w * 19 / 100, 250, 400);
    const int right = std::clamp(w * 28 / 100, 360, 500);
    resizeDocks({m_mapsFloors, m_properties}, {left, right}, Qt::Horizontal);
    const int rows = 14; // six floors and eight maps
    const int rowHeight = std::max(18, m_mapsFloors->tree()->fontMetrics().height() + 6);
    const int tree = std::min(docksHeight * 48 / 100, 70 + rows * rowHeight);
    resizeDocks({m_mapsFloors, m_annotations}, {tree, docksHeight - tree}, Qt::Vertical);
    const int properties = docksHeight * 42 / 100;
    resizeDocks({m_properties, m_routeDock}, {properties, docksHeight - properties}, Qt::Vertical);
}

void MainWindow::updateTitle() {
    const QString name = m_document->filePath().isEmpty() ? QStringLiteral("Untitled")
                                                          : QFileInfo(m_document->filePath()).fileName();
    setWindowTitle(QStringLiteral("%1[*] — Waymark").arg(name));
    setWindowModified(m_document->isModified());
}

void MainWindow::newProject() {
    if (m_document && !maybeSave())
        return;
    Project project;
    project.name = QStringLiteral("New project");
    project.floors = {Floor{QStringLiteral("floor-1"), QStringLiteral("Ground floor"), 0, 0.0, std::nullopt}};
    setDocument(std::make_unique<Document>(std::move(project), QString()));
}

bool MainWindow::openProject(const QString& path) {
    if (m_document && !maybeSave())
        return false;
    const QString absolute = QFileInfo(path).absoluteFilePath();
    QString content = absolute;
    bool recovered = false;
    if (const auto when = recoverableAutosave(absolute)) {
        switch (m_prompts.askRecover(this, absolute, *when)) {
        case UserPrompts::Answer::Yes:
            content = autosavePath(absolute);
            recovered = true;
            break;
        case UserPrompts::Answer::No:
            QFile::remove(autosavePath(absolute));
            break;
        case UserPrompts::Answer::Cancel:
            return false;
        }
    }
    auto opened = openDocument(absolute, content);
    if (!opened) {
        m_prompts.showError(this, QStringLiteral("Cannot open the project"), opened.error().toString());
        return false;
    }
    setDocument(std::move(opened.value().document));
    if (recovered)
        m_document->markUnsaved();
    m_recent->add(absolute);
    rememberDirectory(absolute);
    if (!opened.value().mapProblems.isEmpty())
        m_prompts.showWarning(
            this, QStringLiteral("Some maps could not be loaded"),
            QStringLiteral("The project opened, but these maps are shown as missing until their files "
                           "are back:\n\n%1")
                .arg(opened.value().mapProblems.join(QStringLiteral("\n"))));
    statusBar()->showMessage(QStringLiteral("Opened %1").arg(absolute), 5000);
    return true;
}

bool MainWindow::save() {
    if (m_document->filePath().isEmpty())
        return saveAs();
    if (Status s = saveDocument(*m_document, m_document->filePath())) {
        m_prompts.showError(this, QStringLiteral("Cannot save"), s->toString());
        return false;
    }
    m_autosaver->discard();
    statusBar()->showMessage(QStringLiteral("Saved %1").arg(m_document->filePath()), 5000);
    return true;
}

bool MainWindow::saveAs(const QString& givenPath) {
    QString path = givenPath;
    if (path.isEmpty())
        path = m_prompts.chooseFile(this, QStringLiteral("Save project as"), lastDirectory(), kProjectFilter,
                                    true);
    if (path.isEmpty())
        return false;
    if (!path.endsWith(QStringLiteral(".waymark")))
        path += QStringLiteral(".waymark");
    m_autosaver->discard(); // the old side file, under the old name
    if (Status s = saveDocument(*m_document, path)) {
        m_prompts.showError(this, QStringLiteral("Cannot save"), s->toString());
        return false;
    }
    m_recent->add(path);
    rememberDirectory(path);
    return true;
}

bool MainWindow::maybeSave() {
    if (!m_document || !m_document->isModified())
        return true;
    const QString name =
        m_document->filePath().isEmpty() ? QStringLiteral("the untitled project") : m_document->filePath();
    switch (m_prompts.askSave(this, name)) {
    case UserPrompts::Answer::Yes:
        return save();
    case UserPrompts::Answer::No:
        m_autosaver->discard();
        return true;
    case UserPrompts::Answer::Cancel:
        return false;
    }
    return false;
}

void MainWindow::openMap(const QString& mapId) {
    if (m_scene && m_scene->mapId() == mapId)
        return;
    if (!m_document->project().find<LocalMap>(mapId))
        return;
    auto scene = std::make_unique<MapScene>(m_document.get(), m_selection, mapId);
    scene->setColorScheme(m_scheme);
    scene->setTopologyVisible(m_topologyToggle->isChecked());
    connect(scene.get(), &MapScene::mapRemoved, this, [this] {
        // Queued: the scene that asks must not be deleted inside its own signal.
        QMetaObject::invokeMethod(
            this,
            [this] {
                m_view->setMapScene(nullptr);
                m_scene.reset();
                m_mapsFloors->setOpenMap(QString());
                if (!m_document->project().maps.empty())
                    openMap(m_document->project().maps.front().id);
            },
            Qt::QueuedConnection);
    });
    m_view->setMapScene(scene.get());
    m_scene = std::move(scene);
    // Properties shows the map on screen (until an annotation is picked), never one picked before.
    m_selection->clear();
    m_selection->setCurrent(ObjectRef{ObjectKind::Map, mapId});
    m_mapsFloors->setOpenMap(mapId);
    updateTopologyOverlay();
    updateRouteOverlays();
    updateRobots();
}

FindDialog* MainWindow::showFind() {
    if (!m_find) {
        m_find = new FindDialog(m_document.get(), m_live, this);
        connect(m_find, &FindDialog::objectChosen, this, [this](const ObjectRef& ref) { jumpTo(ref); });
        connect(m_find, &FindDialog::robotChosen, this, [this](const QString& id) {
            for (const RobotStatus& r : m_live->robots())
                if (r.key.toString() == id)
                    centreOnRobot(r.key);
        });
    }
    m_find->reset();
    m_find->show();
    m_find->raise();
    m_find->activateWindow();
    return m_find;
}

ScheduleEditor* MainWindow::showSchedules() {
    if (!m_schedules)
        m_schedules = new ScheduleEditor(m_document.get(), this);
    m_schedules->show();
    m_schedules->raise();
    m_schedules->activateWindow();
    return m_schedules;
}

void MainWindow::setTopologyVisible(bool visible) {
    m_topologyToggle->setChecked(visible);
}

void MainWindow::jumpTo(const ObjectRef& ref, const QString& preferredMapId) {
    const Project& project = m_document->project();
    QString mapId = preferredMapId;
    if (ref.kind == ObjectKind::Poi) {
        if (const Poi* poi = project.find<Poi>(ref.id))
            mapId = poi->mapId;
    } else if (ref.kind == ObjectKind::SwitchingNode) {
        const SwitchingNode* node = project.find<SwitchingNode>(ref.id);
        if (node && !node->placements.contains(mapId))
            mapId = node->placements.contains(m_scene ? m_scene->mapId() : QString()) ? m_scene->mapId()
                    : node->placements.isEmpty()                                      ? QString()
                                                 : node->placements.firstKey();
    } else if (ref.kind == ObjectKind::Map) {
        mapId = ref.id;
    }
    if (!mapId.isEmpty()) {
        openMap(mapId);
        m_centralTabs->setCurrentIndex(0);
    }
    if (ref.kind == ObjectKind::Poi || ref.kind == ObjectKind::SwitchingNode) {
        m_selection->setSelection({ref});
        if (m_scene)
            if (const auto pose = m_scene->poseOf(ref))
                m_view->centerOnMapPoint({pose->x, pose->y});
    } else {
        m_selection->clear();
        m_selection->setCurrent(ref);
    }
}

void MainWindow::importMapInteractively() {
    const QString path =
        m_prompts.chooseFile(this, QStringLiteral("Import a ROS map"), lastDirectory(), kMapFilter, false);
    if (!path.isEmpty())
        importMapFile(path);
}

void MainWindow::importMapFile(const QString& path) {
    // The new map goes on the floor of the map on screen, else on the lowest floor.
    QString floorId;
    if (m_scene && m_scene->map())
        floorId = m_scene->map()->floorId;
    else if (const auto floors = m_document->project().floorsByOrder(); !floors.empty())
        floorId = floors.front()->id;
    auto id = importMap(*m_document, path, floorId);
    if (!id) {
        m_prompts.showError(this, QStringLiteral("Cannot import the map"), id.error().toString());
        return;
    }
    rememberDirectory(path);
    openMap(id.value());
}

void MainWindow::deleteSelection() {
    if (m_scene && !m_selection->selected().isEmpty())
        removeAnnotations(m_document.get(), m_scene->mapId(), m_selection->selected());
}

void MainWindow::setColorScheme(ColorScheme scheme) {
    m_scheme = scheme;
    for (QAction* a : findChildren<QAction*>())
        if (a->isCheckable() && a->actionGroup() && a->data().isValid() && a->data().toInt() == int(scheme))
            a->setChecked(true);
    if (m_scene)
        m_scene->setColorScheme(scheme);
}

QString MainWindow::lastDirectory() const {
    return QSettings().value(QStringLiteral("lastDirectory")).toString();
}

void MainWindow::rememberDirectory(const QString& file) {
    QSettings().setValue(QStringLiteral("lastDirectory"), QFileInfo(file).absolutePath());
}

void MainWindow::closeEvent(QCloseEvent* event) {
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    m_autosaver->discard();
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState(kWindowStateVersion));
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event) {
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile() && (url.path().endsWith(QStringLiteral(".waymark")) ||
                                  url.path().endsWith(QStringLiteral(".yaml")))) {
            event->acceptProposedAction();
            return;
        }
}

void MainWindow::dropEvent(QDropEvent* event) {
    for (const QUrl& url : event->mimeData()->urls()) {
        const QString path = url.toLocalFile();
        if (path.endsWith(QStringLiteral(".waymark"))) {
            openProject(path);
            break;
        }
        if (path.endsWith(QStringLiteral(".yaml")))
            importMapFile(path);
    }
    event->acceptProposedAction();
}

} // namespace waymark
