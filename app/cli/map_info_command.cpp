#include "cli.h"
#include "cli_support.h"
#include "commands.h"

#include "io/ros_map.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace waymark::cli {

int runMapInfo(const QStringList& args) {
    QCommandLineParser parser;
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON instead of text."));
    parser.addOption(json);
    parser.addPositionalArgument(QStringLiteral("map.yaml"), QStringLiteral("A ROS map_server map YAML."));
    if (auto code = parseArguments(
            parser, "map-info",
            QStringLiteral("Prints the size, resolution and origin of a map and how many of its "
                           "cells are free, occupied, unknown or partial after the YAML's "
                           "thresholds are applied."),
            args, 1))
        return *code;

    const QString path = parser.positionalArguments().first();
    if (!QFileInfo(path).isFile()) {
        err() << "waymark map-info: " << path << ": no such file\n";
        return UsageOrIo;
    }
    auto loaded = loadRosMap(path);
    if (!loaded) {
        printError("map-info", loaded.error());
        return exitCodeFor(loaded.error());
    }
    const RosMap& map = loaded.value();
    const OccupancyGrid& g = map.grid;
    const CellCounts c = g.countCells();

    if (parser.isSet(json)) {
        const QJsonObject o{
            {QStringLiteral("file"), QFileInfo(path).absoluteFilePath()},
            {QStringLiteral("image"), map.imagePath},
            {QStringLiteral("mode"), toString(map.metadata.mode)},
            {QStringLiteral("width"), g.width()},
            {QStringLiteral("height"), g.height()},
            {QStringLiteral("resolution"), g.resolution()},
            {QStringLiteral("origin"), QJsonArray{g.origin().x, g.origin().y, g.origin().theta}},
            {QStringLiteral("free"), qint64(c.free)},
            {QStringLiteral("occupied"), qint64(c.occupied)},
            {QStringLiteral("unknown"), qint64(c.unknown)},
            {QStringLiteral("partial"), qint64(c.partial)}};
        out() << QJsonDocument(o).toJson(QJsonDocument::Indented);
        return Success;
    }

    const double total = double(g.cellCount());
    auto line = [&](const char* label, std::size_t n) {
        out() << QString::fromLatin1(label).leftJustified(12) << QString::number(n).rightJustified(12)
              << "  (" << QString::number(100.0 * double(n) / total, 'f', 1) << " %)\n";
    };
    const MapMetadata& m = map.metadata;
    out() << "map:        " << QFileInfo(path).absoluteFilePath() << '\n'
          << "image:      " << map.imagePath << '\n'
          << "size:       " << g.width() << " x " << g.height() << " cells ("
          << QString::number(g.width() * g.resolution(), 'f', 2) << " m x "
          << QString::number(g.height() * g.resolution(), 'f', 2) << " m)\n"
          << "resolution: " << g.resolution() << " m/cell\n"
          << "origin:     [" << g.origin().x << ", " << g.origin().y << ", " << g.origin().theta << "]\n"
          << "mode:       " << toString(m.mode) << " (negate " << (m.negate ? 1 : 0) << ", occupied_thresh "
          << m.occupiedThresh << ", free_thresh " << m.freeThresh << ")\n";
    line("free:", c.free);
    line("occupied:", c.occupied);
    line("unknown:", c.unknown);
    line("partial:", c.partial);
    return Success;
}

} // namespace waymark::cli
