// End-to-end: `waymark route`, `waymark topology` and `waymark align` on the demo hospital, run as CI runs
// them, with no display.
#include "support/test_files.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSet>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <map>
#include <set>

using namespace waymark;

namespace {

struct CliResult {
    int exitCode = -1;
    QString out;
    QString err;
};

CliResult runCli(const QStringList& args) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY"));
    env.remove(QStringLiteral("WAYLAND_DISPLAY"));
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(WAYMARK_CLI), args);
    if (!p.waitForFinished(120000) || p.exitStatus() == QProcess::CrashExit)
        return {};
    return {p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()),
            QString::fromUtf8(p.readAllStandardError())};
}

QString demo() {
    return test::sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark"));
}

// A copy of the demo (project and maps) to change.
QString copyDemo(const QTemporaryDir& dir) {
    const QDir source(test::sourcePath(QStringLiteral("resources/demo")));
    for (QDirIterator it(source.path(), QDir::Files, QDirIterator::Subdirectories); it.hasNext();) {
        const QString file = it.next();
        const QString target = dir.filePath(source.relativeFilePath(file));
        QDir().mkpath(QFileInfo(target).absolutePath());
        QFile::copy(file, target);
    }
    return dir.filePath(QStringLiteral("bispebjerg.waymark"));
}

QJsonObject parse(const QString& text) {
    return QJsonDocument::fromJson(text.toUtf8()).object();
}

QStringList legMaps(const QJsonObject& route) {
    QStringList maps;
    for (const QJsonValue& leg : route[QStringLiteral("legs")].toArray())
        maps << leg[QStringLiteral("map")].toString();
    return maps;
}

QStringList routeArgs(const QString& project, const char* from, const char* to,
                      const QStringList& more = {}) {
    return QStringList{QStringLiteral("route"),  project,
                       QStringLiteral("--from"), QString::fromUtf8(from),
                       QStringLiteral("--to"),   QString::fromUtf8(to)} +
           more;
}

} // namespace

TEST(RouteCommand, IntensiveCareStationToAmaEntrance) {
    const CliResult text =
        runCli(routeArgs(demo(), "Intensive Care Station", "AMA Entrance", {"--at", "10:15"}));
    ASSERT_EQ(text.exitCode, 0) << text.err.toStdString();
    EXPECT_TRUE(text.out.contains(QStringLiteral("3 switching node(s), 4 local map leg(s)")))
        << text.out.toStdString();

    const CliResult json = runCli(routeArgs(demo(), "Intensive Care Station", "AMA Entrance", {"--json"}));
    ASSERT_EQ(json.exitCode, 0) << json.err.toStdString();
    const QJsonObject route = parse(json.out);
    QStringList ids, kinds;
    for (const QJsonValue& n : route[QStringLiteral("nodes")].toArray()) {
        for (const char* key : {"id", "name", "kind"})
            EXPECT_TRUE(n.toObject().contains(QLatin1String(key))) << key;
        ids << n[QStringLiteral("id")].toString();
        kinds << n[QStringLiteral("kind")].toString();
    }
    EXPECT_EQ(ids.mid(1, 3), (QStringList{"sn-1", "sn-2", "sn-3"}));
    EXPECT_EQ(kinds, (QStringList{"poi", "switching", "switching", "switching", "poi"}));
    EXPECT_EQ(legMaps(route), (QStringList{"icu", "waiting", "offices", "ama"}));
    double sum = 0;
    for (const QJsonValue& leg : route[QStringLiteral("legs")].toArray()) {
        for (const char* key : {"map", "from", "to", "length_m"})
            EXPECT_TRUE(leg.toObject().contains(QLatin1String(key))) << key;
        sum += leg[QStringLiteral("length_m")].toDouble();
        EXPECT_GE(leg[QStringLiteral("path")].toArray().size(), 2);
    }
    EXPECT_NEAR(route[QStringLiteral("length_m")].toDouble(), sum, 0.01);
    EXPECT_GT(route[QStringLiteral("duration_s")].toDouble(), 90.0);
    EXPECT_EQ(route[QStringLiteral("legs")][0][QStringLiteral("from")].toString(), ids.front());
}

