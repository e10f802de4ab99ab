// The map editor driven like a user drives it: real widgets, simulated mouse and keys (QTest).
#include "gui_test_helpers.h"

#include "app/gui/maps_floors_dock.h"
#include "app/gui/pose_editor.h"
#include "app/gui/properties_dock.h"
#include "widgets/map_editor/annotation_item.h"
#include "widgets/map_editor/map_scene.h"
#include "widgets/map_editor/map_view.h"
#include "widgets/map_editor/tools/add_poi_tool.h"
#include "widgets/map_editor/tools/add_switching_node_tool.h"
#include "widgets/map_editor/tools/delete_tool.h"
#include "widgets/map_editor/tools/select_tool.h"
#include "widgets/map_editor/tools/tool_manager.h"
#include "widgets/map_editor/topology_overlay_item.h"

#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QTest>

#include <gtest/gtest.h>

using namespace waymark;
using namespace waymark::test;

namespace {

class EditingTest : public ::testing::Test {
protected:
    void SetUp() override {
        window = makeWindow(prompts);
        ASSERT_TRUE(window->openProject(demo.projectPath()));
        window->openMap(QStringLiteral("waiting"));
        QApplication::processEvents();
    }

    QWidget* viewport() const { return window->mapView()->viewport(); }
    const Project& project() const { return window->document()->project(); }
    const Poi& waitingRoom() const { return *project().poiByName(QStringLiteral("Waiting Room")); }
    QPoint pointOf(const Point2D& p) const { return viewPointOf(*window, p); }

    void drag(const QPoint& from, const QPoint& to, Qt::KeyboardModifiers modifiers = {}) {
        QTest::mousePress(viewport(), Qt::LeftButton, modifiers, from);
        for (int i = 1; i <= 5; ++i)
            QTest::mouseMove(viewport(), from + (to - from) * i / 5);
        QTest::mouseRelease(viewport(), Qt::LeftButton, modifiers, to);
    }

    DemoCopy demo;
    RecordedPrompts prompts;
    std::unique_ptr<MainWindow> window;
};

} // namespace

TEST_F(EditingTest, PlaceAPoiByClickAndDrag) {
    window->tools()->setActiveTool(window->tools()->tool<AddPoiTool>());
    const QPoint press = pointOf({2.0, 1.0});
    const QPoint release = press + QPoint(0, -60); // drag straight up on screen
    const std::size_t before = project().pois.size();
    drag(press, release);
    ASSERT_EQ(project().pois.size(), before + 1);
    const Poi& poi = project().pois.back();
    EXPECT_EQ(poi.name, QStringLiteral("New POI"));
    EXPECT_EQ(poi.mapId, QStringLiteral("waiting"));
    const Point2D expected = window->mapScene()->toMap(window->mapView()->mapToScene(press));
    EXPECT_NEAR(poi.pose.x, expected.x, 1e-9);
    EXPECT_NEAR(poi.pose.y, expected.y, 1e-9);
    // Up on screen is +90° in the grid's frame; the waiting room's origin has no yaw.
    EXPECT_NEAR(poi.pose.theta, std::numbers::pi / 2, 1e-6);
    EXPECT_TRUE(window->selection()->isSelected({ObjectKind::Poi, poi.id}));
    ASSERT_TRUE(window->mapScene()->item({ObjectKind::Poi, poi.id}));

    window->document()->undoStack()->undo();
    EXPECT_EQ(project().pois.size(), before);
    EXPECT_FALSE(window->mapScene()->item({ObjectKind::Poi, poi.id}));
}

TEST_F(EditingTest, MoveAndRotateThenUndoAndRedo) {
    window->tools()->setActiveTool(window->tools()->tool<SelectTool>());
    const Poi start = waitingRoom();
    const QPoint at = pointOf({start.pose.x, start.pose.y});
    drag(at, at + QPoint(40, 0));
    const Poi moved = waitingRoom();
    const double cells = 40.0 / window->mapView()->pixelsPerCell();
    EXPECT_NEAR(std::hypot(moved.pose.x - start.pose.x, moved.pose.y - start.pose.y), cells * 0.1, 0.02);
    EXPECT_EQ(moved.pose.theta, start.pose.theta);

    // The heading handle of the (now selected) POI: drag it to point right on screen, shift snaps.
    AnnotationItem* item = window->mapScene()->item({ObjectKind::Poi, start.id});
    ASSERT_TRUE(item && item->isHighlighted());
    const QPoint handle = window->mapView()->mapFromScene(item->pos()) + item->handleOffset().toPoint();
    const QPoint centre = window->mapView()->mapFromScene(item->pos());
    const QRect around(centre - QPoint(45, 45), QSize(90, 90));
    const QImage before = window->mapView()->viewport()->grab(around).toImage();
    drag(handle, centre + QPoint(80, -3), Qt::ShiftModifier);
    EXPECT_NEAR(waitingRoom().pose.theta, 0.0, 1e-9); // snapped to 0°
    // What is on screen turned too (the item's cached pixmap was refreshed).
    EXPECT_NE(window->mapView()->viewport()->grab(around).toImage(), before);
    EXPECT_EQ(window->document()->undoStack()->undoText(), QStringLiteral("Turn annotation"));
    EXPECT_EQ(waitingRoom().pose.x, moved.pose.x);

    QUndoStack* undo = window->document()->undoStack();
    ASSERT_EQ(undo->count(), 2);
    undo->undo();
    undo->undo();
    EXPECT_EQ(waitingRoom().pose, start.pose);
    EXPECT_EQ(item->pos(), window->mapScene()->toScene({start.pose.x, start.pose.y}));
    undo->redo();
    undo->redo();
    EXPECT_NEAR(waitingRoom().pose.theta, 0.0, 1e-9);
    EXPECT_EQ(waitingRoom().pose.x, moved.pose.x);
}

