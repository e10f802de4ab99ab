#include "io/project_file.h"
#include "io/ros_map.h"

#include "support/test_files.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <map>

#include <gtest/gtest.h>

using namespace waymark;
using waymark::test::writeFile;

namespace {

Project sample() {
    Project p;
    p.name = QStringLiteral("Test hospital");
    p.floors = {Floor{QStringLiteral("g"), QStringLiteral("Ground"), 0, 0, 1013.25},
                Floor{QStringLiteral("u"), QStringLiteral("Upper"), 1, 3.5, std::nullopt}};
    p.maps = {LocalMap{QStringLiteral("a"), QStringLiteral("Wing A"), QStringLiteral("g"),
                       QStringLiteral("maps/a.yaml"), nullptr, Pose2D{1, 2, 0.5}},
              LocalMap{QStringLiteral("b"), QStringLiteral("Wing B"), QString(),
                       QStringLiteral("maps/b.yaml"), nullptr, std::nullopt}};
    Poi poi;
    poi.id = QStringLiteral("p1");
    poi.name = QStringLiteral("Røntgen, \"East\"; 2nd");
    poi.mapId = QStringLiteral("a");
    poi.pose = {1.25, -3.5, 1.0};
    poi.category = PoiCategory::Lab;
    poi.department = QStringLiteral("Radiology");
    poi.phone = QStringLiteral("+45 1234 5678");
    poi.hours = QStringLiteral("Mon-Fri\n8-16");
    p.pois = {poi};
    SwitchingNode node{QStringLiteral("s1"), QStringLiteral("Door"), 17, {}};
    node.placements.insert(QStringLiteral("a"), {4, 5, 0.1});
    node.placements.insert(QStringLiteral("b"), {0.5, 0.25, -0.2});
    p.switchingNodes = {node};
    p.connectors = {Connector{
        QStringLiteral("c1"), QStringLiteral("Lift"), ConnectorKind::Stairs, {QStringLiteral("s1")}, 45}};
    return p;
}

QJsonObject sampleJson() {
    return QJsonDocument::fromJson(projectToJson(sample())).object();
}

std::string errorFor(const QJsonObject& root) {
    auto r = projectFromJson(QJsonDocument(root).toJson(), QStringLiteral("x.waymark"));
    return r ? std::string() : r.error().toString().toStdString();
}

/// Sets root[list][index][key] = value.
QJsonObject edited(const char* list, int index, const char* key, const QJsonValue& value) {
    QJsonObject root = sampleJson();
    QJsonArray array = root.value(QLatin1String(list)).toArray();
    QJsonObject item = array.at(index).toObject();
    if (value.isUndefined())
        item.remove(QLatin1String(key));
    else
        item.insert(QLatin1String(key), value);
    array.replace(index, item);
    root.insert(QLatin1String(list), array);
    return root;
}

} // namespace

TEST(ProjectFile, RoundTripsEverything) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("p.waymark"));
    ASSERT_FALSE(writeProjectFile(path, sample()));
    auto back = readProjectFile(path);
    ASSERT_TRUE(back) << back.error().toString().toStdString();
    const Project& p = back.value();
    Project expected = sample();
    for (LocalMap& m : expected.maps)
        m.sourcePath = dir.filePath(m.sourcePath); // read back absolute
    EXPECT_EQ(p.name, expected.name);
    EXPECT_EQ(p.floors, expected.floors);
    EXPECT_EQ(p.maps, expected.maps);
    EXPECT_EQ(p.pois, expected.pois);
    EXPECT_EQ(p.switchingNodes, expected.switchingNodes);
    EXPECT_EQ(p.connectors, expected.connectors);
}