TEST(RouteCommand, TheTunnelScheduleDecidesAtHalfPastNine) {
    const auto maps = [](const char* at, const char* day) {
        const CliResult r = runCli(
            routeArgs(demo(), "Main Entrance", "Goods Reception", {"--at", at, "--day", day, "--json"}));
        EXPECT_EQ(r.exitCode, 0) << r.err.toStdString();
        return legMaps(parse(r.out));
    };
    EXPECT_EQ(maps("09:30", "tue"), (QStringList{"entrance", "service"}));
    EXPECT_EQ(maps("14:00", "tue"), (QStringList{"entrance", "tunnel", "service"}));
    EXPECT_EQ(maps("09:30", "sun"), (QStringList{"entrance", "tunnel", "service"}));
    // A slower robot sees the same choice; its times scale.
    const CliResult slow = runCli(routeArgs(demo(), "Main Entrance", "Goods Reception",
                                            {"--at", "14:00", "--day", "tue", "--speed", "0.5", "--json"}));
    const CliResult fast = runCli(
        routeArgs(demo(), "Main Entrance", "Goods Reception", {"--at", "14:00", "--day", "tue", "--json"}));
    EXPECT_NEAR(parse(slow.out)[QStringLiteral("duration_s")].toDouble(),
                2 * parse(fast.out)[QStringLiteral("duration_s")].toDouble(), 0.05);
}

TEST(RouteCommand, NoRouteExitsOneWithTheReason) {
    QTemporaryDir dir;
    const QString project = copyDemo(dir);
    QJsonObject root = QJsonDocument::fromJson(test::readFile(project)).object();
    QJsonArray nodes = root[QStringLiteral("switching_nodes")].toArray();
    for (int i = 0; i < nodes.size(); ++i) {
        QJsonObject n = nodes[i].toObject();
        if (n[QStringLiteral("id")] != QStringLiteral("sn-3"))
            continue;
        QJsonArray placements;
        for (const QJsonValue& p : n[QStringLiteral("placements")].toArray())
            if (p[QStringLiteral("map")] != QStringLiteral("ama"))
                placements.append(p);
        n[QStringLiteral("placements")] = placements;
        nodes[i] = n;
    }
    root[QStringLiteral("switching_nodes")] = nodes;
    test::writeFile(project, QJsonDocument(root).toJson());
    const CliResult r = runCli(routeArgs(project, "Intensive Care Station", "AMA Entrance"));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(
        r.err.contains(QStringLiteral("no route from POI “Intensive Care Station” to POI “AMA Entrance”")))
        << r.err.toStdString();
    EXPECT_TRUE(
        r.err.contains(QStringLiteral("switching node “Offices / AMA” is placed on map “offices” only")))
        << r.err.toStdString();
    EXPECT_TRUE(r.out.isEmpty());
}

TEST(RouteCommand, BadInputAndUsage) {
    const CliResult unknown = runCli(routeArgs(demo(), "Intensive Care Station", "Cafeteria"));
    EXPECT_EQ(unknown.exitCode, 1);
    EXPECT_TRUE(unknown.err.contains(QStringLiteral("“Cafeteria”")));
    EXPECT_EQ(runCli(routeArgs(demo(), "Intensive Care Station", "Kitchen", {"--at", "25:00"})).exitCode, 2);
    EXPECT_EQ(runCli(routeArgs(demo(), "Intensive Care Station", "Kitchen", {"--day", "someday"})).exitCode,
              2);
    EXPECT_EQ(
        runCli(routeArgs(demo(), "Intensive Care Station", "Kitchen", {"--robot-radius", "-1"})).exitCode, 2);
    EXPECT_EQ(runCli({QStringLiteral("route"), demo(), QStringLiteral("--from"), QStringLiteral("Kitchen")})
                  .exitCode,
              2);
    // POIs may be named by id as well.
    EXPECT_EQ(runCli(routeArgs(demo(), "poi-1", "poi-2", {"--at", "12:00"})).exitCode, 0);
    const CliResult help = runCli({QStringLiteral("--help")});
    for (const char* command : {"route", "topology", "align"})
        EXPECT_TRUE(help.out.contains(QLatin1String(command))) << command;
}

