// End-to-end: the waymark executable run the way CI users run it, with no display.
#include "support/test_files.h"

#include <QElapsedTimer>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRandomGenerator>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace waymark;
using waymark::test::writeFile;

namespace {

struct CliRun {
    int exitCode = -1;
    bool crashed = false;
    QString out;
    QString err;
};

CliRun runWaymark(const QStringList& args) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY"));
    env.remove(QStringLiteral("WAYLAND_DISPLAY"));
    env.remove(QStringLiteral("QT_QPA_PLATFORM")); // the test process itself runs offscreen
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(WAYMARK_CLI), args);
    if (!p.waitForFinished(120000))
        return {};
    return CliRun{p.exitCode(), p.exitStatus() == QProcess::CrashExit,
                  QString::fromUtf8(p.readAllStandardOutput()), QString::fromUtf8(p.readAllStandardError())};
}

QString demoProject() {
    return test::sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark"));
}

QJsonObject json(const QString& text) {
    return QJsonDocument::fromJson(text.toUtf8()).object();
}

} // namespace

TEST(Cli, VersionAndHelp) {
    const CliRun version = runWaymark({QStringLiteral("--version")});
    EXPECT_EQ(version.exitCode, 0);
    EXPECT_TRUE(version.out.startsWith(QStringLiteral("waymark ")));
    const CliRun help = runWaymark({QStringLiteral("--help")});
    EXPECT_EQ(help.exitCode, 0);
    for (const char* command : {"map-info", "validate", "export"})
        EXPECT_TRUE(help.out.contains(QLatin1String(command))) << command;
    for (const char* command : {"map-info", "validate", "export"}) {
        const CliRun commandHelp = runWaymark({QLatin1String(command), QStringLiteral("--help")});
        EXPECT_EQ(commandHelp.exitCode, 0) << command;
        EXPECT_TRUE(commandHelp.out.contains(QStringLiteral("Exit codes"))) << command;
    }
}

TEST(Cli, UsageErrorsExitTwo) {
    EXPECT_EQ(runWaymark({QStringLiteral("frobnicate")}).exitCode, 2);
    EXPECT_EQ(runWaymark({QStringLiteral("map-info")}).exitCode, 2);
    EXPECT_EQ(runWaymark({QStringLiteral("map-info"), QStringLiteral("a"), QStringLiteral("b")}).exitCode, 2);
    EXPECT_EQ(runWaymark({QStringLiteral("validate"), QStringLiteral("--bogus"), demoProject()}).exitCode, 2);
    EXPECT_EQ(runWaymark({QStringLiteral("export"), demoProject()}).exitCode, 2); // --out missing
    const CliRun missing = runWaymark({QStringLiteral("map-info"), QStringLiteral("/no/such/map.yaml")});
    EXPECT_EQ(missing.exitCode, 2);
    EXPECT_TRUE(missing.err.contains(QStringLiteral("no such file")));
}

TEST(Cli, TheEditorWithoutADisplaySaysSo) {
    const CliRun r = runWaymark({});
    EXPECT_EQ(r.exitCode, 2);
    EXPECT_TRUE(r.err.contains(QStringLiteral("needs a display"))) << r.err.toStdString();
}

