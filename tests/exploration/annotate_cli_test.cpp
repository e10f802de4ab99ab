// End to end: a simulated exploration run of the demo's Intensive Care Unit (rendered frames with lens
// distortion, blur, noise, JPEG, timing jitter and SLAM drift), its POIs removed from a copy of the
// project, `waymark annotate` places them again; the truth is the simulator's own ground truth file.
#include "support/test_files.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace waymark;

namespace {

struct Outcome {
    int exitCode = -1;
    QString out;
    QString err;
};

Outcome runProgram(const QString& program, const QStringList& args, int timeoutMs = 240000) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY"));
    env.remove(QStringLiteral("QT_QPA_PLATFORM"));
    p.setProcessEnvironment(env);
    p.start(program, args);
    if (!p.waitForFinished(timeoutMs))
        return {};
    return {p.exitStatus() == QProcess::CrashExit ? -2 : p.exitCode(),
            QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}

Outcome runWaymark(const QStringList& args) {
    return runProgram(QStringLiteral(WAYMARK_CLI), args);
}

QJsonObject parse(const QString& text) {
    return QJsonDocument::fromJson(text.toUtf8()).object();
}

/// A copy of the demo (project and maps) without the POIs of `mapId`.
QString demoWithoutPois(const QTemporaryDir& dir, const QString& mapId) {
    const QDir source(test::sourcePath(QStringLiteral("resources/demo")));
    for (QDirIterator it(source.path(), QDir::Files, QDirIterator::Subdirectories); it.hasNext();) {
        const QString file = it.next();
        const QString target = dir.filePath(QStringLiteral("project/") + source.relativeFilePath(file));
        QDir().mkpath(QFileInfo(target).absolutePath());
        QFile::copy(file, target);
    }
    const QString project = dir.filePath(QStringLiteral("project/bispebjerg.waymark"));
    QJsonObject root = parse(QString::fromUtf8(test::readFile(project)));
    QJsonArray kept;
    for (const QJsonValue& poi : root[QStringLiteral("pois")].toArray())
        if (poi[QStringLiteral("map")].toString() != mapId)
            kept.append(poi);
    root[QStringLiteral("pois")] = kept;
    QFile out(project);
    out.open(QIODevice::WriteOnly | QIODevice::Truncate);
    out.write(QJsonDocument(root).toJson());
    return project;
}

/// One simulated run of the ICU, shared by the tests (rendering it takes a few seconds).
const QString& simulatedRun() {
    static QTemporaryDir dir;
    static const QString run = [] {
        const QString out = dir.filePath(QStringLiteral("run"));
        const Outcome sim =
            runProgram(QStringLiteral(WAYMARK_EXPLORE_SIM),
                       {QStringLiteral("--project"),
                        test::sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark")),
                        QStringLiteral("--map"), QStringLiteral("icu"), QStringLiteral("--out"), out,
                        // Plates a robot can read from a metre: a 1280 × 800 camera, codes
                        // of the name and the Waymark fields (44 × 44 modules at 150 mm).
                        QStringLiteral("--resolution"), QStringLiteral("1280x800"),
                        QStringLiteral("--payload"), QStringLiteral("compact"), QStringLiteral("--fps"),
                        QStringLiteral("5"), QStringLiteral("--jitter"), QStringLiteral("0.1"),
                        QStringLiteral("--drift"), QStringLiteral("--seed"), QStringLiteral("7")});
        EXPECT_EQ(sim.exitCode, 0) << sim.err.toStdString();
        return out;
    }();
    return run;
}

double yawError(double a, double b) {
    return std::abs(std::remainder(a - b, 2 * std::numbers::pi));
}

} // namespace

