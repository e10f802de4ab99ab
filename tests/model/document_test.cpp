#include "model/document.h"

#include <QSignalSpy>

#include <gtest/gtest.h>

using namespace waymark;

namespace {

Project sampleProject() {
    Project p;
    p.name = QStringLiteral("Sample");
    p.floors = {Floor{QStringLiteral("f0"), QStringLiteral("Ground"), 0, 0.0, 1013.0},
                Floor{QStringLiteral("f1"), QStringLiteral("First"), 1, 3.5, std::nullopt}};
    auto grid = std::make_shared<const OccupancyGrid>(100, 100, 0.1, Pose2D{}, OccupancyGrid::Free);
    p.maps = {LocalMap{QStringLiteral("m1"),
                       QStringLiteral("West"),
                       QStringLiteral("f0"),
                       QStringLiteral("m1.yaml"),
                       grid,
                       {}},
              LocalMap{QStringLiteral("m2"),
                       QStringLiteral("East"),
                       QStringLiteral("f0"),
                       QStringLiteral("m2.yaml"),
                       grid,
                       {}},
              LocalMap{QStringLiteral("m3"),
                       QStringLiteral("Upstairs"),
                       QStringLiteral("f1"),
                       QStringLiteral("m3.yaml"),
                       grid,
                       {}}};
    Poi lab;
    lab.id = QStringLiteral("p1");
    lab.name = QStringLiteral("Lab");
    lab.mapId = QStringLiteral("m1");
    lab.pose = {1, 2, 0.5};
    Poi ward = lab;
    ward.id = QStringLiteral("p2");
    ward.name = QStringLiteral("Ward");
    ward.mapId = QStringLiteral("m2");
    p.pois = {lab, ward};
    SwitchingNode door{QStringLiteral("s1"), QStringLiteral("Door"), 5, {}};
    door.placements.insert(QStringLiteral("m1"), {9, 5, 0});
    door.placements.insert(QStringLiteral("m2"), {0.5, 5, 0.1});
    SwitchingNode lift{QStringLiteral("s2"), QStringLiteral("Lift down"), 6, {}};
    lift.placements.insert(QStringLiteral("m2"), {5, 9, 0});
    SwitchingNode liftUp{QStringLiteral("s3"), QStringLiteral("Lift up"), 7, {}};
    liftUp.placements.insert(QStringLiteral("m3"), {5, 9, 0});
    p.switchingNodes = {door, lift, liftUp};
    p.connectors = {Connector{QStringLiteral("c1"),
                              QStringLiteral("Lift"),
                              ConnectorKind::Elevator,
                              {QStringLiteral("s2"), QStringLiteral("s3")},
                              30.0}};
    return p;
}

void expectSameProject(const Project& a, const Project& b) {
    EXPECT_EQ(a.floors, b.floors);
    EXPECT_EQ(a.maps, b.maps);
    EXPECT_EQ(a.pois, b.pois);
    EXPECT_EQ(a.switchingNodes, b.switchingNodes);
    EXPECT_EQ(a.connectors, b.connectors);
}

class DocumentTest : public ::testing::Test {
protected:
    Document doc{sampleProject(), QStringLiteral("/tmp/sample.waymark")};
    const Project before = sampleProject();

    /// Undo everything, compare with the start; redo everything, compare with `after`.
    void expectUndoRedo(const Project& after) {
        const int steps = doc.undoStack()->index();
        for (int i = 0; i < steps; ++i)
            doc.undoStack()->undo();
        expectSameProject(doc.project(), before);
        for (int i = 0; i < steps; ++i)
            doc.undoStack()->redo();
        expectSameProject(doc.project(), after);
    }
    Project snapshot() const { return doc.project(); }
};

} // namespace

TEST_F(DocumentTest, AddPoiUndoRedo) {
    Poi poi;
    poi.id = doc.newId(ObjectKind::Poi);
    poi.name = QStringLiteral("Pharmacy");
    poi.mapId = QStringLiteral("m3");
    EXPECT_EQ(poi.id, QStringLiteral("poi-1"));
    QSignalSpy spy(&doc, &Document::changed);
    doc.addPoi(poi);
    ASSERT_EQ(spy.count(), 1);
    const auto change = spy.at(0).at(0).value<Change>();
    EXPECT_EQ(change.type, Change::Type::Added);
    EXPECT_EQ(change.kind, ObjectKind::Poi);
    EXPECT_EQ(change.id, poi.id);
    ASSERT_TRUE(doc.project().find<Poi>(poi.id));
    EXPECT_TRUE(doc.isModified());
    expectUndoRedo(snapshot());
}

