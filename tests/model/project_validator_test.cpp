#include "model/project_validator.h"

#include <gtest/gtest.h>

using namespace waymark;

namespace {

Project validProject() {
    Project p;
    p.floors = {Floor{QStringLiteral("g"), QStringLiteral("Ground"), 0, 0, std::nullopt},
                Floor{QStringLiteral("u"), QStringLiteral("Upper"), 1, 3.5, std::nullopt}};
    auto grid = std::make_shared<OccupancyGrid>(50, 50, 0.1, Pose2D{}, OccupancyGrid::Free);
    grid->set(40, 40, OccupancyGrid::Occupied);
    p.maps = {LocalMap{QStringLiteral("a"),
                       QStringLiteral("A"),
                       QStringLiteral("g"),
                       QStringLiteral("a.yaml"),
                       grid,
                       {}},
              LocalMap{QStringLiteral("b"),
                       QStringLiteral("B"),
                       QStringLiteral("g"),
                       QStringLiteral("b.yaml"),
                       grid,
                       {}},
              LocalMap{QStringLiteral("c"),
                       QStringLiteral("C"),
                       QStringLiteral("u"),
                       QStringLiteral("c.yaml"),
                       grid,
                       {}}};
    Poi poi;
    poi.id = QStringLiteral("p1");
    poi.name = QStringLiteral("Lab");
    poi.mapId = QStringLiteral("a");
    poi.pose = {1, 1, 0};
    p.pois = {poi};
    SwitchingNode door{QStringLiteral("s1"), {}, 1, {}};
    door.placements.insert(QStringLiteral("a"), {4, 2, 0});
    door.placements.insert(QStringLiteral("b"), {0.5, 2, 0});
    SwitchingNode liftDown{QStringLiteral("s2"), {}, 2, {}};
    liftDown.placements.insert(QStringLiteral("b"), {2, 2, 0});
    SwitchingNode liftUp{QStringLiteral("s3"), {}, 3, {}};
    liftUp.placements.insert(QStringLiteral("c"), {2, 2, 0});
    p.switchingNodes = {door, liftDown, liftUp};
    p.connectors = {Connector{QStringLiteral("lift"),
                              QStringLiteral("Lift"),
                              ConnectorKind::Elevator,
                              {QStringLiteral("s2"), QStringLiteral("s3")},
                              30}};
    return p;
}

bool mentions(const std::vector<Problem>& problems, const QString& id, const char* text,
              Problem::Severity severity = Problem::Severity::Error) {
    return std::any_of(problems.begin(), problems.end(), [&](const Problem& p) {
        return p.id == id && p.severity == severity && p.message.contains(QString::fromUtf8(text));
    });
}

} // namespace

TEST(ProjectValidator, AValidProjectHasNoProblems) {
    const auto problems = validateProject(validProject());
    for (const Problem& p : problems)
        ADD_FAILURE() << p.toString(validProject()).toStdString();
}

TEST(ProjectValidator, DuplicateIdsAcrossKinds) {
    Project p = validProject();
    p.pois[0].id = QStringLiteral("s1");
    const auto problems = checkIntegrity(p);
    EXPECT_TRUE(mentions(problems, QStringLiteral("s1"), "already used by a POI"));
}

TEST(ProjectValidator, MalformedIds) {
    Project p = validProject();
    p.maps[0].id = QStringLiteral("../etc");
    p.pois[0].mapId = QStringLiteral("../etc");
    EXPECT_TRUE(mentions(checkIntegrity(p), QStringLiteral("../etc"), "may only use"));
    p.maps[0].id.clear();
    EXPECT_TRUE(mentions(checkIntegrity(p), QString(), "empty id"));
}

TEST(ProjectValidator, DanglingReferences) {
    Project p = validProject();
    p.maps[0].floorId = QStringLiteral("attic");
    p.pois[0].mapId = QStringLiteral("nowhere");
    p.switchingNodes[0].placements.insert(QStringLiteral("ghost"), {});
    p.connectors[0].nodeIds << QStringLiteral("s9");
    const auto problems = checkIntegrity(p);
    EXPECT_TRUE(mentions(problems, QStringLiteral("a"), "floor “attic”"));
    EXPECT_TRUE(mentions(problems, QStringLiteral("p1"), "map “nowhere”"));
    EXPECT_TRUE(mentions(problems, QStringLiteral("s1"), "map “ghost”"));
    EXPECT_TRUE(mentions(problems, QStringLiteral("lift"), "“s9”"));
}