TEST(ProjectFile, IsVersionedJson) {
    const QJsonObject root = sampleJson();
    EXPECT_EQ(root.value(QStringLiteral("format")).toString(), QStringLiteral("waymark-project"));
    EXPECT_EQ(root.value(QStringLiteral("version")).toInt(), kProjectFormatVersion);
    EXPECT_EQ(root.value(QStringLiteral("maps"))
                  .toArray()
                  .at(0)
                  .toObject()
                  .value(QStringLiteral("file"))
                  .toString(),
              QStringLiteral("maps/a.yaml"));
}

TEST(ProjectFile, NewerVersionsAreRefusedClearly) {
    QJsonObject root = sampleJson();
    root.insert(QStringLiteral("version"), kProjectFormatVersion + 1);
    const std::string e = errorFor(root);
    EXPECT_NE(e.find("newer Waymark"), std::string::npos) << e;
    EXPECT_NE(e.find("nothing was changed"), std::string::npos) << e;
}

TEST(ProjectFile, WrongFormatOrVersion) {
    QJsonObject root = sampleJson();
    root.insert(QStringLiteral("format"), QStringLiteral("tiled-map"));
    EXPECT_NE(errorFor(root).find("not a Waymark project"), std::string::npos);
    root = sampleJson();
    root.insert(QStringLiteral("version"), QStringLiteral("1"));
    EXPECT_NE(errorFor(root).find("field version"), std::string::npos);
    root.insert(QStringLiteral("version"), 0);
    EXPECT_NE(errorFor(root).find("field version"), std::string::npos);
}

TEST(ProjectFile, NotJsonNamesTheLine) {
    auto r = projectFromJson("{\n\"format\": \"waymark-project\",\n\"version\": 1,,\n}",
                             QStringLiteral("x.waymark"));
    ASSERT_FALSE(r);
    EXPECT_EQ(r.error().location, QStringLiteral("line 3"));
    EXPECT_FALSE(projectFromJson("[1, 2]", QStringLiteral("x")));
}

TEST(ProjectFile, WrongTypesNameTheField) {
    EXPECT_NE(errorFor(edited("pois", 0, "pose", QJsonArray{1, 2})).find("field pois[0].pose"),
              std::string::npos);
    EXPECT_NE(errorFor(edited("pois", 0, "name", 5)).find("field pois[0].name: expected a string"),
              std::string::npos);
    EXPECT_NE(errorFor(edited("pois", 0, "name", QJsonValue::Undefined)).find("pois[0].name: missing"),
              std::string::npos);
    EXPECT_NE(errorFor(edited("pois", 0, "category", QStringLiteral("spa"))).find("unknown category"),
              std::string::npos);
    EXPECT_NE(errorFor(edited("floors", 1, "order", 1.5)).find("floors[1].order: expected a whole number"),
              std::string::npos);
    EXPECT_NE(errorFor(edited("maps", 0, "placement", QStringLiteral("here"))).find("maps[0].placement"),
              std::string::npos);
    EXPECT_NE(errorFor(edited("switching_nodes", 0, "tag", -1)).find("must not be negative"),
              std::string::npos);
    EXPECT_NE(
        errorFor(edited("connectors", 0, "kind", QStringLiteral("slide"))).find("unknown connector kind"),
        std::string::npos);
    EXPECT_NE(errorFor(edited("connectors", 0, "nodes", QJsonArray{1})).find("nodes[0]"), std::string::npos);
    QJsonObject root = sampleJson();
    root.insert(QStringLiteral("pois"), QJsonObject());
    EXPECT_NE(errorFor(root).find("field pois: expected a list"), std::string::npos);
    root.insert(QStringLiteral("pois"), QJsonArray{3});
    EXPECT_NE(errorFor(root).find("pois[0]: expected an object"), std::string::npos);
}

TEST(ProjectFile, PlacedTwiceOnOneMap) {
    QJsonObject root = sampleJson();
    QJsonArray nodes = root.value(QStringLiteral("switching_nodes")).toArray();
    QJsonObject node = nodes.at(0).toObject();
    QJsonArray placements = node.value(QStringLiteral("placements")).toArray();
    placements.append(placements.at(0));
    node.insert(QStringLiteral("placements"), placements);
    nodes.replace(0, node);
    root.insert(QStringLiteral("switching_nodes"), nodes);
    EXPECT_NE(errorFor(root).find("at most once"), std::string::npos);
}