TEST(RouteCommand, DrawsEachLegOnItsMap) {
    QTemporaryDir dir;
    const CliResult r = runCli(
        routeArgs(demo(), "Intensive Care Station", "Kitchen", {"--at", "12:00", "--images", dir.path()}));
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    const QStringList files = QDir(dir.path()).entryList({QStringLiteral("*.png")}, QDir::Files, QDir::Name);
    EXPECT_EQ(files,
              (QStringList{"leg-1-icu.png", "leg-2-waiting.png", "leg-4-entrance.png", "leg-5-service.png"}));
    for (const QString& f : files) {
        const QImage image(dir.filePath(f));
        ASSERT_FALSE(image.isNull()) << f.toStdString();
        // The path is drawn in the route colour.
        int routePixels = 0;
        for (int y = 0; y < image.height(); y += 2)
            for (int x = 0; x < image.width(); x += 2)
                routePixels += image.pixelColor(x, y) == QColor(0, 160, 60);
        EXPECT_GT(routePixels, 50) << f.toStdString();
    }
}

TEST(TopologyCommand, GeoJsonIsANav2RouteGraph) {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("graph.geojson"));
    const CliResult r = runCli({QStringLiteral("topology"), demo(), QStringLiteral("--format"),
                                QStringLiteral("geojson"), QStringLiteral("--out"), file});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.err.isEmpty()) << r.err.toStdString(); // no topology problems on the demo
    const QJsonObject graph = QJsonDocument::fromJson(test::readFile(file)).object();
    EXPECT_EQ(graph[QStringLiteral("type")].toString(), QStringLiteral("FeatureCollection"));
    std::set<qint64> ids;
    std::map<qint64, QString> frames;
    std::set<std::pair<qint64, qint64>> directed;
    int points = 0, lines = 0;
    for (const QJsonValue& f : graph[QStringLiteral("features")].toArray()) {
        EXPECT_EQ(f[QStringLiteral("type")].toString(), QStringLiteral("Feature"));
        const QJsonObject geometry = f[QStringLiteral("geometry")].toObject();
        const QJsonObject properties = f[QStringLiteral("properties")].toObject();
        ASSERT_TRUE(properties[QStringLiteral("id")].isDouble());
        const qint64 id = properties[QStringLiteral("id")].toInteger(-1);
        EXPECT_GE(id, 0); // nav2 reads ids as unsigned integers
        EXPECT_TRUE(ids.insert(id).second) << "ids are unique across nodes and edges";
        EXPECT_TRUE(properties[QStringLiteral("metadata")].isObject());
        if (geometry[QStringLiteral("type")] == QStringLiteral("Point")) {
            ++points;
            EXPECT_EQ(geometry[QStringLiteral("coordinates")].toArray().size(), 2);
            frames[id] = properties[QStringLiteral("frame")].toString();
            EXPECT_FALSE(frames[id].isEmpty());
        } else {
            ASSERT_EQ(geometry[QStringLiteral("type")].toString(), QStringLiteral("LineString"));
            ++lines;
            EXPECT_GE(geometry[QStringLiteral("coordinates")].toArray().size(), 2);
            EXPECT_TRUE(properties[QStringLiteral("cost")].isDouble());
            EXPECT_GE(properties[QStringLiteral("cost")].toDouble(), 0.0);
            directed.insert({properties[QStringLiteral("startid")].toInteger(-1),
                             properties[QStringLiteral("endid")].toInteger(-1)});
        }
    }
    EXPECT_EQ(points, 29);
    EXPECT_EQ(lines, 2 * (49 + 7 + 2)); // local edges, links, the elevator: both ways each
    for (const auto& [start, end] : directed) {
        EXPECT_TRUE(frames.count(start) && frames.count(end)) << "edges join nodes";
        EXPECT_TRUE(directed.count({end, start})) << "every edge is written in both directions";
    }
    QSet<QString> frameNames;
    for (const auto& [id, frame] : frames)
        frameNames.insert(frame);
    EXPECT_EQ(frameNames.size(), 8); // each local map is its own frame
}

