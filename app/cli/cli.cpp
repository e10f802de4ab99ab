#include "cli.h"

#include "commands.h"

#include <QFileInfo>

#include <cstdio>

namespace waymark::cli {

const std::vector<Command>& commands() {
    static const std::vector<Command> table{
        {"map-info", "Size, resolution, origin and cell counts of a ROS map YAML", runMapInfo},
        {"validate", "Check a project: files, ids, names, annotations inside their maps", runValidate},
        {"export", "Write annotated map images and a JSON summary of a project", runExport},
        {"monitor", "Watch a fleet over VDA 5050 (MQTT or the socket link) and report what it saw",
         runMonitor},
        {"doorplates", "Write verified doorplates (Data Matrix or QR vCards) for POIs to a PDF",
         runDoorplates},
        {"markers", "Write verified ArUco ceiling markers for switching nodes to a PDF", runMarkers},
        {"tag", "Write one verified Data Matrix or QR code at exact size (PNG, SVG, PDF)", runTag},
        {"floors", "Floors, their order and elevations from a barometric pressure log", runFloors},
        {"pressure-map", "Pressure or temperature along a robot's path as a map layer; elevator candidates",
         runPressureMap},
        {"render-stack", "Render the floor stack of a project to a PNG (VTK, offscreen)", runRenderStack},
        {"route", "Plan the fastest route between two POIs at a departure time", runRoute},
        {"topology", "Write the global topology as JSON, GraphViz DOT or Nav2 route-graph GeoJSON",
         runTopology},
        {"align", "Place each floor's maps in one frame from their shared tags", runAlign},
        {"annotate", "Place a map's POIs and switching nodes from an exploration run's camera frames",
         runAnnotate},
        {"decode", "Every Data Matrix, QR code and ArUco marker in images, with sub-pixel corners",
         runDecode},
        {"localize", "A robot's pose on the map from the known codes its camera sees", runLocalize},
    };
    return table;
}

const Command* findCommand(const QString& name) {
    for (const Command& c : commands())
        if (name == QLatin1String(c.name))
            return &c;
    return nullptr;
}

QTextStream& out() {
    static QTextStream stream(stdout);
    return stream;
}

QTextStream& err() {
    static QTextStream stream(stderr);
    return stream;
}

namespace {

void printHelp() {
    out() << "Usage: waymark [<project.waymark>]        open the editor\n"
             "       waymark <command> [options...]     run a command without a display\n\n"
             "Commands:\n";
    for (const Command& c : commands())
        out() << "  " << QString::fromLatin1(c.name).leftJustified(12) << ' ' << c.summary << '\n';
    out() << "\nRun 'waymark <command> --help' for a command's options.\n"
             "Exit codes: 0 success, 1 the input is bad or the check failed, 2 usage or I/O error.\n";
    out().flush();
}

} // namespace

bool wantsCommandLine(const QStringList& arguments) {
    if (arguments.size() < 2)
        return false;
    const QString& first = arguments.at(1);
    if (findCommand(first) || first == QLatin1String("--help") || first == QLatin1String("-h") ||
        first == QLatin1String("--version") || first == QLatin1String("-v"))
        return true;
    // Anything else that is neither an option of the window nor a project to open is a mistyped command.
    return !first.startsWith(QLatin1Char('-')) && !first.endsWith(QLatin1String(".waymark")) &&
           !QFileInfo::exists(first);
}

int run(const QStringList& arguments) {
    const QString first = arguments.value(1);
    if (first == QLatin1String("--help") || first == QLatin1String("-h")) {
        printHelp();
        return Success;
    }
    if (first == QLatin1String("--version") || first == QLatin1String("-v")) {
        out() << "waymark " << WAYMARK_VERSION << '\n';
        out().flush();
        return Success;
    }
    const Command* command = findCommand(first);
    if (!command) {
        err() << "waymark: unknown command '" << first << "' (see waymark --help)\n";
        err().flush();
        return UsageOrIo;
    }
    const int code = command->run(arguments.mid(2));
    out().flush();
    err().flush();
    return code;
}

} // namespace waymark::cli