TEST_F(DocumentTest, AddEveryKindUndoRedo) {
    doc.addFloor(Floor{QStringLiteral("f2"), QStringLiteral("Second"), 2, 7.0, std::nullopt});
    doc.addMap(LocalMap{QStringLiteral("m4"),
                        QStringLiteral("North"),
                        QStringLiteral("f2"),
                        QStringLiteral("m4.yaml"),
                        nullptr,
                        {}});
    doc.addSwitchingNode(SwitchingNode{QStringLiteral("s4"), QString(), 9, {}});
    doc.addConnector(Connector{QStringLiteral("c2"),
                               QStringLiteral("Stairs"),
                               ConnectorKind::Stairs,
                               {QStringLiteral("s3"), QStringLiteral("s4")},
                               90});
    EXPECT_EQ(doc.project().floors.size(), 3u);
    EXPECT_EQ(doc.project().maps.size(), 4u);
    EXPECT_EQ(doc.project().switchingNodes.size(), 4u);
    EXPECT_EQ(doc.project().connectors.size(), 2u);
    expectUndoRedo(snapshot());
}

TEST_F(DocumentTest, RemovePoiRestoresItAtItsPlace) {
    ASSERT_TRUE(doc.remove(ObjectKind::Poi, QStringLiteral("p1")));
    EXPECT_FALSE(doc.project().find<Poi>(QStringLiteral("p1")));
    EXPECT_EQ(doc.project().pois.front().id, QStringLiteral("p2"));
    expectUndoRedo(snapshot());
    doc.undoStack()->undo();
    EXPECT_EQ(doc.project().pois.front().id, QStringLiteral("p1"));
}

TEST_F(DocumentTest, RemoveUnknownObjectPushesNothing) {
    EXPECT_FALSE(doc.remove(ObjectKind::Poi, QStringLiteral("nope")));
    EXPECT_EQ(doc.undoStack()->count(), 0);
}

TEST_F(DocumentTest, RemoveMapTakesItsPoisAndPlacements) {
    ASSERT_TRUE(doc.remove(ObjectKind::Map, QStringLiteral("m2")));
    EXPECT_FALSE(doc.project().find<LocalMap>(QStringLiteral("m2")));
    EXPECT_FALSE(doc.project().find<Poi>(QStringLiteral("p2")));
    EXPECT_FALSE(
        doc.project().find<SwitchingNode>(QStringLiteral("s1"))->placements.contains(QStringLiteral("m2")));
    EXPECT_TRUE(doc.project().find<SwitchingNode>(QStringLiteral("s2"))->placements.isEmpty());
    EXPECT_EQ(doc.undoStack()->count(), 1);
    expectUndoRedo(snapshot());
}

TEST_F(DocumentTest, RemoveSwitchingNodeLeavesItsConnectors) {
    ASSERT_TRUE(doc.remove(ObjectKind::SwitchingNode, QStringLiteral("s2")));
    EXPECT_EQ(doc.project().find<Connector>(QStringLiteral("c1"))->nodeIds,
              QStringList{QStringLiteral("s3")});
    expectUndoRedo(snapshot());
}

TEST_F(DocumentTest, RemoveFloorUnassignsItsMaps) {
    ASSERT_TRUE(doc.remove(ObjectKind::Floor, QStringLiteral("f0")));
    EXPECT_TRUE(doc.project().find<LocalMap>(QStringLiteral("m1"))->floorId.isEmpty());
    EXPECT_TRUE(doc.project().find<LocalMap>(QStringLiteral("m2"))->floorId.isEmpty());
    EXPECT_EQ(doc.project().find<LocalMap>(QStringLiteral("m3"))->floorId, QStringLiteral("f1"));
    expectUndoRedo(snapshot());
}

TEST_F(DocumentTest, RemoveAllIsOneUndoStep) {
    doc.removeAll({{ObjectKind::Map, QStringLiteral("m1")},
                   {ObjectKind::Poi, QStringLiteral("p1")},
                   {ObjectKind::Connector, QStringLiteral("c1")}});
    EXPECT_EQ(doc.undoStack()->count(), 1);
    EXPECT_TRUE(doc.project().connectors.empty());
    expectUndoRedo(snapshot());
}

TEST_F(DocumentTest, MoveAndRotatePoi) {
    ASSERT_TRUE(doc.setProperty(ObjectKind::Poi, QStringLiteral("p1"), Property::Pose,
                                QVariant::fromValue(Pose2D{4, 5, 0.5})));
    ASSERT_TRUE(doc.setProperty(ObjectKind::Poi, QStringLiteral("p1"), Property::Pose,
                                QVariant::fromValue(Pose2D{4, 5, 7.0})));
    const Poi* p = doc.project().find<Poi>(QStringLiteral("p1"));
    EXPECT_EQ(p->pose.x, 4);
    EXPECT_NEAR(p->pose.theta, normalizeAngle(7.0), 1e-12); // stored normalised
    EXPECT_EQ(doc.undoStack()->count(), 2);
    expectUndoRedo(snapshot());
}

