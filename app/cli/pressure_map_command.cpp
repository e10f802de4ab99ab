#include "cli.h"
#include "cli_support.h"
#include "commands.h"

#include "io/pressure_log.h"
#include "io/pressure_map_image.h"
#include "io/tum_trajectory.h"
#include "model/floor_segmentation.h"
#include "model/pressure_drift.h"
#include "model/pressure_map.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

namespace waymark::cli {

namespace {

constexpr const char* kCommand = "pressure-map";

QJsonArray candidatesJson(const PressureMap& m, const Segmentation& s) {
    QJsonArray list;
    for (std::size_t k = 0; k < m.candidates.size(); ++k) {
        const ElevatorCandidate& c = m.candidates[k];
        QJsonArray rides;
        for (std::size_t i = 0; i < c.rides.size(); ++i) {
            const auto [from, to] = c.floorsJoined[i];
            rides.append(QJsonObject{{QStringLiteral("start_s"), c.rides[i].first},
                                     {QStringLiteral("end_s"), c.rides[i].second},
                                     {QStringLiteral("from_floor"), from},
                                     {QStringLiteral("to_floor"), to},
                                     {QStringLiteral("from_hpa"), s.floors[std::size_t(from)].meanHpa},
                                     {QStringLiteral("to_hpa"), s.floors[std::size_t(to)].meanHpa}});
        }
        list.append(QJsonObject{{QStringLiteral("id"), int(k + 1)},
                                {QStringLiteral("x"), c.x},
                                {QStringLiteral("y"), c.y},
                                {QStringLiteral("spread_m"), c.spreadM},
                                {QStringLiteral("rides"), rides}});
    }
    return list;
}

} // namespace

int runPressureMap(const QStringList& args) {
    QCommandLineParser parser;
    const QCommandLineOption mapId(
        QStringLiteral("map"), QStringLiteral("The local map the path is on (id)."), QStringLiteral("id"));
    const QCommandLineOption logOption(QStringLiteral("log"), QStringLiteral("The pressure log (CSV)."),
                                       QStringLiteral("csv"));
    const QCommandLineOption trajectory(
        QStringLiteral("trajectory"),
        QStringLiteral("The robot's path (TUM: timestamp tx ty tz qx qy qz qw)."), QStringLiteral("txt"));
    const QCommandLineOption reference(
        QStringLiteral("reference"),
        QStringLiteral("A stationary reference barometer's log: removes the weather."),
        QStringLiteral("csv"));
    const QCommandLineOption quantity(QStringLiteral("quantity"), QStringLiteral("pressure or temperature."),
                                      QStringLiteral("name"), QStringLiteral("pressure"));
    const QCommandLineOption outPng(QStringLiteral("out"), QStringLiteral("The PNG to write."),
                                    QStringLiteral("png"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON instead of text."));
    const QCommandLineOption radius(QStringLiteral("radius"),
                                    QStringLiteral("Radius each sample covers (m, default 1)."),
                                    QStringLiteral("m"));
    const QCommandLineOption cell(QStringLiteral("cell"),
                                  QStringLiteral("Layer cell size (m, default 0.25)."), QStringLiteral("m"));
    const QCommandLineOption floor(
        QStringLiteral("floor"),
        QStringLiteral("The floor (order, 0 = lowest) whose samples make the layer; "
                       "default the one with the most samples on the path."),
        QStringLiteral("n"));
    const QCommandLineOption opacity(QStringLiteral("opacity"),
                                     QStringLiteral("Of the layer (0–1, default 0.8)."), QStringLiteral("a"));
    parser.addOptions(
        {mapId, logOption, trajectory, reference, quantity, outPng, json, radius, cell, floor, opacity});
    parser.addPositionalArgument(QStringLiteral("project"),
                                 QStringLiteral("A Waymark project file (.waymark)."));
    if (auto code = parseArguments(
            parser, kCommand,
            QStringLiteral(
                "Maps the pressure (weather removed with --reference) or the temperature along a "
                "robot's path onto a map (thesis §4.5): samples placed where the path was at their "
                "time, spread over a radius onto a grid, drawn with a colour legend; and lists "
                "the elevator candidates, where the floor changed while the robot stood still."),
            args, 1))
        return *code;
    for (const QCommandLineOption* o : {&mapId, &logOption, &trajectory, &outPng})
        if (!parser.isSet(*o)) {
            err() << "waymark pressure-map: --" << o->names().first() << " is required\n";
            return UsageOrIo;
        }
    PressureMapParameters params;
    if (parser.value(quantity) == QLatin1String("temperature"))
        params.quantity = MapQuantity::Temperature;
    else if (parser.value(quantity) != QLatin1String("pressure")) {
        err() << "waymark pressure-map: unknown quantity '" << parser.value(quantity)
              << "' (pressure, temperature)\n";
        return UsageOrIo;
    }
    PressureMapImageOptions imageOptions;
    imageOptions.map.legend = false;
    bool numbersOk = true;
    auto number = [&](const QCommandLineOption& o, double& target) {
        if (!parser.isSet(o))
            return;
        bool ok = false;
        target = parser.value(o).toDouble(&ok);
        if (!ok) {
            err() << "waymark pressure-map: --" << o.names().first() << " takes a number, not '"
                  << parser.value(o) << "'\n";
            numbersOk = false;
        }
    };
    number(radius, params.radiusM);
    number(cell, params.cellM);
    number(opacity, imageOptions.opacity);
    double floorOrder = -1;
    number(floor, floorOrder);
    params.floorOrder = int(floorOrder);
    if (!numbersOk)
        return UsageOrIo;

    int exitCode = Success;
    auto loaded = loadProject(kCommand, parser.positionalArguments().first(), exitCode);
    if (!loaded)
        return exitCode;
    const LocalMap* map = loaded->project.find<LocalMap>(parser.value(mapId));
    if (!map) {
        QStringList ids;
        for (const LocalMap& m : loaded->project.maps)
            ids << m.id;
        err() << "waymark pressure-map: no map '" << parser.value(mapId)
              << "' in the project (maps: " << ids.join(QStringLiteral(", ")) << ")\n";
        return UsageOrIo;
    }
    if (!map->grid) {
        for (const Error& e : loaded->mapErrors)
            printError(kCommand, e);
        return Failed;
    }
    auto log = readPressureLogFor(kCommand, parser.value(logOption), exitCode);
    if (!log)
        return exitCode;
    PressureSeries series = std::move(log->series); // a week at 10 Hz is 100 MB: moved, not copied
    if (parser.isSet(reference)) {
        auto ref = readPressureLogFor(kCommand, parser.value(reference), exitCode);
        if (!ref)
            return exitCode;
        auto corrected = correctDrift(series, ref->series);
        if (!corrected) {
            Error e = corrected.error();
            e.file = parser.value(reference);
            printError(kCommand, e);
            return Failed;
        }
        series = std::move(corrected.value().corrected);
    }
    auto segmented = segmentPressure(series);
    if (!segmented) {
        Error e = segmented.error();
        e.file = parser.value(logOption);
        printError(kCommand, e);
        return Failed;
    }
    auto path = readTumTrajectory(parser.value(trajectory));
    if (!path) {
        printError(kCommand, path.error());
        return exitCodeFor(path.error());
    }
    auto built = buildPressureMap(series, path.value(), segmented.value(), params);
    if (!built) {
        Error e = built.error();
        e.file = parser.value(logOption);
        printError(kCommand, e);
        return Failed;
    }
    const PressureMap& m = built.value();
    for (const QString& note : m.notes)
        err() << "waymark pressure-map: " << note << '\n';
    const QImage image =
        renderPressureMap(loaded->project, *map, m, path.value(), params.quantity, imageOptions);
    QSaveFile file(parser.value(outPng));
    if (!file.open(QIODevice::WriteOnly) || !image.save(&file, "PNG") || !file.commit()) {
        err() << "waymark pressure-map: cannot write " << parser.value(outPng) << '\n';
        return UsageOrIo;
    }

    const QuantityGrid& g = m.grid;
    const bool pressure = params.quantity == MapQuantity::Pressure;
    if (parser.isSet(json)) {
        const QJsonObject o{{QStringLiteral("map"), map->id},
                            {QStringLiteral("image"), QFileInfo(parser.value(outPng)).absoluteFilePath()},
                            {QStringLiteral("quantity"),
                             pressure ? QStringLiteral("pressure") : QStringLiteral("temperature")},
                            {QStringLiteral("unit"), pressure ? QStringLiteral("hPa") : QStringLiteral("°C")},
                            {QStringLiteral("weather_removed"), parser.isSet(reference)},
                            {QStringLiteral("aligned_by_clock"), m.alignedByClock},
                            {QStringLiteral("floor"), m.floorOrder},
                            {QStringLiteral("floors"), int(segmented.value().floors.size())},
                            {QStringLiteral("samples"), qint64(series.size())},
                            {QStringLiteral("samples_on_path"), qint64(m.samplesMatched)},
                            {QStringLiteral("samples_used"), qint64(m.samplesUsed)},
                            {QStringLiteral("samples_off_path"), qint64(m.samplesOffPath)},
                            {QStringLiteral("grid"),
                             QJsonObject{{QStringLiteral("origin"), QJsonArray{g.originX, g.originY}},
                                         {QStringLiteral("cell_m"), g.cellM},
                                         {QStringLiteral("radius_m"), params.radiusM},
                                         {QStringLiteral("width"), g.width},
                                         {QStringLiteral("height"), g.height},
                                         {QStringLiteral("cells_with_value"), qint64(g.cellsWithValue)},
                                         {QStringLiteral("min"), g.min},
                                         {QStringLiteral("max"), g.max},
                                         {QStringLiteral("mean"), g.mean},
                                         {QStringLiteral("stddev"), g.stddev}}},
                            {QStringLiteral("elevator_candidates"), candidatesJson(m, segmented.value())},
                            {QStringLiteral("notes"), QJsonArray::fromStringList(log->notes + m.notes)}};
        out() << QJsonDocument(o).toJson(QJsonDocument::Indented);
        return Success;
    }
    const int decimals = pressure ? 3 : 2;
    const QString unit = pressure ? QStringLiteral("hPa") : QStringLiteral("°C");
    out() << "map:        " << map->id << " → " << QFileInfo(parser.value(outPng)).absoluteFilePath() << '\n'
          << "samples:    " << series.size() << ", " << m.samplesMatched << " on the path, " << m.samplesUsed
          << " on floor " << m.floorOrder << " (" << (m.alignedByClock ? "by clock" : "by start") << ")\n"
          << "grid:       " << g.width << " x " << g.height << " cells of " << g.cellM << " m, "
          << g.cellsWithValue << " with a value\n"
          << (pressure ? "pressure:   " : "temperature: ") << QString::number(g.min, 'f', decimals) << " – "
          << QString::number(g.max, 'f', decimals) << ' ' << unit << ", mean "
          << QString::number(g.mean, 'f', decimals) << ", σ " << QString::number(g.stddev, 'f', decimals + 1)
          << '\n'
          << "elevators:  " << m.candidates.size() << " candidate(s)\n";
    for (std::size_t k = 0; k < m.candidates.size(); ++k) {
        const ElevatorCandidate& c = m.candidates[k];
        QStringList joins;
        for (const auto& [from, to] : c.floorsJoined)
            joins << QStringLiteral("%1→%2").arg(from).arg(to);
        out() << "  " << (k + 1) << ": (" << QString::number(c.x, 'f', 2) << ", "
              << QString::number(c.y, 'f', 2) << ") m, " << c.rides.size() << " ride(s), floors "
              << joins.join(QStringLiteral(", ")) << '\n';
    }
    return Success;
}

} // namespace waymark::cli
