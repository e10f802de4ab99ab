#include "cli.h"
#include "cli_support.h"
#include "commands.h"

#include "io/camera_calibration.h"
#include "io/exploration_run.h"
#include "io/run_scanner.h"
#include "io/square_pnp.h"
#include "model/code_localization.h"

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <numbers>

namespace waymark::cli {

namespace {

/// A code whose pose on a map the project knows: a POI's measured plate, a switching node's placement.
struct KnownCode {
    QString mapId;
    QString label;
    Eigen::Isometry3d codeInMap = Eigen::Isometry3d::Identity();
    bool heightKnown = false;
};

std::vector<KnownCode> knownPoses(const Project& project, const ScannedCode& code) {
    std::vector<KnownCode> known;
    if (code.symbology == CodeSymbology::Aruco) {
        for (const SwitchingNode& node : project.switchingNodes)
            if (node.tagId == code.markerId)
                for (auto it = node.placements.begin(); it != node.placements.end(); ++it) {
                    KnownCode k;
                    k.mapId = it.key();
                    k.label = QStringLiteral("marker %1 (%2)").arg(code.markerId).arg(node.name);
                    // A placement is planar: the marker's height is not known, which leaves x, y and
                    // heading of the robot as they are.
                    k.codeInMap.linear() = mountedCodeRotation(CodeMounting::Ceiling, it.value().theta);
                    k.codeInMap.translation() = Eigen::Vector3d(it.value().x, it.value().y, 0.0);
                    known.push_back(k);
                }
        return known;
    }
    if (!code.doorplate)
        return known;
    const Poi* poi = project.find<Poi>(code.doorplate->poiId);
    if (!poi || !poi->plate)
        return known;
    KnownCode k;
    k.mapId = poi->mapId;
    k.label = QStringLiteral("doorplate “%1”").arg(poi->name);
    k.codeInMap.linear() = mountedCodeRotation(CodeMounting::Wall, poi->plate->theta);
    k.codeInMap.translation() = Eigen::Vector3d(poi->plate->x, poi->plate->y, poi->plate->z);
    k.heightKnown = true;
    known.push_back(k);
    return known;
}

} // namespace

int runLocalize(const QStringList& args) {
    QCommandLineParser parser;
    const QCommandLineOption runDir(QStringLiteral("run"), QStringLiteral("An exploration run folder."),
                                    QStringLiteral("dir"));
    const QCommandLineOption image(QStringLiteral("image"),
                                   QStringLiteral("One frame (PNG or JPEG) instead of a run."),
                                   QStringLiteral("file"));
    const QCommandLineOption camera(QStringLiteral("camera"),
                                    QStringLiteral("The camera calibration of --image."),
                                    QStringLiteral("yaml"));
    const QCommandLineOption rig(QStringLiteral("rig"),
                                 QStringLiteral("The camera mounting of --image (rig.yaml)."),
                                 QStringLiteral("yaml"));
    const QCommandLineOption codeWidth(QStringLiteral("code-width-mm"),
                                       QStringLiteral("The printed width of codes that do not carry one."),
                                       QStringLiteral("mm"));
    const QCommandLineOption markerWidth(QStringLiteral("marker-width-mm"),
                                         QStringLiteral("The ceiling markers' printed width (default 200)."),
                                         QStringLiteral("mm"), QStringLiteral("200"));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print the result as JSON."));
    parser.addOptions({runDir, image, camera, rig, codeWidth, markerWidth, json});
    parser.addPositionalArgument(QStringLiteral("project"),
                                 QStringLiteral("A Waymark project file (.waymark)."));
    if (auto code = parseArguments(
            parser, "localize",
            QStringLiteral(
                "The robot's pose on the map of each known code it sees (a POI's measured doorplate, "
                "a switching node's ceiling marker), frame by frame: the re-localization a robot "
                "needs after a switching node. With --run, every frame of an exploration run (and "
                "the difference to the run's own path); with --image, --camera and --rig, one frame."),
            args, 1))
        return *code;
    const bool single = parser.isSet(image);
    if (single == parser.isSet(runDir) || (single && (!parser.isSet(camera) || !parser.isSet(rig)))) {
        err() << "waymark localize: give either --run, or --image with --camera and --rig\n";
        return UsageOrIo;
    }
    ScanOptions options;
    bool ok = true;
    options.markerWidthMm = parser.value(markerWidth).toDouble(&ok);
    if (!ok || !(options.markerWidthMm > 0)) {
        err() << "waymark localize: --marker-width-mm expects a positive number\n";
        return UsageOrIo;
    }
    if (parser.isSet(codeWidth)) {
        options.fallbackCodeWidthMm = parser.value(codeWidth).toDouble(&ok);
        if (!ok || !(options.fallbackCodeWidthMm > 0)) {
            err() << "waymark localize: --code-width-mm expects a positive number\n";
            return UsageOrIo;
        }
    }
    int exitCode = Success;
    auto loaded = loadProject("localize", parser.positionalArguments().first(), exitCode);
    if (!loaded)
        return exitCode;

    ExplorationRun run;
    bool hasPath = false;
    if (single) {
        auto cam = readCameraCalibration(parser.value(camera));
        if (!cam) {
            printError("localize", cam.error());
            return exitCodeFor(cam.error());
        }
        auto mount = readCameraRig(parser.value(rig));
        if (!mount) {
            printError("localize", mount.error());
            return exitCodeFor(mount.error());
        }
        run.camera = cam.value();
        run.rig = mount.value();
        run.frames.push_back(RunFrame{0.0, QFileInfo(parser.value(image)).absoluteFilePath(), 0});
        // No path: a pose that covers the frame's time, so that the scan keeps its sightings.
        run.trajectory = Trajectory({StampedPose{-1.0, {}, {}}, StampedPose{1.0, {}, {}}});
        options.maxTimeGapS = 2.0;
    } else {
        auto read = readExplorationRun(parser.value(runDir));
        if (!read) {
            printError("localize", read.error());
            return exitCodeFor(read.error());
        }
        run = std::move(read).value();
        hasPath = true;
    }
    if (single && !QFileInfo(run.frames.front().path).isFile()) {
        err() << "waymark localize: " << parser.value(image) << ": does not exist\n";
        return UsageOrIo;
    }
    auto scanned = scanExplorationRun(run, options);
    if (!scanned) {
        printError("localize", scanned.error());
        return exitCodeFor(scanned.error());
    }
    for (const QString& w : scanned.value().warnings)
        err() << "waymark localize: warning: " << w << '\n';

    // Fixes per frame, in frame order.
    struct Fix {
        int frame;
        QString mapId, label;
        CodeFix fix;
        std::optional<double> pathErrorM;
    };
    std::vector<Fix> fixes;
    for (const ScannedCode& code : scanned.value().codes) {
        const auto known = knownPoses(loaded->project, code);
        for (const CodeSighting& s : code.sightings)
            for (const KnownCode& k : known) {
                const auto fix =
                    localizeFromCode(s.candidates, k.codeInMap, run.rig.cameraInBase, k.heightKnown);
                if (!fix)
                    continue;
                Fix f{s.frame, k.mapId, k.label, *fix, std::nullopt};
                if (hasPath)
                    if (const auto base = run.trajectory.poseAt(s.time, options.maxTimeGapS))
                        f.pathErrorM = std::hypot(base->translation().x() - fix->pose.x,
                                                  base->translation().y() - fix->pose.y);
                fixes.push_back(f);
            }
    }
    std::stable_sort(fixes.begin(), fixes.end(),
                     [](const Fix& a, const Fix& b) { return a.frame < b.frame; });

    if (parser.isSet(json)) {
        QJsonArray frames;
        int current = -1;
        QJsonArray entries;
        auto flush = [&] {
            if (current < 0)
                return;
            const RunFrame& rf = run.frames[std::size_t(current)];
            frames.append(QJsonObject{{QStringLiteral("frame"), current},
                                      {QStringLiteral("image"), rf.path},
                                      {QStringLiteral("stamp"), rf.stamp},
                                      {QStringLiteral("fixes"), entries}});
            entries = QJsonArray();
        };
        for (const Fix& f : fixes) {
            if (f.frame != current) {
                flush();
                current = f.frame;
            }
            QJsonObject o{{QStringLiteral("map"), f.mapId},
                          {QStringLiteral("x"), f.fix.pose.x},
                          {QStringLiteral("y"), f.fix.pose.y},
                          {QStringLiteral("theta"), f.fix.pose.theta},
                          {QStringLiteral("code"), f.label},
                          {QStringLiteral("reprojection_px"), f.fix.reprojectionPx},
                          {QStringLiteral("ambiguous"), f.fix.ambiguous}};
            if (f.pathErrorM)
                o.insert(QStringLiteral("path_error_m"), *f.pathErrorM);
            entries.append(o);
        }
        flush();
        out()
            << QJsonDocument(QJsonObject{{QStringLiteral("frames"), frames}}).toJson(QJsonDocument::Indented);
    } else {
        for (const Fix& f : fixes)
            out() << QStringLiteral("%1: map %2 x %3 m, y %4 m, θ %5° from %6 (reprojection %7 px%8%9)\n")
                         .arg(QFileInfo(run.frames[std::size_t(f.frame)].path).fileName())
                         .arg(f.mapId)
                         .arg(f.fix.pose.x, 0, 'f', 3)
                         .arg(f.fix.pose.y, 0, 'f', 3)
                         .arg(f.fix.pose.theta * 180 / std::numbers::pi, 0, 'f', 1)
                         .arg(f.label)
                         .arg(f.fix.reprojectionPx, 0, 'f', 2)
                         .arg(f.pathErrorM
                                  ? QStringLiteral(", %1 m from the path").arg(*f.pathErrorM, 0, 'f', 3)
                                  : QString())
                         .arg(f.fix.ambiguous ? QStringLiteral(", ambiguous") : QString());
        if (fixes.empty())
            out() << "no known code seen\n";
    }
    out().flush();
    return fixes.empty() ? Failed : Success;
}

} // namespace waymark::cli
