#include "cli.h"
#include "cli_support.h"
#include "commands.h"

#include "io/pressure_log.h"
#include "model/floor_segmentation.h"
#include "model/pressure_drift.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace waymark::cli {

namespace {

constexpr const char* kCommand = "floors";

QString clock(double seconds) {
    const int total = int(seconds);
    return QStringLiteral("%1:%2")
        .arg(total / 60)
        .arg(seconds - (total / 60) * 60, 4, 'f', 1, QLatin1Char('0'));
}

} // namespace

int runFloors(const QStringList& args) {
    QCommandLineParser parser;
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print JSON instead of text."));
    const QCommandLineOption reference(
        QStringLiteral("reference"),
        QStringLiteral("A stationary reference barometer's log recorded at the "
                       "same time: removes the weather's drift first."),
        QStringLiteral("ref.csv"));
    const QCommandLineOption method(
        QStringLiteral("method"),
        QStringLiteral("changepoint (change points of the mean, boundaries refined on the raw "
                       "samples; the default), robust (smoothed ΔP, median/MAD noise, minimum "
                       "plateau) or thesis (smoothed ΔP over one global mean + k·σ)."),
        QStringLiteral("name"), QStringLiteral("changepoint"));
    const QCommandLineOption alpha(QStringLiteral("alpha"),
                                   QStringLiteral("Smoothing constant α per sample (robust, thesis)."),
                                   QStringLiteral("a"));
    const QCommandLineOption gamma(QStringLiteral("gamma"),
                                   QStringLiteral("Trend smoothing constant γ per sample (robust, thesis)."),
                                   QStringLiteral("g"));
    const QCommandLineOption k(QStringLiteral("k"), QStringLiteral("k in the threshold location + k·scale."),
                               QStringLiteral("k"));
    const QCommandLineOption mergeGap(
        QStringLiteral("merge-gap"),
        QStringLiteral("Transition runs closer than this are one (s, default 5)."), QStringLiteral("s"));
    const QCommandLineOption sameFloor(
        QStringLiteral("same-floor-hpa"),
        QStringLiteral("Segments closer than this are one floor (default 0.12)."), QStringLiteral("hpa"));
    const QCommandLineOption minPlateau(QStringLiteral("min-plateau"),
                                        QStringLiteral("Shortest stay that counts as a floor (s)."),
                                        QStringLiteral("s"));
    const QCommandLineOption temperature(QStringLiteral("temperature"),
                                         QStringLiteral("Air temperature for the elevations (°C; default the "
                                                        "log's, else 15)."),
                                         QStringLiteral("celsius"));
    parser.addOptions(
        {json, reference, method, alpha, gamma, k, mergeGap, sameFloor, minPlateau, temperature});
    parser.addPositionalArgument(QStringLiteral("pressure.csv"),
                                 QStringLiteral("A barometric pressure log (CSV)."));
    if (auto code = parseArguments(
            parser, kCommand,
            QStringLiteral(
                "Finds the floor transitions, the floors, their order and elevations in a barometric "
                "pressure log recorded while riding between floors. Times are seconds from the "
                "log's first sample; elevations are metres above the lowest floor."),
            args, 1))
        return *code;

    SegmentationParameters params;
    const auto m = thresholdMethodFromString(parser.value(method));
    if (!m) {
        err() << "waymark floors: unknown method '" << parser.value(method)
              << "' (changepoint, robust, thesis)\n";
        return UsageOrIo;
    }
    params.method = *m;
    bool numbersOk = true;
    auto number = [&](const QCommandLineOption& o) -> std::optional<double> {
        if (!parser.isSet(o))
            return std::nullopt;
        bool ok = false;
        const double v = parser.value(o).toDouble(&ok);
        if (!ok) {
            err() << "waymark floors: --" << o.names().first() << " takes a number, not '" << parser.value(o)
                  << "'\n";
            numbersOk = false;
        }
        return v;
    };
    params.alpha = number(alpha);
    params.gamma = number(gamma);
    params.k = number(k);
    params.mergeGapS = number(mergeGap).value_or(params.mergeGapS);
    params.sameFloorHpa = number(sameFloor).value_or(params.sameFloorHpa);
    params.minPlateauS = number(minPlateau);
    if (const auto c = number(temperature))
        params.temperatureK = *c + 273.15;
    if (!numbersOk)
        return UsageOrIo;

    int exitCode = Success;
    const QString path = parser.positionalArguments().first();
    auto log = readPressureLogFor(kCommand, path, exitCode);
    if (!log)
        return exitCode;
    const PressureSeries* series = &log->series; // a week at 10 Hz is 100 MB: not copied
    std::optional<DriftCorrection> drift;
    if (parser.isSet(reference)) {
        auto ref = readPressureLogFor(kCommand, parser.value(reference), exitCode);
        if (!ref)
            return exitCode;
        auto corrected = correctDrift(*series, ref->series);
        if (!corrected) {
            Error e = corrected.error();
            e.file = parser.value(reference);
            printError(kCommand, e);
            return Failed;
        }
        for (const QString& note : corrected.value().notes)
            err() << "waymark floors: reference: " << note << '\n';
        drift = std::move(corrected).value();
        series = &drift->corrected;
    }

    auto segmented = segmentPressure(*series, params);
    if (!segmented) {
        Error e = segmented.error();
        e.file = path;
        printError(kCommand, e);
        return Failed;
    }
    const Segmentation& s = segmented.value();
    for (const QString& note : s.notes)
        err() << "waymark floors: " << note << '\n';

    if (parser.isSet(json)) {
        QJsonArray transitions;
        for (const Transition& t : s.transitions)
            transitions.append(
                QJsonObject{{QStringLiteral("start_s"), t.startS}, {QStringLiteral("end_s"), t.endS}});
        QJsonArray floors;
        for (const DetectedFloor& f : s.floors) {
            QJsonArray spans;
            for (const auto& [start, end] : f.spans)
                spans.append(QJsonArray{start, end});
            floors.append(QJsonObject{{QStringLiteral("order"), f.order},
                                      {QStringLiteral("mean_hpa"), f.meanHpa},
                                      {QStringLiteral("stddev_hpa"), f.stddevHpa},
                                      {QStringLiteral("elevation_m"), f.elevationM},
                                      {QStringLiteral("duration_s"), f.durationS},
                                      {QStringLiteral("spans"), spans}});
        }
        QJsonObject o{{QStringLiteral("file"), QFileInfo(path).absoluteFilePath()},
                      {QStringLiteral("samples"), qint64(series->size())},
                      {QStringLiteral("duration_s"), series->durationS()},
                      {QStringLiteral("method"), toString(s.parameters.method)},
                      {QStringLiteral("parameters"),
                       QJsonObject{{QStringLiteral("alpha"), s.alpha},
                                   {QStringLiteral("gamma"), s.gamma},
                                   {QStringLiteral("k"), s.k},
                                   {QStringLiteral("merge_gap_s"), s.parameters.mergeGapS},
                                   {QStringLiteral("same_floor_hpa"), s.parameters.sameFloorHpa},
                                   {QStringLiteral("min_plateau_s"), s.minPlateauS},
                                   {QStringLiteral("temperature_k"), s.temperatureK}}},
                      {QStringLiteral("threshold_hpa"), s.threshold},
                      {QStringLiteral("transitions"), transitions},
                      {QStringLiteral("floors"), floors},
                      {QStringLiteral("notes"), QJsonArray::fromStringList(log->notes + s.notes)}};
        if (log->series.startEpochS)
            o.insert(QStringLiteral("start_epoch_s"), *log->series.startEpochS);
        if (drift)
            o.insert(
                QStringLiteral("reference"),
                QJsonObject{{QStringLiteral("file"), QFileInfo(parser.value(reference)).absoluteFilePath()},
                            {QStringLiteral("baseline_hpa"), drift->baselineHpa},
                            {QStringLiteral("aligned_by_clock"), drift->alignedByClock}});
        out() << QJsonDocument(o).toJson(QJsonDocument::Indented);
        return Success;
    }

    out() << "log:         " << QFileInfo(path).absoluteFilePath() << '\n'
          << "samples:     " << series->size() << " over "
          << QString::number(series->durationS() / 60.0, 'f', 1) << " min (time “" << log->timeColumn << "”, "
          << log->timeFormat << "; pressure “" << log->pressureColumn << "”, " << log->pressureUnit << ")\n";
    if (drift)
        out() << "reference:   " << QFileInfo(parser.value(reference)).absoluteFilePath() << " (baseline "
              << QString::number(drift->baselineHpa, 'f', 2) << " hPa, "
              << (drift->alignedByClock ? "aligned by clock" : "aligned by start") << ")\n";
    if (s.parameters.method == ThresholdMethod::ChangePoint)
        out() << "method:      changepoint, noise σ " << QString::number(s.noiseScale * 100, 'f', 2)
              << " Pa per sample, k " << s.k << ", minimum plateau " << s.minPlateauS << " s\n";
    else
        out() << "method:      " << toString(s.parameters.method) << ", threshold "
              << QString::number(s.threshold * 100, 'f', 3) << " Pa per sample (α "
              << QString::number(s.alpha, 'f', 3) << ", γ " << QString::number(s.gamma, 'f', 3) << ", k "
              << s.k << ")\n";
    out() << "transitions: " << s.transitions.size() << '\n';
    for (const Transition& t : s.transitions)
        out() << "  " << QString::number(t.startS, 'f', 1).rightJustified(9) << " s – "
              << QString::number(t.endS, 'f', 1).rightJustified(9) << " s   (" << clock(t.startS) << " – "
              << clock(t.endS) << ")\n";
    out() << "floors:      " << s.floors.size() << " (elevations above the lowest, at "
          << QString::number(s.temperatureK - 273.15, 'f', 1) << " °C)\n"
          << "  order   mean hPa   elevation m   time min   visits (s)\n";
    for (auto it = s.floors.rbegin(); it != s.floors.rend(); ++it) {
        QStringList spans;
        for (const auto& [start, end] : it->spans)
            spans << QStringLiteral("%1–%2").arg(start, 0, 'f', 0).arg(end, 0, 'f', 0);
        out() << "  " << QString::number(it->order).rightJustified(5)
              << QString::number(it->meanHpa, 'f', 3).rightJustified(11)
              << QString::number(it->elevationM, 'f', 2).rightJustified(14)
              << QString::number(it->durationS / 60.0, 'f', 1).rightJustified(11) << "   "
              << spans.join(QStringLiteral(", ")) << '\n';
    }
    return Success;
}

} // namespace waymark::cli
