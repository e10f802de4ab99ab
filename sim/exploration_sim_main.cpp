// waymark-explore-sim: a simulated exploration run of one map of a project (camera frames, the robot's
// path, calibration, mounting and the ground truth), or with --photos a set of photo-like pictures of
// Data Matrix codes for decoder tests.
#include "explore/exploration_run.h"
#include "explore/photo_sim.h"

#include "io/project_file.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QElapsedTimer>
#include <QGuiApplication>

#include <cstdio>
#include <map>

using namespace waymark;
using namespace waymark::explore;

namespace {

int fail(const QString& message, int code = 2) {
    std::fprintf(stderr, "waymark-explore-sim: %s\n", qPrintable(message));
    return code;
}

bool parseNumber(const QCommandLineParser& parser, const QString& name, double& value, QString& problem) {
    if (!parser.isSet(name))
        return true;
    bool ok = false;
    const double v = parser.value(name).toDouble(&ok);
    if (!ok || !std::isfinite(v)) {
        problem = QStringLiteral("--%1 takes a number, not '%2'").arg(name, parser.value(name));
        return false;
    }
    value = v;
    return true;
}

} // namespace

int main(int argc, char** argv) {
    // Plates are laid out and painted with QPainter and fonts: a GUI application on the offscreen platform.
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "Simulates an exploration run: a robot guided once through one map of a project, past every "
        "doorplate and under every ceiling marker, recording camera frames and its path. Writes camera.yaml, "
        "rig.yaml, trajectory.txt, images.txt, images/ and truth.json into --out. With --photos, writes "
        "photo-like pictures of Data Matrix codes (glare, blur, perspective, curved and low-contrast "
        "prints, JPEG) and their truth.json instead."));
    parser.addHelpOption();
    auto option = [&](const char* name, const char* help, const char* value = nullptr,
                      const char* def = nullptr) {
        QCommandLineOption o(QLatin1String(name), QString::fromUtf8(help));
        if (value)
            o.setValueName(QLatin1String(value));
        if (def)
            o.setDefaultValue(QLatin1String(def));
        parser.addOption(o);
    };
    option("project", "The project (.waymark).", "file");
    option("map", "The id of the map to explore.", "id");
    option("out", "The run's folder (created).", "dir");
    option("resolution", "640x480 or 1280x800.", "WxH", "640x480");
    option("fps", "Frames per second.", "hz", "10");
    option("speed", "Driving speed, m/s.", "m/s", "0.5");
    option("code-width-mm", "The doorplates' printed code width.", "mm", "150");
    option("marker-width-mm", "The ceiling markers' printed width.", "mm", "200");
    option("marker-dictionary", "The ArUco dictionary of the ceiling markers.", "name", "4x4_50");
    option("plain-plates", "Doorplate codes alone on white plates (no template text around them).");
    option("payload", "full (everything the POI has) or compact (its name and the X-WAYMARK fields).", "kind",
           "full");
    option("blur", "Optical blur σ in pixels.", "px", "0.8");
    option("noise", "Sensor noise σ in grey levels.", "levels", "2");
    option("no-motion-blur", "No motion blur.");
    option("no-uneven-light", "Uniform light, constant exposure.");
    option("jitter", "Image stamps = capture time + uniform(-S, S).", "s", "0");
    option("drift", "The written trajectory carries a slowly growing SLAM-like error.");
    option("jpeg-quality", "JPEG quality of the frames.", "q", "90");
    option("png", "PNG frames instead of JPEG.");
    option("opencv-calibration", "camera.yaml as OpenCV FileStorage YAML instead of ROS camera_info.");
    option("seed", "Random seed.", "n", "1");
    option("frames", "Only the first N frames.", "n");
    option("threads", "Rendering threads.", "n", "2");
    option("photos", "Write photo-like pictures of Data Matrix codes into this folder instead of a run.",
           "dir");
    option("count", "How many photos (with --photos).", "n", "20");
    parser.process(app);

    QString problem;
    bool ok = true;
    const std::uint64_t seed = parser.value(QStringLiteral("seed")).toULongLong(&ok);
    if (!ok)
        return fail(QStringLiteral("--seed takes a whole number"));

    if (parser.isSet(QStringLiteral("photos"))) {
        const int count = parser.value(QStringLiteral("count")).toInt(&ok);
        if (!ok || count < 1 || count > 100000)
            return fail(QStringLiteral("--count takes 1 to 100000"));
        QElapsedTimer timer;
        timer.start();
        if (auto e = writePhotoSet(parser.value(QStringLiteral("photos")), count, seed))
            return fail(e->toString());
        std::printf("%d photos in %s (%.1f s)\n", count, qPrintable(parser.value(QStringLiteral("photos"))),
                    timer.elapsed() / 1000.0);
        return 0;
    }

    for (const char* required : {"project", "map", "out"})
        if (!parser.isSet(QLatin1String(required)))
            return fail(QStringLiteral("--%1 is required (see --help)").arg(QLatin1String(required)));

    ExploreOptions options;
    options.seed = seed;
    const QStringList resolution = parser.value(QStringLiteral("resolution")).split(QLatin1Char('x'));
    bool okW = false, okH = false;
    if (resolution.size() == 2) {
        options.width = resolution[0].toInt(&okW);
        options.height = resolution[1].toInt(&okH);
    }
    if (!okW || !okH)
        return fail(QStringLiteral("--resolution takes WxH (640x480 or 1280x800)"));
    double quality = options.jpegQuality, frames = -1, threads = options.threads;
    if (!parseNumber(parser, QStringLiteral("fps"), options.fps, problem) ||
        !parseNumber(parser, QStringLiteral("speed"), options.speed, problem) ||
        !parseNumber(parser, QStringLiteral("code-width-mm"), options.scene.codeWidthMm, problem) ||
        !parseNumber(parser, QStringLiteral("marker-width-mm"), options.scene.markerWidthMm, problem) ||
        !parseNumber(parser, QStringLiteral("blur"), options.sensor.blurSigmaPx, problem) ||
        !parseNumber(parser, QStringLiteral("noise"), options.sensor.noiseSigma, problem) ||
        !parseNumber(parser, QStringLiteral("jitter"), options.jitterS, problem) ||
        !parseNumber(parser, QStringLiteral("jpeg-quality"), quality, problem) ||
        !parseNumber(parser, QStringLiteral("frames"), frames, problem) ||
        !parseNumber(parser, QStringLiteral("threads"), threads, problem))
        return fail(problem);
    if (parser.isSet(QStringLiteral("png")) && parser.isSet(QStringLiteral("jpeg-quality")))
        return fail(QStringLiteral("--png and --jpeg-quality exclude each other"));
    if (options.sensor.blurSigmaPx < 0 || options.sensor.blurSigmaPx > 10 || options.sensor.noiseSigma < 0 ||
        options.sensor.noiseSigma > 50)
        return fail(QStringLiteral("--blur takes 0 to 10 px, --noise 0 to 50 grey levels"));
    if (parser.isSet(QStringLiteral("frames")) && (frames < 1 || frames != std::floor(frames)))
        return fail(QStringLiteral("--frames takes a whole number of at least 1"));
    if (threads < 1 || threads > 64 || threads != std::floor(threads))
        return fail(QStringLiteral("--threads takes 1 to 64"));
    options.jpegQuality = int(quality);
    options.maxFrames = int(frames);
    options.threads = int(threads);
    options.png = parser.isSet(QStringLiteral("png"));
    options.drift = parser.isSet(QStringLiteral("drift"));
    options.openCvCalibration = parser.isSet(QStringLiteral("opencv-calibration"));
    options.scene.markerDictionary = parser.value(QStringLiteral("marker-dictionary"));
    options.scene.platesWithText = !parser.isSet(QStringLiteral("plain-plates"));
    const QString payload = parser.value(QStringLiteral("payload"));
    if (payload != QLatin1String("full") && payload != QLatin1String("compact"))
        return fail(QStringLiteral("--payload takes full or compact, not '%1'").arg(payload));
    options.scene.compactPayload = payload == QLatin1String("compact");
    options.sensor.motionBlur = !parser.isSet(QStringLiteral("no-motion-blur"));
    options.sensor.unevenLight = !parser.isSet(QStringLiteral("no-uneven-light"));

    const QString projectPath = parser.value(QStringLiteral("project"));
    auto project = readProjectFile(projectPath);
    if (!project)
        return fail(project.error().toString(), 1);
    const QString mapId = parser.value(QStringLiteral("map"));
    for (const Error& e : loadProjectMaps(project.value(), projectPath))
        if (e.toString().contains(mapId))
            return fail(e.toString(), 1);
    auto run = planRun(project.value(), projectPath, mapId, options);
    if (!run)
        return fail(run.error().toString(), 1);
    for (const QString& w : run.value().warnings)
        std::fprintf(stderr, "waymark-explore-sim: warning: %s\n", qPrintable(w));

    QElapsedTimer timer;
    timer.start();
    auto seconds = writeRun(run.value(), parser.value(QStringLiteral("out")), options);
    if (!seconds)
        return fail(seconds.error().toString());
    const PlannedRun& r = run.value();
    std::map<int, int> seen;
    for (const FramePlan& f : r.frames)
        for (const Sighting& s : f.sightings)
            ++seen[s.code];
    std::printf("%zu frames over %.1f s (%.1f m/s), %zu codes; rendering %.1f ms CPU per frame; %.1f s "
                "wall clock for the run\n",
                r.frames.size(), r.route.trajectory.duration(), options.speed, r.scene.codes.size(),
                r.frames.empty() ? 0.0 : seconds.value() * 1000.0 / double(r.frames.size()),
                timer.elapsed() / 1000.0);
    for (std::size_t i = 0; i < r.scene.codes.size(); ++i) {
        const SimCode& c = r.scene.codes[i];
        std::printf("  %s: in %d frames\n",
                    qPrintable(c.kind == CodeKind::Doorplate ? QStringLiteral("doorplate '%1'").arg(c.poiName)
                                                             : QStringLiteral("marker %1").arg(c.tagId)),
                    seen[int(i)]);
    }
    return 0;
}