TEST(Cli, MapInfoJson) {
    const CliRun r = runWaymark({QStringLiteral("map-info"),
                                 test::dataPath(QStringLiteral("maps/nav2/turtlebot3_world.yaml")),
                                 QStringLiteral("--json")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject o = json(r.out);
    EXPECT_EQ(o.value(QStringLiteral("width")).toInt(), 384);
    EXPECT_EQ(o.value(QStringLiteral("height")).toInt(), 384);
    EXPECT_DOUBLE_EQ(o.value(QStringLiteral("resolution")).toDouble(), 0.05);
    EXPECT_EQ(o.value(QStringLiteral("origin")).toArray(), (QJsonArray{-10, -10, 0}));
    const qint64 total =
        o.value(QStringLiteral("free")).toInteger() + o.value(QStringLiteral("occupied")).toInteger() +
        o.value(QStringLiteral("unknown")).toInteger() + o.value(QStringLiteral("partial")).toInteger();
    EXPECT_EQ(total, 384 * 384);
    EXPECT_EQ(o.value(QStringLiteral("partial")).toInteger(), 0);
}

TEST(Cli, MapInfoText) {
    const CliRun r =
        runWaymark({QStringLiteral("map-info"), test::dataPath(QStringLiteral("maps/nav2/depot.yaml"))});
    ASSERT_EQ(r.exitCode, 0);
    EXPECT_TRUE(r.out.contains(QStringLiteral("604 x 307 cells")));
    EXPECT_TRUE(r.out.contains(QStringLiteral("occupied:")));
}

TEST(Cli, MapInfoOnBadInputExitsOneWithTheReason) {
    QTemporaryDir dir;
    writeFile(dir.filePath(QStringLiteral("m.yaml")),
              "image: m.pgm\nresolution: 0.05\norigin: [0, 0, 0]\nfree_thresh: 0.2\n");
    writeFile(dir.filePath(QStringLiteral("m.pgm")), "P5\n2 2\n255\n\x01\x02\x03\x04");
    const CliRun r = runWaymark({QStringLiteral("map-info"), dir.filePath(QStringLiteral("m.yaml"))});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains(QStringLiteral("occupied_thresh"))) << r.err.toStdString();
}

TEST(Cli, MapInfoRefusesSamplesAboveTheMaximumGreyValue) {
    // The audit's file: 64 x 1, maxval 300, every sample 0xFFF0, scale mode (it used to print 64 free cells).
    QTemporaryDir dir;
    writeFile(dir.filePath(QStringLiteral("m.yaml")),
              "image: m.pgm\nmode: scale\nresolution: 0.05\norigin: [0, 0, 0]\n"
              "occupied_thresh: 0.65\nfree_thresh: 0.196\n");
    QByteArray pgm("P5\n64 1\n300\n");
    for (int i = 0; i < 64; ++i)
        pgm += QByteArray("\xff\xf0", 2);
    writeFile(dir.filePath(QStringLiteral("m.pgm")), pgm);
    const CliRun r = runWaymark(
        {QStringLiteral("map-info"), dir.filePath(QStringLiteral("m.yaml")), QStringLiteral("--json")});
    EXPECT_EQ(r.exitCode, 1) << r.out.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("m.pgm"))) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("pixel (0, 0)"))) << r.err.toStdString();
    EXPECT_TRUE(r.err.contains(QStringLiteral("above the maximum grey value 300"))) << r.err.toStdString();
}

TEST(Cli, ValidateTheDemo) {
    const CliRun r = runWaymark({QStringLiteral("validate"), demoProject()});
    EXPECT_EQ(r.exitCode, 0) << r.out.toStdString() << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("valid: 2 floor(s), 8 map(s)")));
    const CliRun j = runWaymark({QStringLiteral("validate"), demoProject(), QStringLiteral("--json")});
    EXPECT_TRUE(json(j.out).value(QStringLiteral("valid")).toBool());
}