TEST(ProjectFile, DanglingAndDuplicateIdsAreListed) {
    QJsonObject root = edited("pois", 0, "map", QStringLiteral("zz"));
    QJsonArray floors = root.value(QStringLiteral("floors")).toArray();
    floors.append(floors.at(0));
    root.insert(QStringLiteral("floors"), floors);
    auto r = projectFromJson(QJsonDocument(root).toJson(), QStringLiteral("x.waymark"));
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.error().message.contains(QStringLiteral("inconsistent")));
    ASSERT_EQ(r.error().details.size(), 2);
    EXPECT_TRUE(r.error().details.join(QLatin1Char('\n')).contains(QStringLiteral("map “zz”")));
    EXPECT_TRUE(r.error().details.join(QLatin1Char('\n')).contains(QStringLiteral("already used")));
}

TEST(ProjectFile, UnknownFieldsAreTolerated) {
    QJsonObject root = edited("pois", 0, "colour", QStringLiteral("teal"));
    root.insert(QStringLiteral("comment"), QStringLiteral("added by a script"));
    EXPECT_EQ(errorFor(root), "");
}

TEST(ProjectFile, MissingFileIsAnIoError) {
    auto r = readProjectFile(QStringLiteral("/nonexistent/dir/p.waymark"));
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.error().ioFailure);
}

TEST(ProjectFile, SaveIsAtomic) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("p.waymark"));
    writeFile(path, "previous content");
    // A save that cannot complete leaves nothing behind and the old file untouched.
    EXPECT_TRUE(writeProjectFile(dir.filePath(QStringLiteral("missing/p.waymark")), sample()));
    EXPECT_EQ(test::readFile(path), QByteArray("previous content"));
    ASSERT_FALSE(writeProjectFile(path, sample()));
    EXPECT_TRUE(readProjectFile(path));
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files), QStringList{QStringLiteral("p.waymark")});
}

TEST(ProjectFile, LoadsMapsRelativeToTheProjectAndReportsFailures) {
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("p.waymark"));
    const OccupancyGrid grid(20, 10, 0.1, {0, 0, 0}, OccupancyGrid::Free);
    QDir(dir.path()).mkpath(QStringLiteral("maps"));
    ASSERT_FALSE(saveRosMap(dir.filePath(QStringLiteral("maps/a.yaml")), grid, MapMode::Trinary,
                            QStringLiteral("a.pgm")));
    Project p = sample();
    const auto errors = loadProjectMaps(p, path);
    ASSERT_TRUE(p.maps[0].grid);
    EXPECT_EQ(*p.maps[0].grid, grid);
    EXPECT_FALSE(p.maps[1].grid);
    ASSERT_EQ(errors.size(), 1u);
    EXPECT_TRUE(errors[0].message.contains(QStringLiteral("map “b”")));
}

TEST(ProjectFile, MapPathsAreStoredRelative) {
    EXPECT_EQ(relativeMapPath(QStringLiteral("/site/h/p.waymark"), QStringLiteral("/site/h/maps/a.yaml")),
              QStringLiteral("maps/a.yaml"));
    EXPECT_EQ(relativeMapPath(QStringLiteral("/site/h/p.waymark"), QStringLiteral("/site/shared/a.yaml")),
              QStringLiteral("../shared/a.yaml"));
    EXPECT_EQ(resolveMapPath(QStringLiteral("/site/h/p.waymark"), QStringLiteral("maps/a.yaml")),
              QStringLiteral("/site/h/maps/a.yaml"));
}

