// End-to-end: waymark-pressure-sim writes logs, `waymark floors` reads them, `waymark render-stack`
// renders the demo with no display, the way CI users run them.
#include "support/test_files.h"

#include <QFileInfo>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace waymark;

namespace {

struct ProcessResult {
    int exitCode = -1;
    QString out;
    QString err;
};

ProcessResult runProcess(const QString& program, const QStringList& args, bool withDisplay = false) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    if (!withDisplay) {
        env.remove(QStringLiteral("DISPLAY"));
        env.remove(QStringLiteral("WAYLAND_DISPLAY"));
    }
    p.setProcessEnvironment(env);
    p.start(program, args);
    if (!p.waitForFinished(120000))
        return {};
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1,
            QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}

ProcessResult runWaymark(const QStringList& args) {
    return runProcess(QStringLiteral(WAYMARK_CLI), args);
}

QString simulate(const QTemporaryDir& dir, const QString& name, const QStringList& args) {
    const QString path = dir.filePath(name);
    const ProcessResult r =
        runProcess(QStringLiteral(WAYMARK_PRESSURE_SIM), QStringList{QStringLiteral("--out"), path} + args);
    EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
    return path;
}

} // namespace

TEST(FloorsCli, SixFloorsOfTheSimulatedSteinmanHallInTheRightOrder) {
    QTemporaryDir dir;
    for (const char* seed : {"1", "2", "3"}) {
        const QString log = simulate(dir, QStringLiteral("steinman-%1.csv").arg(QLatin1String(seed)),
                                     {QStringLiteral("--seed"), QLatin1String(seed)});
        const ProcessResult r = runWaymark({QStringLiteral("floors"), log, QStringLiteral("--json")});
        ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
        const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
        const QJsonArray floors = o.value(QStringLiteral("floors")).toArray();
        const QJsonArray transitions = o.value(QStringLiteral("transitions")).toArray();
        ASSERT_EQ(floors.size(), 6);
        ASSERT_EQ(transitions.size(), 5);
        const double truth[] = {0.0, 4.4, 11.0, 14.6, 18.0, 21.7}; // floors 1, 2, 3, 4, 5, 6 (2M unvisited)
        double lastStart = -1;
        for (int i = 0; i < 6; ++i) {
            const QJsonObject f = floors.at(i).toObject();
            EXPECT_EQ(f.value(QStringLiteral("order")).toInt(), i);
            EXPECT_NEAR(f.value(QStringLiteral("elevation_m")).toDouble(), truth[i], 0.5);
            EXPECT_GT(f.value(QStringLiteral("mean_hpa")).toDouble(), 1000.0);
            EXPECT_EQ(f.value(QStringLiteral("spans")).toArray().size(), 1);
        }
        // Visited 5, 6, 4, 3, 2, 1: orders 4, 5, 3, 2, 1, 0 by time.
        std::vector<std::pair<double, int>> visits;
        for (int i = 0; i < 6; ++i)
            visits.emplace_back(floors.at(i)
                                    .toObject()
                                    .value(QStringLiteral("spans"))
                                    .toArray()
                                    .at(0)
                                    .toArray()
                                    .at(0)
                                    .toDouble(),
                                i);
        std::sort(visits.begin(), visits.end());
        std::vector<int> order;
        for (const auto& v : visits)
            order.push_back(v.second);
        EXPECT_EQ(order, (std::vector<int>{4, 5, 3, 2, 1, 0}));
        for (const QJsonValue& t : transitions) {
            const double start = t.toObject().value(QStringLiteral("start_s")).toDouble();
            EXPECT_GT(start, lastStart);
            EXPECT_GT(t.toObject().value(QStringLiteral("end_s")).toDouble(), start);
            lastStart = start;
        }
    }
}

TEST(FloorsCli, TextOutputAndThePhoneAppFormats) {
    QTemporaryDir dir;
    for (const char* format : {"phyphox", "sensor-logger"}) {
        const QString log = simulate(dir, QStringLiteral("%1.csv").arg(QLatin1String(format)),
                                     {QStringLiteral("--format"), QLatin1String(format)});
        const ProcessResult r = runWaymark({QStringLiteral("floors"), log});
        ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
        EXPECT_TRUE(r.out.contains(QStringLiteral("floors:      6"))) << r.out.toStdString();
        EXPECT_TRUE(r.out.contains(QStringLiteral("transitions: 5"))) << r.out.toStdString();
    }
}