TEST_F(EditingTest, ArrowKeysNudgeTheSelection) {
    const Poi start = waitingRoom();
    window->jumpTo({ObjectKind::Poi, start.id});
    window->mapView()->setFocus();
    QTest::keyClick(window->mapView(), Qt::Key_Right);
    QTest::keyClick(window->mapView(), Qt::Key_Up, Qt::ShiftModifier);
    EXPECT_NEAR(waitingRoom().pose.x - start.pose.x, 0.1, 1e-9);
    EXPECT_NEAR(waitingRoom().pose.y - start.pose.y, 1.0, 1e-9);
}

TEST_F(EditingTest, RubberBandSelectsWhatItEncloses) {
    window->tools()->setActiveTool(window->tools()->tool<SelectTool>());
    // The whole map: every annotation on it.
    const QRectF map = window->mapView()->mapFromScene(QRectF(0, 0, 420, 401)).boundingRect();
    drag(map.topLeft().toPoint() + QPoint(-5, -5), map.bottomRight().toPoint() + QPoint(5, 5));
    EXPECT_EQ(window->selection()->selected().size(), window->mapScene()->annotationItems().size());
    EXPECT_GE(window->selection()->selected().size(), 4);
}

TEST_F(EditingTest, EditAPropertyInThePropertiesDockAndUndoIt) {
    const Poi poi = waitingRoom();
    window->jumpTo({ObjectKind::Poi, poi.id});
    auto* name = qobject_cast<QLineEdit*>(window->propertiesDock()->editor(Property::Name));
    ASSERT_TRUE(name);
    EXPECT_EQ(name->text(), QStringLiteral("Waiting Room"));
    name->setFocus();
    name->selectAll();
    QTest::keyClicks(name, QStringLiteral("Venteværelse"));
    QTest::keyClick(name, Qt::Key_Return);
    EXPECT_EQ(project().find<Poi>(poi.id)->name, QStringLiteral("Venteværelse"));
    EXPECT_EQ(window->mapScene()->item({ObjectKind::Poi, poi.id})->label(), QStringLiteral("Venteværelse"));

    window->document()->undoStack()->undo();
    EXPECT_EQ(project().find<Poi>(poi.id)->name, QStringLiteral("Waiting Room"));
    name = qobject_cast<QLineEdit*>(window->propertiesDock()->editor(Property::Name));
    EXPECT_EQ(name->text(), QStringLiteral("Waiting Room"));
}

TEST_F(EditingTest, EditAPlacementInThePropertiesDock) {
    window->jumpTo({ObjectKind::SwitchingNode, QStringLiteral("sn-4")}, QStringLiteral("waiting"));
    PoseEditor* editor = window->propertiesDock()->placementEditor(QStringLiteral("mammography"));
    ASSERT_TRUE(editor);
    auto* x = editor->findChild<QDoubleSpinBox*>(QStringLiteral("x"));
    x->setFocus();
    x->selectAll();
    QTest::keyClicks(x, QStringLiteral("1.5"));
    QTest::keyClick(x, Qt::Key_Return);
    EXPECT_DOUBLE_EQ(project()
                         .find<SwitchingNode>(QStringLiteral("sn-4"))
                         ->placements.value(QStringLiteral("mammography"))
                         .x,
                     1.5);
}