TEST(TopologyCommand, JsonAndDot) {
    QTemporaryDir dir;
    const QString json = dir.filePath(QStringLiteral("t.json")), dot = dir.filePath(QStringLiteral("t.dot"));
    const CliResult j = runCli({QStringLiteral("topology"), demo(), QStringLiteral("--out"), json});
    ASSERT_EQ(j.exitCode, 0) << j.err.toStdString();
    EXPECT_TRUE(
        j.out.contains(QStringLiteral("29 node(s), 49 local edge(s), 7 link(s), 2 connector edge(s)")))
        << j.out.toStdString();
    const QJsonObject t = QJsonDocument::fromJson(test::readFile(json)).object();
    EXPECT_EQ(t[QStringLiteral("nodes")].toArray().size(), 29);
    EXPECT_EQ(t[QStringLiteral("edges")].toArray().size(), 58);
    EXPECT_TRUE(t[QStringLiteral("problems")].toArray().isEmpty());
    QSet<QString> keys;
    for (const QJsonValue& n : t[QStringLiteral("nodes")].toArray())
        keys.insert(n[QStringLiteral("key")].toString());
    for (const QJsonValue& e : t[QStringLiteral("edges")].toArray()) {
        EXPECT_TRUE(keys.contains(e[QStringLiteral("from")].toString()));
        EXPECT_TRUE(keys.contains(e[QStringLiteral("to")].toString()));
    }

    ASSERT_EQ(runCli({QStringLiteral("topology"), demo(), QStringLiteral("--format"), QStringLiteral("dot"),
                      QStringLiteral("--out"), dot})
                  .exitCode,
              0);
    const QString text = QString::fromUtf8(test::readFile(dot));
    EXPECT_TRUE(text.startsWith(QStringLiteral("graph waymark {")));
    EXPECT_EQ(text.count(QStringLiteral("subgraph \"cluster_")), 8);
    EXPECT_EQ(text.count(QStringLiteral(" -- ")), 58);
    EXPECT_EQ(text.count(QLatin1Char('{')), text.count(QLatin1Char('}')));

    // A robot too large for the 1.2 m doors: the topology falls apart, and says where.
    const CliResult wide = runCli({QStringLiteral("topology"), demo(), QStringLiteral("--robot-radius"),
                                   QStringLiteral("0.7"), QStringLiteral("--out"), json});
    EXPECT_EQ(wide.exitCode, 0);
    EXPECT_TRUE(wide.err.contains(QStringLiteral("warning: "))) << wide.err.toStdString();
    const CliResult noFit =
        runCli(routeArgs(demo(), "Intensive Care Station", "Medical Secretariat", {"--robot-radius", "0.7"}));
    EXPECT_EQ(noFit.exitCode, 1);
    EXPECT_TRUE(noFit.err.contains(
        QStringLiteral("POI “Medical Secretariat” has no grid path on map “Offices” to switching node")))
        << noFit.err.toStdString();
    EXPECT_EQ(runCli({QStringLiteral("topology"), demo(), QStringLiteral("--format"), QStringLiteral("svg"),
                      QStringLiteral("--out"), json})
                  .exitCode,
              2);
}

