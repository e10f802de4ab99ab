// End-to-end: `waymark route`, `waymark topology` and `waymark align` on the demo hospital, run as CI runs
// them, with no display.
#include "support/nav2_map_io.h"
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

#include <cmath>
#include <map>
#include <queue>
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

/// A demo map read without Waymark's code: Qt's image reader, nav2's rule (support/nav2_map_io.h), and
/// the documented traversal rule -- occupied and unknown cells blocked, free cells within the robot
/// radius of an occupied cell (centre to centre) inflated.
struct IndependentGrid {
    int width = 0, height = 0;
    double resolution = 0, originX = 0, originY = 0;
    std::vector<char> traversable; ///< row 0 at the bottom

    bool open(int col, int row) const {
        return col >= 0 && row >= 0 && col < width && row < height &&
               traversable[std::size_t(row) * std::size_t(width) + std::size_t(col)];
    }
    std::pair<int, int> cellOf(double x, double y) const {
        return {int(std::floor((x - originX) / resolution)), int(std::floor((y - originY) / resolution))};
    }
    double distanceToCentre(double x, double y) const {
        const auto [c, r] = cellOf(x, y);
        return std::hypot(x - (originX + (c + 0.5) * resolution), y - (originY + (r + 0.5) * resolution));
    }
    /// Dijkstra over traversable cells, 8-connected, diagonals only between two traversable cells; in cells.
    std::vector<double> distancesFrom(int col, int row) const {
        std::vector<double> d(traversable.size(), INFINITY);
        using Entry = std::pair<double, int>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
        d[std::size_t(row * width + col)] = 0;
        queue.push({0.0, row * width + col});
        while (!queue.empty()) {
            const auto [g, i] = queue.top();
            queue.pop();
            if (g > d[std::size_t(i)])
                continue;
            const int c = i % width, r = i / width;
            for (int dr = -1; dr <= 1; ++dr)
                for (int dc = -1; dc <= 1; ++dc) {
                    if ((dr == 0 && dc == 0) || !open(c + dc, r + dr))
                        continue;
                    if (dr != 0 && dc != 0 && (!open(c + dc, r) || !open(c, r + dr)))
                        continue;
                    const double next = g + (dr != 0 && dc != 0 ? std::sqrt(2.0) : 1.0);
                    const std::size_t j = std::size_t((r + dr) * width + c + dc);
                    if (next < d[j]) {
                        d[j] = next;
                        queue.push({next, int(j)});
                    }
                }
        }
        return d;
    }
};