TEST(Cli, ValidateFindsProblems) {
    QTemporaryDir dir;
    QJsonObject root = json(QString::fromUtf8(test::readFile(demoProject())));
    // Copy the demo with one POI moved off its map and one map file missing.
    QJsonArray pois = root.value(QStringLiteral("pois")).toArray();
    QJsonObject first = pois.at(0).toObject();
    first.insert(QStringLiteral("pose"), QJsonArray{500.0, 500.0, 0.0});
    pois.replace(0, first);
    root.insert(QStringLiteral("pois"), pois);
    QJsonArray maps = root.value(QStringLiteral("maps")).toArray();
    for (int i = 0; i < maps.size(); ++i) {
        QJsonObject m = maps.at(i).toObject();
        m.insert(QStringLiteral("file"), test::sourcePath(QStringLiteral("resources/demo/")) +
                                             m.value(QStringLiteral("file")).toString());
        if (i == 1)
            m.insert(QStringLiteral("file"), QStringLiteral("gone.yaml"));
        maps.replace(i, m);
    }
    root.insert(QStringLiteral("maps"), maps);
    writeFile(dir.filePath(QStringLiteral("p.waymark")), QJsonDocument(root).toJson());
    const CliRun r = runWaymark({QStringLiteral("validate"), dir.filePath(QStringLiteral("p.waymark"))});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.out.contains(QStringLiteral("outside map “icu”"))) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("gone.yaml"))) << r.out.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("not valid")));
}

TEST(Cli, ValidateIsFastWithThousandsOfPoisOnOneMap) {
    // Issue 15, fault 6: 5,000 more POIs on one map of the demo (around its own POIs, some on walls).
    // Pair-by-pair grid paths took 49 s for 4,000; the issue asks for under 10 s.
    QTemporaryDir dir;
    QJsonObject root = json(QString::fromUtf8(test::readFile(demoProject())));
    QJsonArray maps = root.value(QStringLiteral("maps")).toArray();
    for (int i = 0; i < maps.size(); ++i) {
        QJsonObject m = maps.at(i).toObject();
        m.insert(QStringLiteral("file"), test::sourcePath(QStringLiteral("resources/demo/")) +
                                             m.value(QStringLiteral("file")).toString());
        maps.replace(i, m);
    }
    root.insert(QStringLiteral("maps"), maps);
    QJsonArray pois = root.value(QStringLiteral("pois")).toArray();
    const QJsonObject anchor = pois.at(0).toObject();
    const QJsonArray at = anchor.value(QStringLiteral("pose")).toArray();
    QRandomGenerator rng(15);
    for (int k = 0; k < 5000; ++k) {
        QJsonObject poi = anchor;
        poi.insert(QStringLiteral("id"), QStringLiteral("extra-%1").arg(k));
        poi.insert(QStringLiteral("name"), QStringLiteral("Extra %1").arg(k));
        poi.insert(QStringLiteral("pose"), QJsonArray{at.at(0).toDouble() + rng.bounded(8.0) - 4.0,
                                                      at.at(1).toDouble() + rng.bounded(8.0) - 4.0, 0.0});
        pois.append(poi);
    }
    root.insert(QStringLiteral("pois"), pois);
    writeFile(dir.filePath(QStringLiteral("p.waymark")), QJsonDocument(root).toJson());
    QElapsedTimer timer;
    timer.start();
    const CliRun r = runWaymark({QStringLiteral("validate"), dir.filePath(QStringLiteral("p.waymark"))});
    const qint64 ms = timer.elapsed();
    EXPECT_FALSE(r.crashed);
    EXPECT_TRUE(r.exitCode == 0 || r.exitCode == 1) << r.err.toStdString();
    EXPECT_TRUE(r.out.contains(QStringLiteral("POI(s)"))) << r.out.left(2000).toStdString();
    EXPECT_LT(ms, 10000);
    std::printf("validate with 5,000 extra POIs on one map: %lld ms\n", static_cast<long long>(ms));
}

TEST(Cli, ValidateRefusesInconsistentAndNewerProjects) {
    QTemporaryDir dir;
    writeFile(dir.filePath(QStringLiteral("dangling.waymark")),
              R"({"format": "waymark-project", "version": 1, "maps": [],
                  "pois": [{"id": "p", "name": "X", "map": "nowhere", "pose": [0, 0, 0]}]})");
    const CliRun dangling =
        runWaymark({QStringLiteral("validate"), dir.filePath(QStringLiteral("dangling.waymark"))});
    EXPECT_EQ(dangling.exitCode, 1);
    EXPECT_TRUE(dangling.err.contains(QStringLiteral("“nowhere”")));
    writeFile(dir.filePath(QStringLiteral("newer.waymark")),
              R"({"format": "waymark-project", "version": 99})");
    const CliRun newer =
        runWaymark({QStringLiteral("validate"), dir.filePath(QStringLiteral("newer.waymark"))});
    EXPECT_EQ(newer.exitCode, 1);
    EXPECT_TRUE(newer.err.contains(QStringLiteral("newer Waymark")));
}

