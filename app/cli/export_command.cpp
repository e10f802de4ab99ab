#include "cli.h"
#include "cli_support.h"
#include "commands.h"

#include "io/map_image_renderer.h"
#include "io/project_summary.h"

#include <QDir>
#include <QJsonDocument>
#include <QSaveFile>

namespace waymark::cli {

namespace {

bool saveAtomically(const QString& path, const QByteArray& data) {
    QSaveFile file(path);
    return file.open(QIODevice::WriteOnly) && file.write(data) == data.size() && file.commit();
}

bool saveImageAtomically(const QString& path, const QImage& image) {
    QSaveFile file(path);
    return file.open(QIODevice::WriteOnly) && image.save(&file, "PNG") && file.commit();
}

} // namespace

int runExport(const QStringList& args) {
    QCommandLineParser parser;
    const QCommandLineOption outDir(
        QStringLiteral("out"), QStringLiteral("Output folder (created if missing)."), QStringLiteral("dir"));
    const QCommandLineOption scheme(QStringLiteral("colors"),
                                    QStringLiteral("Colour scheme: map, high-contrast or costmap."),
                                    QStringLiteral("scheme"), QStringLiteral("map"));
    parser.addOptions({outDir, scheme});
    parser.addPositionalArgument(QStringLiteral("project"),
                                 QStringLiteral("A Waymark project file (.waymark)."));
    if (auto code =
            parseArguments(parser, "export",
                           QStringLiteral("Writes <dir>/maps/<map-id>.png, each grid with its POIs (named "
                                          "arrows) and switching nodes (tag squares with their ids), and "
                                          "<dir>/project.json, a summary of floors, maps, POIs and switching "
                                          "nodes with poses in metres and radians."),
                           args, 1))
        return *code;
    if (!parser.isSet(outDir)) {
        err() << "waymark export: --out <dir> is required\n";
        return UsageOrIo;
    }
    const auto colors = colorSchemeFromString(parser.value(scheme));
    if (!colors) {
        err() << "waymark export: unknown colour scheme '" << parser.value(scheme)
              << "' (map, high-contrast, costmap)\n";
        return UsageOrIo;
    }

    int exitCode = Success;
    auto loaded = loadProject("export", parser.positionalArguments().first(), exitCode);
    if (!loaded)
        return exitCode;

    const QDir dir(parser.value(outDir));
    if (!QDir().mkpath(dir.filePath(QStringLiteral("maps")))) {
        err() << "waymark export: cannot create " << dir.filePath(QStringLiteral("maps")) << '\n';
        return UsageOrIo;
    }
    for (const Error& e : loaded->mapErrors) {
        printError("export", e);
        exitCode = Failed;
    }
    MapImageOptions options;
    options.scheme = *colors;
    for (const LocalMap& map : loaded->project.maps) {
        if (!map.grid)
            continue;
        const QString path = dir.filePath(QStringLiteral("maps/%1.png").arg(map.id));
        if (!saveImageAtomically(path, renderAnnotatedMap(loaded->project, map, options))) {
            err() << "waymark export: cannot write " << path << '\n';
            return UsageOrIo;
        }
        out() << "wrote " << path << '\n';
    }
    const QString summaryPath = dir.filePath(QStringLiteral("project.json"));
    if (!saveAtomically(summaryPath,
                        QJsonDocument(projectSummary(loaded->project)).toJson(QJsonDocument::Indented))) {
        err() << "waymark export: cannot write " << summaryPath << '\n';
        return UsageOrIo;
    }
    out() << "wrote " << summaryPath << '\n';
    return exitCode;
}

} // namespace waymark::cli