TEST(AlignCommand, PrintsAndSavesFloorPlacements) {
    const CliResult show = runCli({QStringLiteral("align"), demo(), QStringLiteral("--json")});
    ASSERT_EQ(show.exitCode, 0) << show.err.toStdString();
    const QJsonArray floors = parse(show.out)[QStringLiteral("floors")].toArray();
    ASSERT_EQ(floors.size(), 2);
    EXPECT_EQ(floors[0][QStringLiteral("maps")].toArray().size(), 3);
    EXPECT_EQ(floors[1][QStringLiteral("maps")].toArray().size(), 5);

    QTemporaryDir dir;
    const QString project = copyDemo(dir);
    // The demo ships aligned: take its placements away first.
    QJsonObject root = QJsonDocument::fromJson(test::readFile(project)).object();
    QJsonArray maps = root[QStringLiteral("maps")].toArray();
    for (int i = 0; i < maps.size(); ++i) {
        QJsonObject m = maps[i].toObject();
        m.remove(QStringLiteral("placement"));
        maps.replace(i, m);
    }
    root.insert(QStringLiteral("maps"), maps);
    test::writeFile(project, QJsonDocument(root).toJson());
    const CliResult save = runCli({QStringLiteral("align"), project, QStringLiteral("--save")});
    ASSERT_EQ(save.exitCode, 0) << save.err.toStdString();
    EXPECT_TRUE(save.out.contains(QStringLiteral("saved 8 placement(s)")));
    int placed = 0;
    for (const QJsonValue& m :
         QJsonDocument::fromJson(test::readFile(project)).object()[QStringLiteral("maps")].toArray())
        placed += m[QStringLiteral("placement")].toArray().size() == 3;
    EXPECT_EQ(placed, 8);
    EXPECT_EQ(runCli({QStringLiteral("validate"), project}).exitCode, 0);
    EXPECT_TRUE(runCli({QStringLiteral("align"), project, QStringLiteral("--save")})
                    .out.contains(QStringLiteral("nothing saved")));
    // The heuristic now spans maps; the route is the same.
    EXPECT_EQ(
        legMaps(parse(runCli(routeArgs(project, "Intensive Care Station", "AMA Entrance", {"--json"})).out)),
        (QStringList{"icu", "waiting", "offices", "ama"}));
}

TEST(TopologyCli, ValidateListsTheTopologysProblemsAndStrictFailsOnThem) {
    const QString project = demo();
    const CliResult clean = runCli({QStringLiteral("validate"), project, QStringLiteral("--strict")});
    EXPECT_EQ(clean.exitCode, 0) << clean.out.toStdString();
    EXPECT_TRUE(clean.out.contains(QStringLiteral("0 warning(s)")));
    // A robot 2 m wide fits through none of the demo's doors: paths and nodes it cannot use are listed,
    // as warnings (the project is still consistent), and --strict turns them into a failure.
    const QStringList wide{QStringLiteral("validate"), project, QStringLiteral("--robot-radius"),
                           QStringLiteral("2")};
    const CliResult warned = runCli(wide);
    EXPECT_EQ(warned.exitCode, 0);
    EXPECT_TRUE(warned.out.contains(QStringLiteral("has no grid path on map"))) << warned.out.toStdString();
    EXPECT_TRUE(warned.out.contains(QStringLiteral("closer to an obstacle"))) << warned.out.toStdString();
    EXPECT_EQ(runCli(wide + QStringList{QStringLiteral("--strict")}).exitCode, 1);
    const CliResult json = runCli(wide + QStringList{QStringLiteral("--json")});
    const QJsonObject o = QJsonDocument::fromJson(json.out.toUtf8()).object();
    EXPECT_TRUE(o[QStringLiteral("valid")].toBool());
    EXPECT_GT(o[QStringLiteral("warnings")].toInt(), 0);
    EXPECT_EQ(
        runCli({QStringLiteral("validate"), project, QStringLiteral("--robot-radius"), QStringLiteral("x")})
            .exitCode,
        2);
}
