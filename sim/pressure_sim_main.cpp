// waymark-pressure-sim: writes a simulated barometric pressure log (and optionally the stationary
// reference barometer's log and the ground truth) for `waymark floors`.
#include "pressure_simulator.h"
#include "route_run.h"
#include "segmentation_matrix.h"

#include "io/pressure_log.h"
#include "io/project_file.h"
#include "io/tum_trajectory.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <cstdio>

using namespace waymark;

namespace {

int fail(const QString& message) {
    std::fprintf(stderr, "waymark-pressure-sim: %s\n", qPrintable(message));
    return 2;
}

QJsonObject truthJson(const sim::SimulatedRun& run) {
    QJsonArray floors;
    for (const sim::SimulatedFloor& f : run.building.floors)
        floors.append(
            QJsonObject{{QStringLiteral("name"), f.name}, {QStringLiteral("elevation_m"), f.elevationM}});
    QJsonArray visits;
    for (std::size_t i = 0; i < run.visits.size(); ++i)
        visits.append(
            QJsonObject{{QStringLiteral("floor"), run.building.floors[std::size_t(run.visits[i])].name},
                        {QStringLiteral("start_s"), run.stays[i].first},
                        {QStringLiteral("end_s"), run.stays[i].second},
                        {QStringLiteral("pressure_hpa"), run.stayPressureHpa[i]}});
    QJsonArray rides;
    for (const auto& [start, end] : run.rides)
        rides.append(QJsonObject{{QStringLiteral("start_s"), start}, {QStringLiteral("end_s"), end}});
    return QJsonObject{{QStringLiteral("floors"), floors},
                       {QStringLiteral("visits"), visits},
                       {QStringLiteral("rides"), rides}};
}

} // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Simulates the barometer of a robot riding an elevator between floors and writes the "
        "log as CSV. Scenarios: steinman (the thesis's Steinman Hall run: floors 5, 6, 4, 3, 2, "
        "1 in 46.4 min), revisit (5, 6, 5), single (one floor), noise (sensor noise only), "
        "week (random stays for seven days), phone (a phone carried up six floors 0.3 hPa apart, "
        "stays of 20–40 s, 1 Hz, rounded to 0.01 hPa), route (a robot driving the POIs of --map in "
        "--project, riding an elevator at a switching node to the next floor and back; with "
        "--trajectory it writes its path as TUM beside the log). --matrix instead segments a matrix of "
        "simulated climbs (rates × stays × elevator/stairs × drift) and prints how the default "
        "segmentation did against the exact truth."));
    parser.addHelpOption();
    const QCommandLineOption out(QStringLiteral("out"), QStringLiteral("The CSV to write."),
                                 QStringLiteral("file"));
    const QCommandLineOption scenario(QStringLiteral("scenario"),
                                      QStringLiteral("steinman, revisit, single, noise or week."),
                                      QStringLiteral("name"), QStringLiteral("steinman"));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Random seed."), QStringLiteral("n"),
                                  QStringLiteral("1"));
    const QCommandLineOption rate(QStringLiteral("rate"), QStringLiteral("Samples per second."),
                                  QStringLiteral("hz"), QStringLiteral("1"));
    const QCommandLineOption noise(QStringLiteral("noise-pa"), QStringLiteral("Sensor noise σ in Pa."),
                                   QStringLiteral("pa"), QStringLiteral("1.5"));
    const QCommandLineOption drift(QStringLiteral("drift-hpa-per-day"), QStringLiteral("Weather drift."),
                                   QStringLiteral("hpa"), QStringLiteral("1"));
    const QCommandLineOption format(QStringLiteral("format"),
                                    QStringLiteral("waymark, phyphox or sensor-logger."),
                                    QStringLiteral("name"), QStringLiteral("waymark"));
    const QCommandLineOption reference(QStringLiteral("reference"),
                                       QStringLiteral("Also write the stationary reference barometer's log."),
                                       QStringLiteral("file"));
    const QCommandLineOption truth(
        QStringLiteral("truth"),
        QStringLiteral("Also write the ground truth (floors, visits, rides) as JSON."),
        QStringLiteral("file"));
    const QCommandLineOption noHvac(QStringLiteral("no-hvac"),
                                    QStringLiteral("No HVAC spikes in the cabin."));
    const QCommandLineOption stairs(QStringLiteral("stairs"),
                                    QStringLiteral("Change floors on the stairs instead of the elevator."));
    const QCommandLineOption matrix(QStringLiteral("matrix"),
                                    QStringLiteral("Print the segmentation matrix (no log is written)."));
    const QCommandLineOption tolerance(QStringLiteral("tolerance"),
                                       QStringLiteral("Boundary tolerance of the matrix (s, default 2)."),
                                       QStringLiteral("s"), QStringLiteral("2"));
    const QCommandLineOption project(QStringLiteral("project"),
                                     QStringLiteral("The project whose routes the route scenario drives."),
                                     QStringLiteral("file"));
    const QCommandLineOption mapId(
        QStringLiteral("map"), QStringLiteral("The map of the route scenario (id)."), QStringLiteral("id"));
    const QCommandLineOption trajectory(QStringLiteral("trajectory"),
                                        QStringLiteral("Write the route scenario's path (TUM) here."),
                                        QStringLiteral("file"));
    parser.addOptions({out, scenario, seed, rate, noise, drift, format, reference, truth, noHvac, stairs,
                       matrix, tolerance, project, mapId, trajectory});
    parser.process(app);
    if (parser.isSet(matrix)) {
        sim::MatrixSpec spec;
        spec.seed = parser.value(seed).toULongLong();
        const auto cells = sim::evaluateMatrix(spec);
        std::fputs(qPrintable(sim::matrixTable(cells, parser.value(tolerance).toDouble())), stdout);
        return 0;
    }
    if (!parser.isSet(out))
        return fail(QStringLiteral("--out <file> is required (see --help)"));

    sim::PressureSimOptions options;
    bool ok = true;
    options.seed = parser.value(seed).toULongLong(&ok);
    bool ok2 = true, ok3 = true, ok4 = true;
    options.rateHz = parser.value(rate).toDouble(&ok2);
    options.sensorNoisePa = parser.value(noise).toDouble(&ok3);
    options.driftHpaPerDay = parser.value(drift).toDouble(&ok4);
    if (!ok || !ok2 || !ok3 || !ok4 || options.rateHz <= 0 || options.rateHz > 1000 ||
        options.sensorNoisePa < 0)
        return fail(QStringLiteral(
            "--seed, --rate, --noise-pa and --drift-hpa-per-day take numbers (rate 0–1000 Hz)"));
    options.hvacSpikes = !parser.isSet(noHvac);
    if (parser.isSet(stairs))
        options.transport = sim::Transport::Stairs;

    PressureLogFormat logFormat = PressureLogFormat::Waymark;
    const QString f = parser.value(format);
    if (f == QLatin1String("phyphox"))
        logFormat = PressureLogFormat::Phyphox;
    else if (f == QLatin1String("sensor-logger"))
        logFormat = PressureLogFormat::SensorLogger;
    else if (f != QLatin1String("waymark"))
        return fail(QStringLiteral("unknown format '%1' (waymark, phyphox, sensor-logger)").arg(f));

    const QString name = parser.value(scenario);
    sim::SimulatedRun run;
    if (name == QLatin1String("steinman")) {
        run = sim::simulateSteinmanHall(options);
    } else if (name == QLatin1String("revisit")) {
        run = sim::simulateRun(
            sim::steinmanHall(),
            {sim::steinmanFloorIndex(5), sim::steinmanFloorIndex(6), sim::steinmanFloorIndex(5)},
            {300, 240, 300}, options);
    } else if (name == QLatin1String("single")) {
        run = sim::simulateSingleFloor(900, options);
    } else if (name == QLatin1String("noise")) {
        run.log = sim::simulateNoiseOnly(900, options);
    } else if (name == QLatin1String("phone")) {
        sim::PressureSimOptions phone = sim::phoneOptions(options.seed);
        phone.transport = options.transport;
        phone.hvacSpikes = options.hvacSpikes;
        if (parser.isSet(rate))
            phone.rateHz = options.rateHz;
        if (parser.isSet(noise))
            phone.sensorNoisePa = options.sensorNoisePa;
        if (parser.isSet(drift))
            phone.driftHpaPerDay = options.driftHpaPerDay;
        run = sim::simulateClimb(sim::evenBuilding(6, 0.3), 20, 40, phone);
    } else if (name == QLatin1String("route")) {
        if (!parser.isSet(project) || !parser.isSet(mapId))
            return fail(QStringLiteral("the route scenario needs --project <file> and --map <id>"));
        auto loaded = readProjectFile(parser.value(project));
        if (!loaded)
            return fail(loaded.error().toString());
        for (const Error& e : loadProjectMaps(loaded.value(), parser.value(project)))
            std::fprintf(stderr, "waymark-pressure-sim: %s\n", qPrintable(e.toString()));
        auto route = sim::simulateRouteRun(loaded.value(), parser.value(mapId), options);
        if (!route)
            return fail(route.error().toString());
        run = std::move(route.value().run);
        if (parser.isSet(trajectory))
            if (auto e = writeTumTrajectory(parser.value(trajectory), route.value().path,
                                            QStringLiteral("waymark-pressure-sim route run")))
                return fail(e->toString());
    } else if (name == QLatin1String("week")) {
        run = sim::simulateLongRun(7 * 86400.0, options);
    } else {
        return fail(
            QStringLiteral("unknown scenario '%1' (steinman, revisit, single, noise, week, phone, route)")
                .arg(name));
    }

    if (auto e = writePressureLog(parser.value(out), run.log, logFormat))
        return fail(e->toString());
    if (parser.isSet(reference)) {
        if (run.reference.empty())
            return fail(QStringLiteral("the %1 scenario has no reference barometer").arg(name));
        if (auto e = writePressureLog(parser.value(reference), run.reference, logFormat))
            return fail(e->toString());
    }
    if (parser.isSet(truth)) {
        QSaveFile file(parser.value(truth));
        if (!file.open(QIODevice::WriteOnly) ||
            file.write(QJsonDocument(truthJson(run)).toJson(QJsonDocument::Indented)) < 0 || !file.commit())
            return fail(QStringLiteral("cannot write %1").arg(parser.value(truth)));
    }
    std::fprintf(stderr, "waymark-pressure-sim: %s: %zu samples, %.1f min, %zu floor visit(s)\n",
                 qPrintable(parser.value(out)), run.log.size(), run.log.durationS() / 60.0,
                 run.visits.size());
    return 0;
}