TEST_F(DocumentTest, SettingTheCurrentValuePushesNothing) {
    EXPECT_TRUE(
        doc.setProperty(ObjectKind::Poi, QStringLiteral("p1"), Property::Name, QStringLiteral("Lab")));
    EXPECT_EQ(doc.undoStack()->count(), 0);
}

TEST_F(DocumentTest, InvalidValuesAreRefusedAndChangeNothing) {
    EXPECT_FALSE(doc.setProperty(ObjectKind::Poi, QStringLiteral("p1"), Property::Name, 42));
    EXPECT_FALSE(doc.setProperty(ObjectKind::Poi, QStringLiteral("p1"), Property::Category,
                                 QStringLiteral("spaceship")));
    EXPECT_FALSE(doc.setProperty(ObjectKind::SwitchingNode, QStringLiteral("s1"), Property::TagId, -3));
    EXPECT_FALSE(doc.setProperty(ObjectKind::Poi, QStringLiteral("p1"), Property::TagId, 3));
    EXPECT_FALSE(doc.setProperty(ObjectKind::Poi, QStringLiteral("zz"), Property::Name, QStringLiteral("x")));
    EXPECT_FALSE(doc.setProperty(ObjectKind::Poi, QStringLiteral("p1"), Property::Pose,
                                 QVariant::fromValue(Pose2D{std::nan(""), 0, 0})));
    EXPECT_EQ(doc.undoStack()->count(), 0);
    expectSameProject(doc.project(), before);
}

TEST_F(DocumentTest, PlacementAddMoveRemove) {
    QSignalSpy spy(&doc, &Document::changed);
    ASSERT_TRUE(doc.setPlacement(QStringLiteral("s2"), QStringLiteral("m1"), Pose2D{1, 1, 0}));
    ASSERT_TRUE(doc.setPlacement(QStringLiteral("s2"), QStringLiteral("m1"), Pose2D{2, 1, 1}));
    ASSERT_TRUE(doc.setPlacement(QStringLiteral("s1"), QStringLiteral("m2"), std::nullopt));
    EXPECT_FALSE(doc.setPlacement(QStringLiteral("s1"), QStringLiteral("nomap"), Pose2D{}));
    EXPECT_EQ(spy.count(), 3);
    const auto change = spy.at(0).at(0).value<Change>();
    EXPECT_EQ(change.type, Change::Type::PlacementChanged);
    EXPECT_EQ(change.mapId, QStringLiteral("m1"));
    EXPECT_EQ(doc.project().find<SwitchingNode>(QStringLiteral("s2"))->placements.value(QStringLiteral("m1")),
              (Pose2D{2, 1, 1}));
    expectUndoRedo(snapshot());
}

TEST_F(DocumentTest, AssignMapToFloor) {
    ASSERT_TRUE(
        doc.setProperty(ObjectKind::Map, QStringLiteral("m1"), Property::FloorId, QStringLiteral("f1")));
    EXPECT_EQ(doc.project().mapsOnFloor(QStringLiteral("f1")).size(), 2u);
    expectUndoRedo(snapshot());
}

TEST_F(DocumentTest, ModifiedFollowsTheCleanState) {
    QSignalSpy spy(&doc, &Document::modifiedChanged);
    EXPECT_FALSE(doc.isModified());
    doc.setProperty(ObjectKind::Poi, QStringLiteral("p1"), Property::Name, QStringLiteral("Lab 2"));
    EXPECT_TRUE(doc.isModified());
    doc.markSaved();
    EXPECT_FALSE(doc.isModified());
    doc.undoStack()->undo();
    EXPECT_TRUE(doc.isModified());
    EXPECT_EQ(spy.count(), 3);
}

TEST_F(DocumentTest, CommandTextsNameTheObject) {
    doc.setProperty(ObjectKind::Poi, QStringLiteral("p1"), Property::Name, QStringLiteral("Blood Lab"));
    EXPECT_EQ(doc.undoStack()->text(0), QStringLiteral("Rename POI “Lab” to “Blood Lab”"));
    doc.remove(ObjectKind::Poi, QStringLiteral("p2"));
    EXPECT_EQ(doc.undoStack()->text(1), QStringLiteral("Remove POI “Ward”"));
}