TEST(AnnotateCli, PlacesEveryVisibleDoorplateOfASimulatedRunWithinTheAccuracyTargets) {
    const QString& run = simulatedRun();
    const QJsonObject truth = parse(QString::fromUtf8(test::readFile(run + QStringLiteral("/truth.json"))));
    ASSERT_FALSE(truth[QStringLiteral("codes")].toArray().isEmpty());
    // The doorplates the camera saw whole in at least three frames: those must be placed.
    QHash<QString, int> framesSeen;
    for (const QJsonValue& frame : truth[QStringLiteral("frames")].toArray())
        for (const QJsonValue& c : frame[QStringLiteral("codes")].toArray())
            if (c[QStringLiteral("text")].isString())
                ++framesSeen[c[QStringLiteral("text")].toString()];

    QTemporaryDir dir;
    const QString project = demoWithoutPois(dir, QStringLiteral("icu"));
    const QByteArray before = test::readFile(project);
    const Outcome dry =
        runWaymark({QStringLiteral("annotate"), project, QStringLiteral("--map"), QStringLiteral("icu"),
                    QStringLiteral("--run"), run, QStringLiteral("--json")});
    ASSERT_EQ(dry.exitCode, 0) << dry.err.toStdString();
    EXPECT_EQ(test::readFile(project), before); // without --save nothing is written
    const QJsonObject result = parse(dry.out);
    const QJsonObject frames = result[QStringLiteral("frames")].toObject();
    EXPECT_EQ(frames[QStringLiteral("total")].toInt(), truth[QStringLiteral("frames")].toArray().size());
    EXPECT_GT(frames[QStringLiteral("with_code")].toInt(), 0);
    EXPECT_GT(frames[QStringLiteral("used")].toInt(), 0);

    std::vector<double> positionErrors;
    double worstYaw = 0.0;
    int doorplates = 0;
    for (const QJsonValue& t : truth[QStringLiteral("codes")].toArray()) {
        const bool isPlate = t[QStringLiteral("kind")].toString() == QLatin1String("doorplate");
        const QJsonObject* match = nullptr;
        QJsonObject found;
        for (const QJsonValue& c : result[QStringLiteral("codes")].toArray()) {
            const bool same =
                isPlate ? c[QStringLiteral("text")].toString() == t[QStringLiteral("text")].toString()
                        : c[QStringLiteral("tag")].toInt(-1) == t[QStringLiteral("tag")].toInt(-2);
            if (same) {
                found = c.toObject();
                match = &found;
            }
        }
        if (isPlate && framesSeen.value(t[QStringLiteral("text")].toString()) >= 3) {
            ++doorplates;
            ASSERT_TRUE(match) << "doorplate of " << t[QStringLiteral("poi")].toString().toStdString()
                               << " not placed";
            EXPECT_EQ(found[QStringLiteral("action")].toString(), QStringLiteral("created"));
            EXPECT_EQ(found[QStringLiteral("poi")].toString(), t[QStringLiteral("poi")].toString());
        }
        if (!match)
            continue;
        const double e =
            std::hypot(found[QStringLiteral("x")].toDouble() - t[QStringLiteral("x")].toDouble(),
                       found[QStringLiteral("y")].toDouble() - t[QStringLiteral("y")].toDouble());
        positionErrors.push_back(e);
        worstYaw = std::max(worstYaw, yawError(found[QStringLiteral("theta")].toDouble(),
                                               t[QStringLiteral("theta")].toDouble()));
        EXPECT_NEAR(found[QStringLiteral("z")].toDouble(), t[QStringLiteral("z")].toDouble(), 0.1);
        if (isPlate) {
            const QJsonArray pose = found[QStringLiteral("poi_pose")].toArray();
            const QJsonArray truePose = t[QStringLiteral("poi_pose")].toArray();
            EXPECT_LT(std::hypot(pose[0].toDouble() - truePose[0].toDouble(),
                                 pose[1].toDouble() - truePose[1].toDouble()),
                      0.2);
        }
    }
    EXPECT_GE(doorplates, 1);
    ASSERT_FALSE(positionErrors.empty());
    std::sort(positionErrors.begin(), positionErrors.end());
    EXPECT_LE(positionErrors[positionErrors.size() / 2], 0.05);
    EXPECT_LE(positionErrors.back(), 0.15);
    EXPECT_LE(worstYaw, 0.03);

    // Saved: the POIs are back, with their plates, and a robot seeing a plate knows where it is.
    const Outcome saved =
        runWaymark({QStringLiteral("annotate"), project, QStringLiteral("--map"), QStringLiteral("icu"),
                    QStringLiteral("--run"), run, QStringLiteral("--save")});
    ASSERT_EQ(saved.exitCode, 0) << saved.err.toStdString();
    const QJsonObject reopened = parse(QString::fromUtf8(test::readFile(project)));
    int onIcu = 0;
    for (const QJsonValue& poi : reopened[QStringLiteral("pois")].toArray())
        if (poi[QStringLiteral("map")].toString() == QLatin1String("icu")) {
            ++onIcu;
            EXPECT_EQ(poi[QStringLiteral("plate")].toArray().size(), 4);
        }
    EXPECT_EQ(onIcu, doorplates);
    EXPECT_EQ(runWaymark({QStringLiteral("validate"), project}).exitCode, 0);

    const Outcome localized = runWaymark(
        {QStringLiteral("localize"), project, QStringLiteral("--run"), run, QStringLiteral("--json")});
    ASSERT_EQ(localized.exitCode, 0) << localized.err.toStdString();
    std::vector<double> pathErrors;
    for (const QJsonValue& frame : parse(localized.out)[QStringLiteral("frames")].toArray())
        for (const QJsonValue& fix : frame[QStringLiteral("fixes")].toArray())
            if (fix[QStringLiteral("map")].toString() == QLatin1String("icu") &&
                !fix[QStringLiteral("ambiguous")].toBool())
                pathErrors.push_back(fix[QStringLiteral("path_error_m")].toDouble());
    ASSERT_FALSE(pathErrors.empty());
    std::sort(pathErrors.begin(), pathErrors.end());
    // One sighting, against a path with 0.1 s of jitter and drift: a decimetre.
    EXPECT_LE(pathErrors[pathErrors.size() / 2], 0.1);
}