TEST(Cli, ExportTheDemo) {
    QTemporaryDir out;
    const CliRun r =
        runWaymark({QStringLiteral("export"), demoProject(), QStringLiteral("--out"), out.path()});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QJsonObject summary =
        json(QString::fromUtf8(test::readFile(out.filePath(QStringLiteral("project.json")))));
    for (const char* key : {"floors", "maps", "pois", "switching_nodes"})
        EXPECT_TRUE(summary.value(QLatin1String(key)).isArray()) << key;
    const QJsonArray maps = summary.value(QStringLiteral("maps")).toArray();
    EXPECT_EQ(maps.size(), 8);
    EXPECT_EQ(summary.value(QStringLiteral("pois")).toArray().size(), 14);
    for (const QJsonValue& m : maps) {
        const QString id = m.toObject().value(QStringLiteral("id")).toString();
        const QImage img(out.filePath(QStringLiteral("maps/%1.png").arg(id)));
        ASSERT_FALSE(img.isNull()) << id.toStdString();
        // Enlarged by whole pixels per cell, with the map's aspect.
        const int w = m.toObject().value(QStringLiteral("width")).toInt(),
                  h = m.toObject().value(QStringLiteral("height")).toInt();
        EXPECT_EQ(img.width() % w, 0) << id.toStdString();
        EXPECT_EQ(img.width() / w, img.height() / h) << id.toStdString();
    }
    const QJsonObject poi = summary.value(QStringLiteral("pois")).toArray().at(0).toObject();
    for (const char* key : {"id", "name", "map", "x", "y", "theta"})
        EXPECT_TRUE(poi.contains(QLatin1String(key))) << key;
}

TEST(Cli, NeverKilledBySignalOnGarbage) {
    QTemporaryDir dir;
    QRandomGenerator rng(42);
    const QByteArray prefixes[] = {"",
                                   "P5\n",
                                   "P2\n3 3\n",
                                   "P5\n64 64\n255\n",
                                   "{\"format\": \"waymark-project\", ",
                                   "image: g.pgm\nresolution: ",
                                   "\xef\xbb\xbf{"};
    for (int i = 0; i < 40; ++i) {
        QByteArray bytes = prefixes[i % std::size(prefixes)];
        const int n = int(rng.bounded(2000));
        for (int k = 0; k < n; ++k)
            bytes += char(rng.bounded(256));
        writeFile(dir.filePath(QStringLiteral("g.pgm")), bytes);
        writeFile(dir.filePath(QStringLiteral("g.yaml")),
                  i % 2 ? bytes
                        : QByteArray("image: g.pgm\nresolution: 0.1\norigin: [0,0,0]\noccupied_thresh: "
                                     "0.65\nfree_thresh: 0.2\n"));
        writeFile(dir.filePath(QStringLiteral("g.waymark")), bytes);
        for (const QStringList& args :
             {QStringList{QStringLiteral("map-info"), dir.filePath(QStringLiteral("g.yaml"))},
              QStringList{QStringLiteral("validate"), dir.filePath(QStringLiteral("g.waymark"))}}) {
            const CliRun r = runWaymark(args);
            EXPECT_FALSE(r.crashed) << args.join(QLatin1Char(' ')).toStdString();
            EXPECT_TRUE(r.exitCode == 1 || r.exitCode == 2) << r.exitCode;
            EXPECT_FALSE(r.err.isEmpty());
        }
    }
}