TEST(ProjectFile, AVersionOneProjectIsMigratedAndSavedAsTheCurrentVersion) {
    const QString v1 = test::dataPath(QStringLiteral("projects/version1.waymark"));
    auto project = readProjectFile(v1);
    ASSERT_TRUE(project) << project.error().toString().toStdString();
    EXPECT_EQ(project.value().pois.size(), 1u);
    EXPECT_EQ(project.value().switchingNodes.front().tagId, 7);
    EXPECT_TRUE(project.value().schedules.empty());
    EXPECT_TRUE(project.value().doorplateTemplates.empty());
    EXPECT_FALSE(project.value().pressureReference);
    ASSERT_TRUE(loadProjectMaps(project.value(), v1).empty());

    QTemporaryDir dir;
    const QString saved = dir.filePath(QStringLiteral("p.waymark"));
    ASSERT_FALSE(writeProjectFile(saved, project.value()));
    EXPECT_EQ(
        QJsonDocument::fromJson(test::readFile(saved)).object().value(QStringLiteral("version")).toInt(),
        kProjectFormatVersion);
    auto again = readProjectFile(saved);
    ASSERT_TRUE(again);
    EXPECT_EQ(again.value().pois, project.value().pois);
    EXPECT_EQ(again.value().maps.front().sourcePath, project.value().maps.front().sourcePath); // same file
    EXPECT_EQ(projectMigrations().size(), std::size_t(kProjectFormatVersion - 1));
}

// Issue 14: files saved before floor orders were kept contiguous (0, 1, 4, 5 after removals) read as
// 0..n-1 in the same order, quietly, and are saved so.
TEST(ProjectFile, FloorOrderGapsOfOlderFilesCloseUpWithoutAWarning) {
    QJsonObject root = sampleJson();
    QJsonArray floors;
    for (const auto& [id, order] :
         {std::pair("top", 5), std::pair("low", 0), std::pair("mid", 4), std::pair("ground", 1)})
        floors.append(QJsonObject{{QStringLiteral("id"), QString::fromLatin1(id)},
                                  {QStringLiteral("name"), QString::fromLatin1(id)},
                                  {QStringLiteral("order"), order}});
    root.insert(QStringLiteral("floors"), floors);
    QJsonArray maps = root.value(QStringLiteral("maps")).toArray();
    QJsonObject a = maps.at(0).toObject();
    a.insert(QStringLiteral("floor"), QStringLiteral("mid"));
    maps.replace(0, a);
    root.insert(QStringLiteral("maps"), maps);

    static QStringList messages;
    messages.clear();
    const QtMessageHandler previous =
        qInstallMessageHandler([](QtMsgType, const QMessageLogContext&, const QString& m) { messages << m; });
    auto project = projectFromJson(QJsonDocument(root).toJson(), QStringLiteral("old.waymark"));
    qInstallMessageHandler(previous);
    ASSERT_TRUE(project) << project.error().toString().toStdString();
    EXPECT_TRUE(messages.isEmpty()) << messages.join(QLatin1Char('\n')).toStdString();
    std::map<QString, int> orders;
    for (const Floor& f : project.value().floors)
        orders[f.id] = f.order;
    EXPECT_EQ(orders, (std::map<QString, int>{{QStringLiteral("low"), 0},
                                              {QStringLiteral("ground"), 1},
                                              {QStringLiteral("mid"), 2},
                                              {QStringLiteral("top"), 3}}));
    EXPECT_EQ(project.value().maps.front().floorId, QStringLiteral("mid"));

    const QJsonArray saved = QJsonDocument::fromJson(projectToJson(project.value()))
                                 .object()
                                 .value(QStringLiteral("floors"))
                                 .toArray();
    QList<int> savedOrders;
    for (const QJsonValue& f : saved)
        savedOrders << f.toObject().value(QStringLiteral("order")).toInt();
    EXPECT_EQ(savedOrders, (QList<int>{3, 0, 2, 1})); // the file's order of floors, renumbered
}
