#include "cli.h"
#include "cli_support.h"
#include "commands.h"

#include "io/exploration_run.h"
#include "io/project_file.h"
#include "io/run_annotation.h"
#include "model/annotation_plan.h"
#include "model/document.h"

#include <QElapsedTimer>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <numbers>

namespace waymark::cli {

namespace {

QString toString(SightingVerdict v) {
    switch (v) {
    case SightingVerdict::Used:
        return QStringLiteral("used");
    case SightingVerdict::TooSmall:
        return QStringLiteral("too small");
    case SightingVerdict::TooOblique:
        return QStringLiteral("too oblique");
    case SightingVerdict::WrongMounting:
        return QStringLiteral("fits neither wall nor ceiling");
    case SightingVerdict::Outlier:
        return QStringLiteral("outlier");
    }
    return {};
}

/// Every sighting of a code with what became of it: the explanation behind a code's pose.
QJsonArray sightingsToJson(const FusedCode& f, const ScannedCode& code, const ExplorationRun& run) {
    QJsonArray list;
    for (std::size_t i = 0; i < code.sightings.size() && i < f.estimates.size(); ++i) {
        const CodeSighting& s = code.sightings[i];
        const FusedCode::SightingEstimate& e = f.estimates[i];
        QJsonObject o{{QStringLiteral("image"), QFileInfo(run.frames[std::size_t(s.frame)].path).fileName()},
                      {QStringLiteral("time"), s.time},
                      {QStringLiteral("verdict"), toString(f.verdicts[i])},
                      {QStringLiteral("side_px"), s.sidePx},
                      {QStringLiteral("image_speed_px_s"), s.cornerVelocity.norm() / 2.0},
                      {QStringLiteral("distance_m"), e.distanceM},
                      {QStringLiteral("view_angle_rad"), e.viewAngleRad}};
        if (std::isfinite(e.position.x()))
            o.insert(QStringLiteral("single_view"),
                     QJsonArray{e.position.x(), e.position.y(), e.position.z(), e.yaw});
        list.append(o);
    }
    return list;
}

QJsonObject codeToJson(const PlannedAnnotation& plan, const ScannedCode& code) {
    const FusedCode& f = plan.finding.fused;
    QJsonObject o{{QStringLiteral("kind"), plan.finding.kind == CodeFinding::Kind::Marker
                                               ? QStringLiteral("marker")
                                               : QStringLiteral("doorplate")},
                  {QStringLiteral("name"), plan.name},
                  {QStringLiteral("x"), f.position.x()},
                  {QStringLiteral("y"), f.position.y()},
                  {QStringLiteral("z"), f.position.z()},
                  {QStringLiteral("theta"), f.yaw},
                  {QStringLiteral("sightings"), f.used},
                  {QStringLiteral("seen"), int(code.sightings.size())},
                  {QStringLiteral("std_xy_m"), f.stdXyM},
                  {QStringLiteral("std_theta_rad"), f.stdThetaRad},
                  {QStringLiteral("rms_reprojection_px"), f.rmsReprojectionPx},
                  {QStringLiteral("action"), toString(plan.action)}};
    if (plan.finding.kind == CodeFinding::Kind::Marker) {
        o.insert(QStringLiteral("text"), QString());
        o.insert(QStringLiteral("tag"), plan.finding.tagId);
        o.insert(QStringLiteral("node"), plan.objectId);
    } else {
        o.insert(QStringLiteral("text"), plan.finding.text);
        o.insert(QStringLiteral("poi"), plan.objectId);
        o.insert(QStringLiteral("poi_pose"), QJsonArray{plan.pose.x, plan.pose.y, plan.pose.theta});
    }
    if (!plan.note.isEmpty())
        o.insert(QStringLiteral("note"), plan.note);
    return o;
}

QString describe(const PlannedAnnotation& plan) {
    const FusedCode& f = plan.finding.fused;
    const double deg = 180.0 / std::numbers::pi;
    QString what =
        plan.finding.kind == CodeFinding::Kind::Marker
            ? QStringLiteral("marker %1 → switching node “%2”").arg(plan.finding.tagId).arg(plan.name)
            : QStringLiteral("doorplate “%1” → POI %2").arg(plan.finding.name, plan.objectId);
    QString line =
        QStringLiteral("%1: %2\n    code at x %3, y %4, z %5 m, θ %6° (±%7 m, ±%8°, %9 sighting(s))")
            .arg(toString(plan.action), what)
            .arg(f.position.x(), 0, 'f', 3)
            .arg(f.position.y(), 0, 'f', 3)
            .arg(f.position.z(), 0, 'f', 3)
            .arg(f.yaw * deg, 0, 'f', 1)
            .arg(f.stdXyM, 0, 'f', 3)
            .arg(f.stdThetaRad * deg, 0, 'f', 2)
            .arg(f.used);
    if (plan.finding.kind == CodeFinding::Kind::Doorplate && plan.action != AnnotationAction::Skipped)
        line += QStringLiteral("\n    POI at x %1, y %2 m, θ %3°")
                    .arg(plan.pose.x, 0, 'f', 3)
                    .arg(plan.pose.y, 0, 'f', 3)
                    .arg(plan.pose.theta * deg, 0, 'f', 1);
    if (!plan.note.isEmpty())
        line += QStringLiteral("\n    ") + plan.note;
    return line + QLatin1Char('\n');
}

} // namespace

int runAnnotate(const QStringList& args) {
    QCommandLineParser parser;
    const QCommandLineOption map(QStringLiteral("map"), QStringLiteral("The local map the run explored."),
                                 QStringLiteral("map-id"));
    const QCommandLineOption runDir(
        QStringLiteral("run"),
        QStringLiteral("The exploration run: a folder with camera.yaml, rig.yaml, "
                       "trajectory.txt and images.txt."),
        QStringLiteral("dir"));
    const QCommandLineOption codeWidth(QStringLiteral("code-width-mm"),
                                       QStringLiteral("The printed width of codes that do not carry "
                                                      "X-WAYMARK-WIDTH-MM (default: the project's doorplate "
                                                      "template, else such codes are skipped)."),
                                       QStringLiteral("mm"));
    const QCommandLineOption markerWidth(
        QStringLiteral("marker-width-mm"),
        QStringLiteral("The printed width of the ceiling markers (default 200)."), QStringLiteral("mm"),
        QStringLiteral("200"));
    const QCommandLineOption dictionary(QStringLiteral("dictionary"),
                                        QStringLiteral("The markers' ArUco dictionary (default 4x4_50)."),
                                        QStringLiteral("name"), QStringLiteral("4x4_50"));
    const QCommandLineOption standoff(
        QStringLiteral("standoff"),
        QStringLiteral("How far in front of its plate a POI stands (default 0.6 m)."), QStringLiteral("m"),
        QStringLiteral("0.6"));
    const QCommandLineOption save(QStringLiteral("save"),
                                  QStringLiteral("Write the changes into the project file."));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print the result as JSON."));
    const QCommandLineOption details(
        QStringLiteral("details"),
        QStringLiteral("With --json: every sighting of every code, with its single-view "
                       "estimate and what became of it."));
    parser.addOptions({map, runDir, codeWidth, markerWidth, dictionary, standoff, save, json, details});
    parser.addPositionalArgument(QStringLiteral("project"),
                                 QStringLiteral("A Waymark project file (.waymark)."));
    if (auto code = parseArguments(
            parser, "annotate",
            QStringLiteral(
                "Places the POIs and switching nodes of a local map from an exploration run: every "
                "doorplate (Data Matrix or QR vCard) and ceiling marker (ArUco) the camera saw is "
                "located from all its sightings and the robot's path; a known doorplate moves its "
                "POI, an unknown one creates a POI named from its vCard, a marker places its tag's "
                "switching node. Without --save nothing is written."),
            args, 1))
        return *code;
    if (!parser.isSet(map) || !parser.isSet(runDir)) {
        err() << "waymark annotate: --map and --run are required\n";
        return UsageOrIo;
    }
    bool ok = true;
    auto positive = [&](const QCommandLineOption& o, double& value) {
        if (!parser.isSet(o) && o.defaultValues().isEmpty())
            return;
        bool good = false;
        value = parser.value(o).toDouble(&good);
        if (!good || !(value > 0)) {
            err() << "waymark annotate: --" << o.names().first() << " expects a positive number\n";
            ok = false;
        }
    };
    ScanOptions scanOptions;
    AnnotationOptions annotationOptions;
    double fallbackWidth = 0.0;
    positive(codeWidth, fallbackWidth);
    positive(markerWidth, scanOptions.markerWidthMm);
    positive(standoff, annotationOptions.standoffM);
    if (!ok)
        return UsageOrIo;
    scanOptions.detector.arucoDictionary = parser.value(dictionary);
    if (!findArucoDictionary(scanOptions.detector.arucoDictionary)) {
        err() << "waymark annotate: unknown ArUco dictionary " << parser.value(dictionary) << '\n';
        return UsageOrIo;
    }

    QElapsedTimer timer;
    timer.start();
    const QString path = parser.positionalArguments().first();
    int exitCode = Success;
    auto loaded = loadProject("annotate", path, exitCode);
    if (!loaded)
        return exitCode;
    const QString mapId = parser.value(map);
    if (!loaded->project.find<LocalMap>(mapId)) {
        err() << "waymark annotate: the project has no map “" << mapId << "”\n";
        return Failed;
    }
    scanOptions.fallbackCodeWidthMm =
        fallbackWidth > 0 ? fallbackWidth : projectTemplateCodeWidthMm(loaded->project);

    auto run = readExplorationRun(parser.value(runDir));
    if (!run) {
        printError("annotate", run.error());
        return exitCodeFor(run.error());
    }
    for (const QString& w : run.value().warnings)
        err() << "waymark annotate: warning: " << w << '\n';
    auto scanned = scanExplorationRun(run.value(), scanOptions);
    if (!scanned) {
        printError("annotate", scanned.error());
        return exitCodeFor(scanned.error());
    }
    const RunScan& scan = scanned.value();
    for (const QString& w : scan.warnings)
        err() << "waymark annotate: warning: " << w << '\n';
    const RunFindings findings = fuseRunScan(scan, run.value().camera);
    const std::vector<PlannedAnnotation> plans =
        planAnnotation(loaded->project, mapId, findings.findings, annotationOptions);

    int changed = 0;
    if (parser.isSet(save)) {
        Document document(std::move(loaded->project), path);
        changed = applyAnnotation(document, mapId, plans);
        if (changed > 0) {
            if (Status s = writeProjectFile(path, document.project())) {
                printError("annotate", *s);
                return exitCodeFor(*s);
            }
        }
    }
    const double seconds = timer.nsecsElapsed() * 1e-9;

    if (parser.isSet(json)) {
        QJsonArray codes;
        for (std::size_t i = 0; i < plans.size(); ++i) {
            const ScannedCode& code = scan.codes[std::size_t(findings.scanIndex[i])];
            QJsonObject o = codeToJson(plans[i], code);
            if (parser.isSet(details))
                o.insert(QStringLiteral("sighting_details"),
                         sightingsToJson(plans[i].finding.fused, code, run.value()));
            codes.append(o);
        }
        QJsonArray unplaced;
        for (const UnplacedCode& u : findings.unplaced)
            unplaced.append(
                QJsonObject{{QStringLiteral("code"), u.label}, {QStringLiteral("reason"), u.reason}});
        QJsonArray warnings;
        for (const QString& w : run.value().warnings + scan.warnings)
            warnings.append(w);
        const QJsonObject root{
            {QStringLiteral("map"), mapId},
            {QStringLiteral("frames"), QJsonObject{{QStringLiteral("total"), scan.totalFrames},
                                                   {QStringLiteral("unreadable"), scan.unreadableFrames},
                                                   {QStringLiteral("with_code"), scan.framesWithCode},
                                                   {QStringLiteral("used"), scan.framesUsed}}},
            {QStringLiteral("codes"), codes},
            {QStringLiteral("unplaced"), unplaced},
            {QStringLiteral("warnings"), warnings},
            {QStringLiteral("saved"), parser.isSet(save) && changed > 0},
            // CPU seconds over all threads: reading and decoding the image files, finding the codes.
            {QStringLiteral("cpu_seconds"),
             QJsonObject{{QStringLiteral("image_decoding"), scan.decodeSeconds},
                         {QStringLiteral("detection"), scan.detectSeconds}}},
            {QStringLiteral("seconds"), seconds}};
        out() << QJsonDocument(root).toJson(QJsonDocument::Indented);
    } else {
        out() << QStringLiteral("%1 frame(s), %2 with a code, %3 used; %4 code(s) placed, %5 not (%6 s)\n")
                     .arg(scan.totalFrames)
                     .arg(scan.framesWithCode)
                     .arg(scan.framesUsed)
                     .arg(plans.size())
                     .arg(findings.unplaced.size())
                     .arg(seconds, 0, 'f', 2);
        for (const PlannedAnnotation& p : plans)
            out() << describe(p);
        for (const UnplacedCode& u : findings.unplaced)
            out() << "not placed: " << u.label << ": " << u.reason << '\n';
        if (parser.isSet(save))
            out() << (changed > 0 ? QStringLiteral("saved %1 change(s) to %2\n").arg(changed).arg(path)
                                  : QStringLiteral("nothing changed; nothing saved\n"));
        else
            out() << "not saved (use --save to write the changes)\n";
    }
    out().flush();
    return Success;
}

} // namespace waymark::cli