TEST(FloorsCli, AReferenceLogRemovesAStorm) {
    QTemporaryDir dir;
    const QString ref = dir.filePath(QStringLiteral("ref.csv"));
    const QString log = simulate(dir, QStringLiteral("storm.csv"),
                                 {QStringLiteral("--drift-hpa-per-day"), QStringLiteral("15"),
                                  QStringLiteral("--seed"), QStringLiteral("4"), QStringLiteral("--format"),
                                  QStringLiteral("sensor-logger"), QStringLiteral("--reference"), ref});
    const ProcessResult r = runWaymark(
        {QStringLiteral("floors"), log, QStringLiteral("--reference"), ref, QStringLiteral("--json")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    EXPECT_TRUE(
        o.value(QStringLiteral("reference")).toObject().value(QStringLiteral("aligned_by_clock")).toBool());
    const QJsonArray floors = o.value(QStringLiteral("floors")).toArray();
    ASSERT_EQ(floors.size(), 6);
    EXPECT_NEAR(floors.at(5).toObject().value(QStringLiteral("elevation_m")).toDouble(), 21.7, 0.5);
}

TEST(FloorsCli, RevisitsSingleFloorAndNoise) {
    QTemporaryDir dir;
    auto floorsOf = [&](const QString& scenario) {
        const QString log =
            simulate(dir, scenario + QStringLiteral(".csv"), {QStringLiteral("--scenario"), scenario});
        const ProcessResult r = runWaymark({QStringLiteral("floors"), log, QStringLiteral("--json")});
        EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
        return QJsonDocument::fromJson(r.out.toUtf8()).object();
    };
    const QJsonObject revisit = floorsOf(QStringLiteral("revisit"));
    ASSERT_EQ(revisit.value(QStringLiteral("floors")).toArray().size(), 2);
    EXPECT_EQ(revisit.value(QStringLiteral("floors"))
                  .toArray()
                  .at(0)
                  .toObject()
                  .value(QStringLiteral("spans"))
                  .toArray()
                  .size(),
              2);
    for (const QString& one : {QStringLiteral("single"), QStringLiteral("noise")}) {
        const QJsonObject o = floorsOf(one);
        EXPECT_EQ(o.value(QStringLiteral("floors")).toArray().size(), 1) << one.toStdString();
        EXPECT_TRUE(o.value(QStringLiteral("transitions")).toArray().isEmpty()) << one.toStdString();
    }
}

TEST(FloorsCli, BadLogsAndUsage) {
    QTemporaryDir dir;
    test::writeFile(dir.filePath(QStringLiteral("bad.csv")), "time,pressure\n0,1013\n1,abc\n2,abc\n");
    const ProcessResult bad = runWaymark({QStringLiteral("floors"), dir.filePath(QStringLiteral("bad.csv"))});
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_TRUE(bad.err.contains(QStringLiteral("bad.csv"))) << bad.err.toStdString();
    EXPECT_EQ(runWaymark({QStringLiteral("floors"), dir.filePath(QStringLiteral("none.csv"))}).exitCode, 2);
    EXPECT_EQ(runWaymark({QStringLiteral("floors")}).exitCode, 2);
    test::writeFile(dir.filePath(QStringLiteral("ok.csv")), "time,pressure\n0,1013\n1,1013\n2,1013\n");
    EXPECT_EQ(runWaymark({QStringLiteral("floors"), dir.filePath(QStringLiteral("ok.csv")),
                          QStringLiteral("--method"), QStringLiteral("magic")})
                  .exitCode,
              2);
    EXPECT_EQ(runWaymark({QStringLiteral("floors"), dir.filePath(QStringLiteral("ok.csv")),
                          QStringLiteral("--k"), QStringLiteral("lots")})
                  .exitCode,
              2);
    const ProcessResult help = runWaymark({QStringLiteral("--help")});
    EXPECT_TRUE(help.out.contains(QStringLiteral("floors")));
    EXPECT_TRUE(help.out.contains(QStringLiteral("render-stack")));
}

TEST(FloorsCli, ASpreadsheetRoundedPhoneLogWithTheDefaults) {
    // The log: a phone carried up six floors (1 Hz, stays of 20–40 s), exported by Sensor Logger
    // and saved again by a spreadsheet that rounded `time` to 1.68164E+18 on every row.
    QTemporaryDir dir;
    const QString exported = simulate(dir, QStringLiteral("Barometer.csv"),
                                      {QStringLiteral("--scenario"), QStringLiteral("phone"),
                                       QStringLiteral("--format"), QStringLiteral("sensor-logger")});
    QList<QByteArray> lines = test::readFile(exported).split('\n');
    for (int i = 1; i < lines.size(); ++i)
        if (!lines[i].isEmpty())
            lines[i] = "1.68164E+18" + lines[i].mid(lines[i].indexOf(','));
    const QString rounded = dir.filePath(QStringLiteral("Barometer-rounded.csv"));
    test::writeFile(rounded, lines.join('\n'));
    const ProcessResult r = runWaymark({QStringLiteral("floors"), rounded, QStringLiteral("--json")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("using “seconds_elapsed” instead"))) << r.err.toStdString();
    const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    EXPECT_EQ(o.value(QStringLiteral("method")).toString(), QStringLiteral("changepoint"));
    EXPECT_EQ(o.value(QStringLiteral("floors")).toArray().size(), 6);
    EXPECT_EQ(o.value(QStringLiteral("transitions")).toArray().size(), 5);
}

TEST(PressureMapCli, TheDemoRouteRunAsATemperatureMapWithItsElevator) {
    // The simulator drives the demo's entrance map and writes its path beside the log; pressure-map
    // draws the temperature along it and finds the elevator where it rode.
    QTemporaryDir dir;
    const QString project = test::sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark"));
    const QString path = dir.filePath(QStringLiteral("trajectory.txt"));
    const QString log =
        simulate(dir, QStringLiteral("route.csv"),
                 {QStringLiteral("--scenario"), QStringLiteral("route"), QStringLiteral("--project"), project,
                  QStringLiteral("--map"), QStringLiteral("entrance"), QStringLiteral("--trajectory"), path,
                  QStringLiteral("--format"), QStringLiteral("sensor-logger")});
    ASSERT_TRUE(QFileInfo::exists(path));
    const QString png = dir.filePath(QStringLiteral("temperature.png"));
    const ProcessResult r = runWaymark(
        {QStringLiteral("pressure-map"), project, QStringLiteral("--map"), QStringLiteral("entrance"),
         QStringLiteral("--log"), log, QStringLiteral("--trajectory"), path, QStringLiteral("--quantity"),
         QStringLiteral("pressure"), QStringLiteral("--out"), png, QStringLiteral("--json")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject o = QJsonDocument::fromJson(r.out.toUtf8()).object();
    EXPECT_TRUE(o.value(QStringLiteral("aligned_by_clock")).toBool());
    EXPECT_EQ(o.value(QStringLiteral("floors")).toInt(), 2);
    const QJsonObject grid = o.value(QStringLiteral("grid")).toObject();
    EXPECT_GT(grid.value(QStringLiteral("cells_with_value")).toInt(), 100);
    EXPECT_GT(grid.value(QStringLiteral("max")).toDouble(), grid.value(QStringLiteral("min")).toDouble());
    const QJsonArray candidates = o.value(QStringLiteral("elevator_candidates")).toArray();
    ASSERT_EQ(candidates.size(), 1);
    const QJsonObject c = candidates.at(0).toObject();
    // sn-11, Elevator A's node on the entrance map.
    EXPECT_NEAR(c.value(QStringLiteral("x")).toDouble(), 17.519, 0.3);
    EXPECT_NEAR(c.value(QStringLiteral("y")).toDouble(), 7.456, 0.3);
    const QJsonArray rides = c.value(QStringLiteral("rides")).toArray();
    ASSERT_EQ(rides.size(), 2);
    EXPECT_EQ(rides.at(0).toObject().value(QStringLiteral("to_floor")).toInt(), 1);
    const QImage image(png);
    ASSERT_FALSE(image.isNull());
    EXPECT_GT(image.width(), 400);

    // Bad input: a trajectory line that is not 8 numbers, a map that does not exist.
    test::writeFile(dir.filePath(QStringLiteral("bad.txt")),
                    "# t x y z qx qy qz qw\n0 1 2 3 0 0 0 1\n1 1 2\n");
    const ProcessResult bad =
        runWaymark({QStringLiteral("pressure-map"), project, QStringLiteral("--map"),
                    QStringLiteral("entrance"), QStringLiteral("--log"), log, QStringLiteral("--trajectory"),
                    dir.filePath(QStringLiteral("bad.txt")), QStringLiteral("--out"), png});
    EXPECT_EQ(bad.exitCode, 1);
    EXPECT_TRUE(bad.err.contains(QStringLiteral("bad.txt: line 3"))) << bad.err.toStdString();
    EXPECT_EQ(runWaymark({QStringLiteral("pressure-map"), project, QStringLiteral("--map"),
                          QStringLiteral("nowhere"), QStringLiteral("--log"), log,
                          QStringLiteral("--trajectory"), path, QStringLiteral("--out"), png})
                  .exitCode,
              2);
}

TEST(RenderStackCli, RendersTheDemoWithNoDisplay) {
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("stack.png"));
    const ProcessResult r =
        runWaymark({QStringLiteral("render-stack"),
                    test::sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark")),
                    QStringLiteral("--out"), png, QStringLiteral("--size"), QStringLiteral("800x500"),
                    QStringLiteral("--camera"), QStringLiteral("side")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("private Xvfb"))) << r.err.toStdString();
    const QImage image(png);
    EXPECT_EQ(image.size(), QSize(800, 500));
    EXPECT_FALSE(image.isGrayscale());
    const ProcessResult badSize =
        runWaymark({QStringLiteral("render-stack"),
                    test::sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark")),
                    QStringLiteral("--out"), png, QStringLiteral("--size"), QStringLiteral("big")});
    EXPECT_EQ(badSize.exitCode, 2);
    const ProcessResult badCamera =
        runWaymark({QStringLiteral("render-stack"),
                    test::sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark")),
                    QStringLiteral("--out"), png, QStringLiteral("--camera"), QStringLiteral("fisheye")});
    EXPECT_EQ(badCamera.exitCode, 2);
    EXPECT_EQ(runWaymark({QStringLiteral("render-stack"),
                          test::sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark"))})
                  .exitCode,
              2);
}