IndependentGrid readDemoMap(const QString& yamlPath, double robotRadiusM) {
    std::map<QString, QString> fields;
    for (const QByteArray& line : test::readFile(yamlPath).split('\n'))
        if (const int colon = line.indexOf(':'); colon > 0)
            fields[QString::fromUtf8(line.left(colon)).trimmed()] =
                QString::fromUtf8(line.mid(colon + 1)).trimmed();
    IndependentGrid g;
    g.resolution = fields[QStringLiteral("resolution")].toDouble();
    const QStringList origin = fields[QStringLiteral("origin")]
                                   .remove(QLatin1Char('['))
                                   .remove(QLatin1Char(']'))
                                   .split(QLatin1Char(','));
    g.originX = origin.value(0).toDouble();
    g.originY = origin.value(1).toDouble();
    test::nav2::LoadParameters p;
    p.occupied_thresh = fields[QStringLiteral("occupied_thresh")].toDouble();
    p.free_thresh = fields[QStringLiteral("free_thresh")].toDouble();
    p.negate = fields[QStringLiteral("negate")] == QLatin1String("1");
    const QImage image = QImage(QFileInfo(yamlPath).dir().filePath(fields[QStringLiteral("image")]))
                             .convertToFormat(QImage::Format_Grayscale8);
    g.width = image.width();
    g.height = image.height();
    std::vector<int> cells(std::size_t(g.width) * std::size_t(g.height));
    for (int y = 0; y < g.height; ++y)
        for (int x = 0; x < g.width; ++x)
            cells[std::size_t(g.height - 1 - y) * std::size_t(g.width) + std::size_t(x)] =
                test::nav2::loadGrey(image.constScanLine(y)[x], p);
    g.traversable.assign(cells.size(), 0);
    for (std::size_t i = 0; i < cells.size(); ++i)
        g.traversable[i] = cells[i] == 0;
    const double r = robotRadiusM / g.resolution;
    const int reach = int(std::floor(r + 1e-9));
    for (int row = 0; row < g.height; ++row)
        for (int col = 0; col < g.width; ++col) {
            if (cells[std::size_t(row) * std::size_t(g.width) + std::size_t(col)] != 100)
                continue;
            for (int dr = -reach; dr <= reach; ++dr)
                for (int dc = -reach; dc <= reach; ++dc)
                    if (dr * dr + dc * dc <= r * r + 1e-9 && col + dc >= 0 && row + dr >= 0 &&
                        col + dc < g.width && row + dr < g.height)
                        g.traversable[std::size_t(row + dr) * std::size_t(g.width) + std::size_t(col + dc)] =
                            0;
        }
    return g;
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

namespace {

/// The values of the graph against the project file itself and an independent computation: node
/// positions are the poses in the project, links cost 0, a connector its travel time, and a local edge
/// (the distance from each node to the centre of its cell + the shortest grid path between the cells,
/// by Dijkstra on the independently read map) / speed.
void expectRealValues(const QJsonObject& graph, double robotRadiusM, double speed) {
    const QJsonObject project = QJsonDocument::fromJson(test::readFile(demo())).object();
    std::map<std::pair<QString, QString>, std::pair<double, double>> poses; // (id, map) -> position
    for (const QJsonValue& poi : project[QStringLiteral("pois")].toArray())
        poses[{poi[QStringLiteral("id")].toString(), poi[QStringLiteral("map")].toString()}] = {
            poi[QStringLiteral("pose")][0].toDouble(), poi[QStringLiteral("pose")][1].toDouble()};
    for (const QJsonValue& sn : project[QStringLiteral("switching_nodes")].toArray())
        for (const QJsonValue& placement : sn[QStringLiteral("placements")].toArray())
            poses[{sn[QStringLiteral("id")].toString(), placement[QStringLiteral("map")].toString()}] = {
                placement[QStringLiteral("pose")][0].toDouble(),
                placement[QStringLiteral("pose")][1].toDouble()};
    std::map<QString, double> travelTimes;
    for (const QJsonValue& c : project[QStringLiteral("connectors")].toArray())
        travelTimes[c[QStringLiteral("id")].toString()] = c[QStringLiteral("travel_time_s")].toDouble();
    std::map<QString, QString> mapFiles;
    for (const QJsonValue& m : project[QStringLiteral("maps")].toArray())
        mapFiles[m[QStringLiteral("id")].toString()] = m[QStringLiteral("file")].toString();

    struct Node {
        QString frame;
        double x, y;
    };
    std::map<qint64, Node> nodes;
    const QJsonArray features = graph[QStringLiteral("features")].toArray();
    for (const QJsonValue& f : features) {
        const QJsonObject properties = f[QStringLiteral("properties")].toObject();
        if (f[QStringLiteral("geometry")][QStringLiteral("type")] != QStringLiteral("Point"))
            continue;
        const QString frame = properties[QStringLiteral("frame")].toString();
        const QString id = properties[QStringLiteral("metadata")][QStringLiteral("waymark_id")].toString();
        const auto pose = poses.find({id, frame});
        ASSERT_NE(pose, poses.end()) << id.toStdString() << " on " << frame.toStdString()
                                     << " is not in the project";
        const QJsonArray xy = f[QStringLiteral("geometry")][QStringLiteral("coordinates")].toArray();
        EXPECT_NEAR(xy[0].toDouble(), pose->second.first, 1e-3) << id.toStdString();
        EXPECT_NEAR(xy[1].toDouble(), pose->second.second, 1e-3) << id.toStdString();
        nodes[properties[QStringLiteral("id")].toInteger()] = {frame, pose->second.first,
                                                               pose->second.second};
    }

    std::map<QString, IndependentGrid> grids;
    std::map<std::pair<QString, std::pair<int, int>>, std::vector<double>>
        distances; // per map and start cell
    int local = 0, exact = 0, links = 0, connectors = 0;
    for (const QJsonValue& f : features) {
        const QJsonObject properties = f[QStringLiteral("properties")].toObject();
        if (f[QStringLiteral("geometry")][QStringLiteral("type")] != QStringLiteral("LineString"))
            continue;
        const Node& a = nodes.at(properties[QStringLiteral("startid")].toInteger());
        const Node& b = nodes.at(properties[QStringLiteral("endid")].toInteger());
        const QJsonObject metadata = properties[QStringLiteral("metadata")].toObject();
        const QString kind = metadata[QStringLiteral("kind")].toString();
        const double cost = properties[QStringLiteral("cost")].toDouble();
        if (metadata.contains(QStringLiteral("connector"))) {
            ++connectors;
            EXPECT_DOUBLE_EQ(cost, travelTimes.at(metadata[QStringLiteral("connector")].toString()));
        } else if (a.frame != b.frame) {
            ++links;
            EXPECT_EQ(cost, 0.0) << "a tag shared by two maps";
        } else {
            ++local;
            const QString map = a.frame;
            if (!grids.count(map))
                grids[map] = readDemoMap(QFileInfo(demo()).dir().filePath(mapFiles.at(map)), robotRadiusM);
            const IndependentGrid& g = grids.at(map);
            const double straight = std::hypot(a.x - b.x, a.y - b.y);
            EXPECT_GE(cost * speed, straight - 1e-9) << "no path is shorter than the straight line";
            const auto ca = g.cellOf(a.x, a.y), cb = g.cellOf(b.x, b.y);
            if (!g.open(ca.first, ca.second) || !g.open(cb.first, cb.second))
                continue; // a node the planner snaps to a nearby cell
            auto& d = distances[{map, ca}];
            if (d.empty())
                d = g.distancesFrom(ca.first, ca.second);
            const double cells = d[std::size_t(cb.second * g.width + cb.first)];
            ASSERT_TRUE(std::isfinite(cells)) << "no independent path on " << map.toStdString();
            const double length =
                g.distanceToCentre(a.x, a.y) + g.distanceToCentre(b.x, b.y) + cells * g.resolution;
            EXPECT_NEAR(cost, length / speed, 1e-5 * length + 1e-6)
                << map.toStdString() << ' ' << kind.toStdString();
            EXPECT_NEAR(metadata[QStringLiteral("length_m")].toDouble(), length, 1.5e-3);
            ++exact;
        }
    }
    EXPECT_EQ(connectors, 2 * 2);
    EXPECT_EQ(links, 2 * 7);
    EXPECT_EQ(local, 2 * 49);
    EXPECT_GE(exact, local * 3 / 4) << "most local costs are checked exactly";
}

} // namespace

TEST(TopologyCommand, GeoJsonIsANav2RouteGraph) {
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("graph.geojson"));
    const CliResult r =
        runCli({QStringLiteral("topology"), demo(), QStringLiteral("--format"), QStringLiteral("geojson"),
                QStringLiteral("--out"), file, QStringLiteral("--robot-radius"), QStringLiteral("0.3"),
                QStringLiteral("--speed"), QStringLiteral("0.8")});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.err.isEmpty()) << r.err.toStdString(); // no topology problems on the demo
    const QJsonObject graph = QJsonDocument::fromJson(test::readFile(file)).object();
    expectRealValues(graph, 0.3, 0.8);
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
