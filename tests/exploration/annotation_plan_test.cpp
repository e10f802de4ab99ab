// What a run's findings do to a project: which POIs move, which are created, which markers place which
// switching node; POIs on free space in front of their plates; all of it one undo step.
#include "io/run_scanner.h"
#include "model/annotation_plan.h"
#include "model/document.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

using namespace waymark;

namespace {

constexpr double kPi = std::numbers::pi;

/// A 10 × 8 m room at 5 cm: free inside, a wall along x = 9.9 m (the plates hang there, facing -x), and
/// a cupboard 0.4 to 0.9 m in front of the wall around y = 6.
Project roomProject() {
    Project project;
    auto grid = std::make_shared<OccupancyGrid>(200, 160, 0.05, Pose2D{0, 0, 0}, OccupancyGrid::Free);
    auto g = std::const_pointer_cast<OccupancyGrid>(grid);
    for (int row = 0; row < 160; ++row)
        for (int col = 198; col < 200; ++col)
            g->set(col, row, OccupancyGrid::Occupied);
    for (int row = 110; row < 130; ++row)
        for (int col = 180; col < 190; ++col)
            g->set(col, row, OccupancyGrid::Occupied);
    LocalMap map;
    map.id = QStringLiteral("room");
    map.name = QStringLiteral("Room");
    map.sourcePath = QStringLiteral("room.yaml");
    map.grid = grid;
    project.maps.push_back(map);
    LocalMap other = map;
    other.id = QStringLiteral("other");
    other.name = QStringLiteral("Other");
    project.maps.push_back(other);
    Poi known;
    known.id = QStringLiteral("poi-1");
    known.name = QStringLiteral("Pharmacy");
    known.mapId = QStringLiteral("room");
    known.pose = Pose2D{1, 1, 0};
    project.pois.push_back(known);
    Poi elsewhere;
    elsewhere.id = QStringLiteral("poi-2");
    elsewhere.name = QStringLiteral("Lab");
    elsewhere.mapId = QStringLiteral("other");
    project.pois.push_back(elsewhere);
    SwitchingNode node;
    node.id = QStringLiteral("sn-1");
    node.name = QStringLiteral("Door");
    node.tagId = 4;
    node.placements.insert(QStringLiteral("other"), Pose2D{0, 0, 0});
    project.switchingNodes.push_back(node);
    return project;
}

CodeFinding plateAt(double x, double y, const QString& poiId, const QString& name) {
    CodeFinding f;
    f.kind = CodeFinding::Kind::Doorplate;
    f.poiId = poiId;
    f.name = name;
    f.fused.mounting = CodeMounting::Wall;
    f.fused.position = Eigen::Vector3d(x, y, 1.45);
    f.fused.yaw = kPi; // the face looks into the room, along -x
    f.fused.used = 5;
    return f;
}

CodeFinding markerAt(double x, double y, double yaw, int tag) {
    CodeFinding f;
    f.kind = CodeFinding::Kind::Marker;
    f.tagId = tag;
    f.fused.mounting = CodeMounting::Ceiling;
    f.fused.position = Eigen::Vector3d(x, y, 2.6);
    f.fused.yaw = yaw;
    return f;
}

} // namespace

TEST(AnnotationPlan, MovesKnownPoisCreatesUnknownOnesAndPlacesMarkers) {
    const Project project = roomProject();
    const std::vector<CodeFinding> findings{
        plateAt(9.89, 2.0, QStringLiteral("poi-1"), QStringLiteral("Pharmacy")),      // known by id
        plateAt(9.89, 4.0, QStringLiteral("poi-9"), QStringLiteral("Sterile Store")), // unknown: keeps its id
        plateAt(9.89, 3.0, QString(), QStringLiteral("Lab")),               // a name used on another map
        plateAt(9.89, 5.0, QStringLiteral("poi-2"), QStringLiteral("Lab")), // its POI is on another map
        markerAt(3, 4, 0.5, 4),                                             // node sn-1, new on this map
        markerAt(6, 4, -1.0, 12),                                           // no node has tag 12
    };
    const auto plans = planAnnotation(project, QStringLiteral("room"), findings);
    ASSERT_EQ(plans.size(), findings.size());

    EXPECT_EQ(plans[0].action, AnnotationAction::Moved);
    EXPECT_EQ(plans[0].objectId, QStringLiteral("poi-1"));
    // 0.6 m in front of the plate, facing it (closed form: the plate looks along -x).
    EXPECT_NEAR(plans[0].pose.x, 9.29, 1e-9);
    EXPECT_NEAR(plans[0].pose.y, 2.0, 1e-9);
    EXPECT_NEAR(std::abs(normalizeAngle(plans[0].pose.theta)), 0.0, 1e-9);

    EXPECT_EQ(plans[1].action, AnnotationAction::Created);
    EXPECT_EQ(plans[1].objectId, QStringLiteral("poi-9"));
    EXPECT_EQ(plans[1].name, QStringLiteral("Sterile Store"));

    EXPECT_EQ(plans[2].action, AnnotationAction::Skipped);
    EXPECT_TRUE(plans[2].note.contains(QLatin1String("names must be unique")));
    EXPECT_EQ(plans[3].action, AnnotationAction::Skipped);
    EXPECT_TRUE(plans[3].note.contains(QLatin1String("is on map other")));

    EXPECT_EQ(plans[4].action, AnnotationAction::Created);
    EXPECT_EQ(plans[4].objectKind, ObjectKind::SwitchingNode);
    EXPECT_EQ(plans[4].objectId, QStringLiteral("sn-1"));
    EXPECT_EQ(plans[4].pose, (Pose2D{3, 4, 0.5}));
    EXPECT_EQ(plans[5].action, AnnotationAction::Created);
    EXPECT_EQ(plans[5].objectId, QStringLiteral("sn-2"));
    EXPECT_EQ(plans[5].name, QStringLiteral("Tag 12"));
}