TEST_F(EditingTest, DeleteASwitchingNode) {
    const ObjectRef sn2{ObjectKind::SwitchingNode, QStringLiteral("sn-2")};
    window->tools()->setActiveTool(window->tools()->tool<SelectTool>());
    const Pose2D pose = project().find<SwitchingNode>(sn2.id)->placements.value(QStringLiteral("waiting"));
    const QPoint at = pointOf({pose.x, pose.y});
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, at);
    ASSERT_TRUE(window->selection()->isSelected(sn2));
    window->mapView()->setFocus();
    QTest::keyClick(window->mapView(), Qt::Key_Delete);
    // Placed on two maps: it keeps its placement on the other one.
    const SwitchingNode* node = project().find<SwitchingNode>(sn2.id);
    ASSERT_TRUE(node);
    EXPECT_FALSE(node->placements.contains(QStringLiteral("waiting")));
    EXPECT_TRUE(node->placements.contains(QStringLiteral("offices")));
    EXPECT_FALSE(window->mapScene()->item(sn2));

    // With the delete tool on its last placement, the node itself goes.
    window->openMap(QStringLiteral("offices"));
    window->tools()->setActiveTool(window->tools()->tool<DeleteTool>());
    const Pose2D other = node->placements.value(QStringLiteral("offices"));
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, pointOf({other.x, other.y}));
    EXPECT_FALSE(project().find<SwitchingNode>(sn2.id));
    window->document()->undoStack()->undo();
    window->document()->undoStack()->undo();
    EXPECT_EQ(project().find<SwitchingNode>(sn2.id)->placements.size(), 2);
}

TEST_F(EditingTest, PlaceAnExistingTagOnAnotherMap) {
    auto* tool = window->tools()->tool<AddSwitchingNodeTool>();
    QString offered;
    tool->setTagChooser([&](QWidget*, const Project&, const QString& mapId) {
        offered = mapId;
        return std::optional<TagChoice>(TagChoice{QStringLiteral("sn-3"), 0});
    });
    window->tools()->setActiveTool(tool);
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, pointOf({1.0, 1.0}));
    EXPECT_EQ(offered, QStringLiteral("waiting"));
    EXPECT_TRUE(project()
                    .find<SwitchingNode>(QStringLiteral("sn-3"))
                    ->placements.contains(QStringLiteral("waiting")));

    tool->setTagChooser([](QWidget*, const Project&, const QString&) {
        return std::optional<TagChoice>(TagChoice{{}, 77});
    });
    QTest::mouseClick(viewport(), Qt::LeftButton, {}, pointOf({2.0, 1.0}));
    const SwitchingNode& created = project().switchingNodes.back();
    EXPECT_EQ(created.tagId, 77);
    EXPECT_TRUE(created.placements.contains(QStringLiteral("waiting")));
}

TEST_F(EditingTest, AssignAMapToAFloorInTheTree) {
    MapsFloorsTree* tree = window->mapsFloorsDock()->tree();
    QTreeWidgetItem* mammo = tree->itemFor(ObjectKind::Map, QStringLiteral("mammography"));
    ASSERT_TRUE(mammo);
    tree->clearSelection();
    mammo->setSelected(true);
    tree->assignSelectedMaps(QStringLiteral("ground"));
    EXPECT_EQ(project().find<LocalMap>(QStringLiteral("mammography"))->floorId, QStringLiteral("ground"));
    EXPECT_EQ(tree->itemFor(ObjectKind::Map, QStringLiteral("mammography"))
                  ->parent()
                  ->data(0, MapsFloorsTree::IdRole),
              QStringLiteral("ground"));
    window->document()->undoStack()->undo();
    EXPECT_EQ(project().find<LocalMap>(QStringLiteral("mammography"))->floorId, QStringLiteral("first"));
}

TEST_F(EditingTest, TopologyOverlayAndWarnings) {
    window->setTopologyVisible(true);
    const std::size_t nodes = window->mapScene()->annotationItems().size();
    EXPECT_TRUE(window->mapScene()->topologyOverlay()->isVisible());
    EXPECT_EQ(window->mapScene()->topologyOverlay()->pathCount(), nodes * (nodes - 1) / 2);

    // Move a POI onto a wall: its item shows a warning.
    const Poi poi = waitingRoom();
    const OccupancyGrid& grid = *project().find<LocalMap>(QStringLiteral("waiting"))->grid;
    std::optional<Point2D> wall;
    for (int row = 0; row < grid.height() && !wall; ++row)
        for (int col = 0; col < grid.width() && !wall; ++col)
            if (grid.at(col, row) == OccupancyGrid::Occupied)
                wall = grid.cellCenter(col, row);
    ASSERT_TRUE(wall);
    window->document()->setProperty(ObjectKind::Poi, poi.id, Property::Pose,
                                    QVariant::fromValue(Pose2D{wall->x, wall->y, 0}));
    EXPECT_TRUE(
        window->mapScene()->item({ObjectKind::Poi, poi.id})->warning().contains(QStringLiteral("occupied")));
}
