#include "gui_main.h"

#include "fleet_dock.h"
#include "main_window.h"

#include "widgets/floor_stack/floor_stack_view.h"
#include "widgets/floor_stack/vtk_gl_widget.h"
#include "widgets/map_editor/map_view.h"
#include "widgets/map_editor/route_panel.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QPainter>
#include <QSurfaceFormat>
#include <QTimer>

#include <cstdio>

namespace waymark {

int runGui(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY") &&
        qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        std::fputs("waymark: the editor needs a display (none is set). The commands run without one: see "
                   "waymark --help, or run the editor under xvfb-run.\n",
                   stderr);
        return 2;
    }
    // VTK's floor stack needs an OpenGL 3.2 core context: the default format is set before anything GL.
    QSurfaceFormat::setDefaultFormat(VtkGlWidget::defaultFormat());
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("Waymark"));
    QApplication::setApplicationName(QStringLiteral("Waymark"));
    QApplication::setApplicationVersion(QStringLiteral(WAYMARK_VERSION));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Waymark: maps for hospital logistics robots."));
    parser.addHelpOption();
    const QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                        QStringLiteral("Save a picture of the window and exit."),
                                        QStringLiteral("png"));
    const QCommandLineOption map(QStringLiteral("map"), QStringLiteral("Open this map (id)."),
                                 QStringLiteral("id"));
    const QCommandLineOption select(QStringLiteral("select"), QStringLiteral("Select this POI (name)."),
                                    QStringLiteral("name"));
    const QCommandLineOption topology(QStringLiteral("topology"), QStringLiteral("Show the local topology."));
    const QCommandLineOption size(QStringLiteral("size"), QStringLiteral("Window size."),
                                  QStringLiteral("WxH"), QStringLiteral("1400x900"));
    const QCommandLineOption colors(QStringLiteral("colors"),
                                    QStringLiteral("Colour scheme: map, high-contrast or costmap."),
                                    QStringLiteral("scheme"));
    const QCommandLineOption routeFrom(QStringLiteral("route-from"),
                                       QStringLiteral("Show the route from this POI (name)."),
                                       QStringLiteral("name"));
    const QCommandLineOption routeTo(QStringLiteral("route-to"), QStringLiteral("... to this POI (name)."),
                                     QStringLiteral("name"));
    const QCommandLineOption stack(QStringLiteral("floor-stack"), QStringLiteral("Show the 3D floor stack."));
    const QCommandLineOption simulate(
        QStringLiteral("simulate"),
        QStringLiteral("Run this many simulated robots (waymark-sim) on the project, on the socket link."),
        QStringLiteral("robots"));
    const QCommandLineOption linkPort(QStringLiteral("link-port"),
                                      QStringLiteral("Listen for robots on this loopback port (0: any free "
                                                     "one) instead of the configured one (default 7505)."),
                                      QStringLiteral("port"));
    const QCommandLineOption follow(
        QStringLiteral("follow"), QStringLiteral("Follow this robot (serial number) once it is heard from."),
        QStringLiteral("robot"));
    parser.addOptions({screenshot, map, select, topology, size, colors, routeFrom, routeTo, stack, simulate,
                       linkPort, follow});
    parser.addPositionalArgument(QStringLiteral("project"), QStringLiteral("A project to open."),
                                 QStringLiteral("[project]"));
    parser.process(app);

    bool portOk = true;
    const uint port = parser.value(linkPort).toUInt(&portOk);
    if (parser.isSet(linkPort) && (!portOk || port > 65535)) {
        std::fprintf(stderr, "waymark: --link-port: '%s' is no port number\n",
                     qPrintable(parser.value(linkPort)));
        return 2;
    }
    MainWindow window(parser.isSet(linkPort) ? std::optional<quint16>(quint16(port)) : std::nullopt);
    const QStringList wh = parser.value(size).split(QLatin1Char('x'));
    if (wh.size() == 2)
        window.resize(wh[0].toInt(), wh[1].toInt());
    if (!parser.positionalArguments().isEmpty())
        window.openProject(parser.positionalArguments().first());
    if (parser.isSet(map))
        window.openMap(parser.value(map));
    if (parser.isSet(topology))
        window.setTopologyVisible(true);
    if (parser.isSet(colors))
        if (const auto scheme = colorSchemeFromString(parser.value(colors)))
            window.setColorScheme(*scheme);
    window.show();
    if (parser.isSet(routeFrom) && parser.isSet(routeTo)) {
        const Poi* from = window.document()->project().poiByName(parser.value(routeFrom));
        const Poi* to = window.document()->project().poiByName(parser.value(routeTo));
        if (from && to) {
            window.routePanel()->setStart(from->id);
            window.routePanel()->setGoal(to->id);
            window.routePanel()->parentWidget()->show();
            window.routePanel()->parentWidget()->raise();
        }
    }
    if (parser.isSet(stack))
        window.showFloorStack();
    if (parser.isSet(select))
        if (const Poi* poi = window.document()->project().poiByName(parser.value(select)))
            window.jumpTo({ObjectKind::Poi, poi->id});
    if (parser.isSet(follow))
        window.fleetDock()->follow(parser.value(follow));
    int robots = 0;
    if (parser.isSet(simulate)) {
        robots = parser.value(simulate).toInt();
        if (robots < 1) {
            std::fprintf(stderr, "waymark: --simulate: '%s' is no number of robots\n",
                         qPrintable(parser.value(simulate)));
            return 2;
        }
        if (Status s = window.startSimulatedRobots(robots)) {
            std::fprintf(stderr, "waymark: simulated robots: %s\n", qPrintable(s->message));
            if (parser.isSet(screenshot))
                return 2;
        }
    }
    if (!parser.isSet(screenshot))
        return app.exec();

    // With simulated robots, the picture waits until they have been driving for a while.
    QTimer::singleShot(robots > 0 ? 8000 : 600, &window, [&] {
        QPixmap picture = window.grab();
        // The floor stack is a native window of its own, which a widget grab does not see.
        if (FloorStackView* stack = window.floorStack(); stack && stack->isVisible()) {
            QPainter painter(&picture);
            VtkGlWidget* gl = stack->glWidget();
            painter.drawImage(QRect(gl->mapTo(&window, QPoint()), gl->size()), gl->grabFrame());
        }
        const bool ok = picture.save(parser.value(screenshot));
        std::fprintf(ok ? stdout : stderr, "%s %s\n", ok ? "wrote" : "cannot write",
                     qPrintable(parser.value(screenshot)));
        app.exit(ok ? 0 : 2);
    });
    return app.exec();
}

} // namespace waymark