TEST(AnnotationPlan, PutsThePoiOnFreeSpaceInFrontOfItsPlate) {
    const Project project = roomProject();
    // In front of the plate at y = 6 stands the cupboard (x 9.0 to 9.5): the POI goes further out.
    const auto plans =
        planAnnotation(project, QStringLiteral("room"),
                       {plateAt(9.89, 6.2, QStringLiteral("poi-1"), QStringLiteral("Pharmacy"))});
    ASSERT_EQ(plans.size(), 1u);
    EXPECT_LT(plans[0].pose.x, 9.0 - 0.2 + 1e-9); // clear of the cupboard by the clearance
    EXPECT_GT(plans[0].pose.x, 8.5);
    EXPECT_NEAR(plans[0].pose.y, 6.2, 1e-9);
    EXPECT_TRUE(plans[0].note.contains(QLatin1String("further out")));
}

TEST(AnnotationPlan, UnchangedWhenThePoiIsAlreadyThere) {
    Project project = roomProject();
    project.pois[0].pose = Pose2D{9.29, 2.0, 0.0};
    const auto plans =
        planAnnotation(project, QStringLiteral("room"),
                       {plateAt(9.894, 2.003, QStringLiteral("poi-1"), QStringLiteral("Pharmacy"))});
    EXPECT_EQ(plans[0].action, AnnotationAction::Unchanged);
}

TEST(AnnotationPlan, AppliesEverythingAsOneUndoStep) {
    Document document(roomProject(), QStringLiteral("room.waymark"));
    const Project before = document.project();
    auto plans = planAnnotation(document.project(), QStringLiteral("room"),
                                {plateAt(9.89, 2.0, QStringLiteral("poi-1"), QStringLiteral("Pharmacy")),
                                 plateAt(9.89, 4.0, QStringLiteral("poi-9"), QStringLiteral("Sterile Store")),
                                 markerAt(3, 4, 0.5, 4), markerAt(6, 4, -1.0, 12)});
    plans[1].accepted = false; // the user left this one out
    const int changed = applyAnnotation(document, QStringLiteral("room"), plans);
    EXPECT_EQ(changed, 3);
    EXPECT_EQ(document.undoStack()->count(), 1);
    const Project& after = document.project();
    EXPECT_NEAR(after.find<Poi>(QStringLiteral("poi-1"))->pose.x, 9.29, 1e-9);
    ASSERT_TRUE(after.find<Poi>(QStringLiteral("poi-1"))->plate);
    EXPECT_EQ(after.find<Poi>(QStringLiteral("poi-1"))->plate->z, 1.45);
    EXPECT_FALSE(after.find<Poi>(QStringLiteral("poi-9")));
    EXPECT_EQ(after.find<SwitchingNode>(QStringLiteral("sn-1"))->placements.value(QStringLiteral("room")),
              (Pose2D{3, 4, 0.5}));
    ASSERT_TRUE(after.find<SwitchingNode>(QStringLiteral("sn-2")));
    EXPECT_EQ(after.find<SwitchingNode>(QStringLiteral("sn-2"))->tagId, 12);

    document.undoStack()->undo();
    EXPECT_EQ(document.project().pois, before.pois);
    EXPECT_EQ(document.project().switchingNodes, before.switchingNodes);
    document.undoStack()->redo();
    EXPECT_NEAR(document.project().find<Poi>(QStringLiteral("poi-1"))->pose.x, 9.29, 1e-9);
}

TEST(DoorplateIdentity, ReadsWaymarkPlatesAndForeignVCards) {
    const auto waymark =
        doorplateIdentity("BEGIN:VCARD\r\nVERSION:3.0\r\nFN:Pharmacy\r\nORG:Hospital;Pharmacy Dept\r\n"
                          "ADR;TYPE=WORK:;60.0.3;;;;;\r\nX-WAYMARK-POI:poi-4\r\nX-WAYMARK-MAP:icu\r\n"
                          "X-WAYMARK-WIDTH-MM:37.5\r\nEND:VCARD\r\n");
    ASSERT_TRUE(waymark);
    EXPECT_EQ(waymark->poiId, QStringLiteral("poi-4"));
    EXPECT_EQ(waymark->department, QStringLiteral("Pharmacy Dept"));
    EXPECT_EQ(waymark->room, QStringLiteral("60.0.3"));
    EXPECT_EQ(waymark->widthMm, 37.5);
    // Someone else's contact card: a name, no Waymark fields, no width.
    const auto foreign =
        doorplateIdentity("BEGIN:VCARD\nVERSION:3.0\nFN:Dr. Jensen\nTEL:+45 1234\nEND:VCARD\n");
    ASSERT_TRUE(foreign);
    EXPECT_EQ(foreign->name, QStringLiteral("Dr. Jensen"));
    EXPECT_TRUE(foreign->poiId.isEmpty());
    EXPECT_EQ(foreign->widthMm, 0.0);
    EXPECT_FALSE(doorplateIdentity("https://example.org/"));
    EXPECT_FALSE(doorplateIdentity("BEGIN:VCARD\nVERSION:3.0\nTEL:1\nEND:VCARD\n"));
}