TEST(ProjectValidator, PoiNamesMustBeUniqueAndPresent) {
    Project p = validProject();
    Poi twin = p.pois[0];
    twin.id = QStringLiteral("p2");
    Poi nameless = p.pois[0];
    nameless.id = QStringLiteral("p3");
    nameless.name = QStringLiteral("  ");
    p.pois.push_back(twin);
    p.pois.push_back(nameless);
    const auto problems = validateProject(p);
    EXPECT_TRUE(mentions(problems, QStringLiteral("p2"), "same name"));
    EXPECT_TRUE(mentions(problems, QStringLiteral("p3"), "no name"));
}

TEST(ProjectValidator, AnnotationsMustLieInsideTheirMap) {
    Project p = validProject();
    p.pois[0].pose = {5.5, 1, 0};                                          // the map is 5 m wide
    p.switchingNodes[0].placements[QStringLiteral("a")] = {4.05, 4.05, 0}; // on the occupied cell
    const auto problems = validateProject(p);
    EXPECT_TRUE(mentions(problems, QStringLiteral("p1"), "outside map “a”"));
    EXPECT_TRUE(mentions(problems, QStringLiteral("s1"), "occupied or unknown", Problem::Severity::Warning));
}

TEST(ProjectValidator, UnloadedMapsSkipTheInMapChecks) {
    Project p = validProject();
    p.maps[0].grid.reset();
    p.pois[0].pose = {500, 500, 0};
    EXPECT_FALSE(hasErrors(validateProject(p)));
}

TEST(ProjectValidator, SwitchingNodes) {
    Project p = validProject();
    p.switchingNodes[1].tagId = 1;
    p.switchingNodes.push_back(SwitchingNode{QStringLiteral("s4"), {}, 4, {}});
    p.switchingNodes.push_back(SwitchingNode{QStringLiteral("s5"), {}, 5, {}});
    p.switchingNodes.back().placements.insert(QStringLiteral("a"), {1, 1, 0});
    const auto problems = validateProject(p);
    EXPECT_TRUE(mentions(problems, QStringLiteral("s2"), "tag id 1"));
    EXPECT_TRUE(mentions(problems, QStringLiteral("s4"), "not placed on any map"));
    EXPECT_TRUE(mentions(problems, QStringLiteral("s5"), "links nothing", Problem::Severity::Warning));
}

TEST(ProjectValidator, Connectors) {
    Project p = validProject();
    p.connectors[0].nodeIds = {QStringLiteral("s2")};
    EXPECT_TRUE(mentions(validateProject(p), QStringLiteral("lift"), "at least two"));
    p.connectors[0].nodeIds = {QStringLiteral("s1"), QStringLiteral("s2")};
    EXPECT_TRUE(
        mentions(validateProject(p), QStringLiteral("lift"), "one floor only", Problem::Severity::Warning));
}

TEST(ProjectValidator, MapsWithoutFloorOrSharingAFile) {
    Project p = validProject();
    p.maps[1].floorId.clear();
    p.maps[1].sourcePath = QStringLiteral("a.yaml");
    const auto problems = validateProject(p);
    EXPECT_TRUE(
        mentions(problems, QStringLiteral("b"), "not assigned to a floor", Problem::Severity::Warning));
    EXPECT_TRUE(mentions(problems, QStringLiteral("b"), "same file", Problem::Severity::Warning));
}

TEST(ProjectValidator, ProblemTextNamesTheObject) {
    const Project p = validProject();
    const Problem problem{Problem::Severity::Error, ObjectKind::Poi, QStringLiteral("p1"),
                          QStringLiteral("is broken")};
    EXPECT_EQ(problem.toString(p), QStringLiteral("error: POI “Lab” (p1) is broken"));
}