TEST(AnnotateCli, BadRunFilesAreNamedAndNothingIsWritten) {
    const QString& run = simulatedRun();
    QTemporaryDir dir;
    const QString project = demoWithoutPois(dir, QStringLiteral("icu"));
    const QByteArray before = test::readFile(project);
    // A copy of the run with a broken calibration and one with a path that misses the images.
    const QString broken = dir.filePath(QStringLiteral("broken"));
    QDir().mkpath(broken);
    for (const char* name : {"rig.yaml", "trajectory.txt", "images.txt"})
        QFile::copy(run + QLatin1Char('/') + QLatin1String(name),
                    broken + QLatin1Char('/') + QLatin1String(name));
    test::writeFile(broken + QStringLiteral("/camera.yaml"),
                    "camera_matrix: {rows: 3, cols: 3, data: [525, 0, 319.5]}\n");
    Outcome r =
        runWaymark({QStringLiteral("annotate"), project, QStringLiteral("--map"), QStringLiteral("icu"),
                    QStringLiteral("--run"), broken, QStringLiteral("--save")});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains(QLatin1String("camera.yaml: field 'camera_matrix' (line 1)")))
        << r.err.toStdString();
    EXPECT_EQ(test::readFile(project), before);

    r = runWaymark({QStringLiteral("annotate"), project, QStringLiteral("--map"), QStringLiteral("nowhere"),
                    QStringLiteral("--run"), run});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains(QString::fromUtf8("no map “nowhere”")));
    r = runWaymark({QStringLiteral("annotate"), project, QStringLiteral("--map"), QStringLiteral("icu")});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_EQ(test::readFile(project), before);
}

TEST(DecodeCli, ReadsPhotographsAtLeastAsOftenAsZxingReader) {
    QTemporaryDir dir;
    const QString photos = dir.filePath(QStringLiteral("photos"));
    const Outcome sim = runProgram(QStringLiteral(WAYMARK_EXPLORE_SIM),
                                   {QStringLiteral("--photos"), photos, QStringLiteral("--count"),
                                    QStringLiteral("24"), QStringLiteral("--seed"), QStringLiteral("3")});
    ASSERT_EQ(sim.exitCode, 0) << sim.err.toStdString();
    const QJsonObject truth =
        parse(QString::fromUtf8(test::readFile(photos + QStringLiteral("/truth.json"))));
    const QJsonArray images = truth[QStringLiteral("photos")].toArray();
    ASSERT_GE(images.size(), 24);
    int ours = 0, theirs = 0;
    for (const QJsonValue& image : images) {
        const QString file = photos + QLatin1Char('/') + image[QStringLiteral("image")].toString();
        const QString text = image[QStringLiteral("text")].toString();
        const Outcome decoded = runWaymark({QStringLiteral("decode"), file, QStringLiteral("--json")});
        for (const QJsonValue& img : parse(decoded.out)[QStringLiteral("images")].toArray())
            for (const QJsonValue& c : img[QStringLiteral("codes")].toArray())
                if (c[QStringLiteral("text")].toString() == text) {
                    ++ours;
                    break;
                }
        const Outcome reference = runProgram(QStringLiteral("ZXingReader"),
                                             {QStringLiteral("-format"), QStringLiteral("DataMatrix"), file});
        if (reference.exitCode == 0 && !reference.out.contains(QLatin1String("No barcode found")))
            ++theirs;
    }
    RecordProperty("waymark_decoded", ours);
    RecordProperty("zxingreader_decoded", theirs);
    EXPECT_GE(ours, theirs);
    EXPECT_GE(ours, images.size() / 2);
}
