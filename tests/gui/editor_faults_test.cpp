// The editor's faults of issue 14, each driven as the facility user who found it drove it: real widgets,
// keys through the window's shortcut map, the Properties dock read back as the user reads it.
#include "gui_test_helpers.h"

#include "floor_stack/screenshot.h"
#include "support/test_files.h"

#include "app/gui/maps_floors_dock.h"
#include "app/gui/pose_editor.h"
#include "app/gui/properties_dock.h"
#include "widgets/map_editor/annotation_item.h"
#include "widgets/map_editor/grid_layer_item.h"
#include "widgets/map_editor/map_scene.h"
#include "widgets/map_editor/map_view.h"
#include "widgets/map_editor/robot_layer_item.h"
#include "widgets/map_editor/route_panel.h"
#include "widgets/map_editor/tools/add_poi_tool.h"
#include "widgets/map_editor/tools/move_rotate_tools.h"
#include "widgets/map_editor/tools/tool_manager.h"
#include "widgets/map_editor/topology_overlay_item.h"

#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QGraphicsPathItem>
#include <QHeaderView>
#include <QLineEdit>
#include <QScrollBar>
#include <QSettings>
#include <QTest>
#include <QTreeWidget>
#include <QUndoStack>

#include <gtest/gtest.h>

#include <cmath>

using namespace waymark;
using namespace waymark::test;

namespace {

/// WCAG 2 relative luminance and contrast ratio (https://www.w3.org/TR/WCAG21/#dfn-contrast-ratio).
double luminance(QRgb c) {
    const auto channel = [](int v) {
        const double s = v / 255.0;
        return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
    };
    return 0.2126 * channel(qRed(c)) + 0.7152 * channel(qGreen(c)) + 0.0722 * channel(qBlue(c));
}
double contrast(QRgb a, QRgb b) {
    const double la = luminance(a), lb = luminance(b);
    return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

class EditorFaultsTest : public ::testing::Test {
protected:
    void SetUp() override {
        window = makeWindow(prompts);
        ASSERT_TRUE(QTest::qWaitForWindowActive(window.get()));
        ASSERT_TRUE(window->openProject(demo.projectPath()));
        QApplication::processEvents();
    }

    const Project& project() const { return window->document()->project(); }
    QUndoStack* undo() const { return window->document()->undoStack(); }
    PropertiesDock* properties() const { return window->propertiesDock(); }
    template <class T> T* field(Property p) const { return qobject_cast<T*>(properties()->editor(p)); }
    /// The name the Properties dock shows, read from its name field.
    QString shownName() const {
        auto* name = field<QLineEdit>(Property::Name);
        return name ? name->text() : QString();
    }

    void clickMapInTree(const QString& mapId) {
        MapsFloorsTree* tree = window->mapsFloorsDock()->tree();
        QTreeWidgetItem* item = tree->itemFor(ObjectKind::Map, mapId);
        ASSERT_TRUE(item);
        tree->scrollToItem(item);
        QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, tree->visualItemRect(item).center());
        QApplication::processEvents();
    }

    void selectPoi(const QString& name) {
        const Poi* poi = project().poiByName(name);
        ASSERT_TRUE(poi);
        window->jumpTo({ObjectKind::Poi, poi->id});
        QApplication::processEvents();
    }

    /// Types into a field as a user does: click into it, select all, type, then the given key.
    static void retype(QWidget* field, const QString& text, Qt::Key finish = Qt::Key_Return) {
        field->setFocus(Qt::MouseFocusReason);
        QApplication::processEvents();
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_A, Qt::ControlModifier);
        QTest::keyClick(QApplication::focusWidget(), Qt::Key_Backspace);
        QTest::keyClicks(QApplication::focusWidget(), text);
        QTest::keyClick(QApplication::focusWidget(), finish);
        QApplication::processEvents();
    }

    DemoCopy demo;
    RecordedPrompts prompts;
    std::unique_ptr<MainWindow> window;
};

} // namespace

// Fault 1: Properties edits the map on screen, not the one picked before.
TEST_F(EditorFaultsTest, PropertiesFollowsAnImportedMap) {
    clickMapInTree(QStringLiteral("waiting"));
    ASSERT_EQ(shownName(), QStringLiteral("Waiting Room"));
    prompts.chosenFile = dataPath(QStringLiteral("maps/nav2/depot.yaml"));
    window->setPrompts(prompts.prompts());
    for (QAction* a : window->findChildren<QAction*>())
        if (a->text() == QStringLiteral("&Import Map…"))
            a->trigger();
    ASSERT_EQ(window->mapScene()->mapId(), QStringLiteral("depot"));
    ASSERT_TRUE(window->selection()->shown());
    EXPECT_EQ(*window->selection()->shown(), (ObjectRef{ObjectKind::Map, QStringLiteral("depot")}));
    EXPECT_EQ(shownName(), project().find<LocalMap>(QStringLiteral("depot"))->name);
}

TEST_F(EditorFaultsTest, PropertiesFollowsTheMapOfARouteLeg) {
    clickMapInTree(QStringLiteral("waiting"));
    Q_EMIT window->routePanel()->legActivated(QStringLiteral("offices"), {});
    QApplication::processEvents();
    ASSERT_EQ(window->mapScene()->mapId(), QStringLiteral("offices"));
    EXPECT_EQ(shownName(), project().find<LocalMap>(QStringLiteral("offices"))->name);
}

TEST_F(EditorFaultsTest, DeselectingShowsTheMapOnScreenNotAStaleOne) {
    clickMapInTree(QStringLiteral("waiting"));
    selectPoi(QStringLiteral("AMA Entrance")); // on another map
    ASSERT_EQ(window->mapScene()->mapId(), QStringLiteral("ama"));
    window->selection()->clear();
    QApplication::processEvents();
    EXPECT_EQ(shownName(), project().find<LocalMap>(QStringLiteral("ama"))->name);
}

// Fault 2: a single-key tool shortcut is a tool on the map, never a letter in a field.
TEST_F(EditorFaultsTest, EnterInAFieldHandsTheKeysBackToTheMap) {
    window->openMap(QStringLiteral("waiting"));
    window->tools()->setActiveTool(window->tools()->tool<AddPoiTool>());
    selectPoi(QStringLiteral("Waiting Room"));
    const QString id = project().poiByName(QStringLiteral("Waiting Room"))->id;
    retype(field<QLineEdit>(Property::Name), QStringLiteral("Pharmacy Drop"));
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_R);
    QApplication::processEvents();
    EXPECT_EQ(project().find<Poi>(id)->name, QStringLiteral("Pharmacy Drop"));
    EXPECT_EQ(window->tools()->activeTool(), window->tools()->tool<RotateTool>());
    EXPECT_EQ(QApplication::focusWidget(), window->mapView());
}

TEST_F(EditorFaultsTest, EscapeInAFieldDropsTheTypingAndHandsTheKeysBack) {
    window->openMap(QStringLiteral("waiting"));
    selectPoi(QStringLiteral("Waiting Room"));
    const int steps = undo()->count();
    auto* name = field<QLineEdit>(Property::Name);
    name->setFocus(Qt::MouseFocusReason);
    QTest::keyClicks(name, QStringLiteral("xyz"));
    QTest::keyClick(name, Qt::Key_Escape);
    QApplication::processEvents();
    EXPECT_EQ(name->text(), QStringLiteral("Waiting Room"));
    EXPECT_EQ(QApplication::focusWidget(), window->mapView());
    EXPECT_EQ(undo()->count(), steps);
    EXPECT_TRUE(project().poiByName(QStringLiteral("Waiting Room")));
}

// Fault 3: Ctrl+Z in a field is the project's undo.
TEST_F(EditorFaultsTest, CtrlZInANameFieldUndoesTheProjectEdit) {
    window->openMap(QStringLiteral("waiting"));
    selectPoi(QStringLiteral("Waiting Room"));
    const QString id = project().poiByName(QStringLiteral("Waiting Room"))->id;
    const int steps = undo()->count();
    retype(field<QLineEdit>(Property::Name), QStringLiteral("Pharmacy Drop"));
    ASSERT_EQ(undo()->index(), steps + 1);
    auto* name = field<QLineEdit>(Property::Name);
    name->setFocus(Qt::MouseFocusReason);
    QApplication::processEvents();
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Z, Qt::ControlModifier);
    QApplication::processEvents();
    EXPECT_EQ(project().find<Poi>(id)->name, QStringLiteral("Waiting Room"));
    EXPECT_EQ(undo()->index(), steps);
    EXPECT_EQ(name->text(), QStringLiteral("Waiting Room"));
    // Leaving the field records nothing more; redo brings the rename back.
    window->mapView()->setFocus(Qt::MouseFocusReason);
    QApplication::processEvents();
    EXPECT_EQ(undo()->count(), steps + 1);
    EXPECT_EQ(undo()->index(), steps);
    name->setFocus(Qt::MouseFocusReason);
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
    QApplication::processEvents();
    EXPECT_EQ(project().find<Poi>(id)->name, QStringLiteral("Pharmacy Drop"));
}

TEST_F(EditorFaultsTest, CtrlZInAPoseSpinBoxUndoesTheProjectEdit) {
    window->openMap(QStringLiteral("waiting"));
    selectPoi(QStringLiteral("Waiting Room"));
    const QString id = project().poiByName(QStringLiteral("Waiting Room"))->id;
    const Pose2D before = project().find<Poi>(id)->pose;
    auto* x = field<PoseEditor>(Property::Pose)->findChild<QDoubleSpinBox*>(QStringLiteral("x"));
    retype(x, QStringLiteral("3.5"));
    ASSERT_NEAR(project().find<Poi>(id)->pose.x, 3.5, 1e-9);
    x->setFocus(Qt::MouseFocusReason);
    QApplication::processEvents();
    QTest::keyClick(QApplication::focusWidget(), Qt::Key_Z, Qt::ControlModifier);
    QApplication::processEvents();
    EXPECT_EQ(project().find<Poi>(id)->pose, before);
    EXPECT_NEAR(x->value(), before.x, 1e-3);
}

// Fault 10: a value that cannot be right is refused at the field, with the reason on it.
TEST_F(EditorFaultsTest, BadFieldValuesAreRefusedWithTheReasonOnTheField) {
    window->openMap(QStringLiteral("waiting"));
    selectPoi(QStringLiteral("Waiting Room"));
    const QString id = project().poiByName(QStringLiteral("Waiting Room"))->id;
    const Poi before = *project().find<Poi>(id);
    const int steps = undo()->count();
    const auto refused = [&](QWidget* typed, const QString& text, QWidget* editor = nullptr) {
        retype(typed, text);
        editor = editor ? editor : typed;
        // The Enter hands focus back to the map whatever; the bad text stays, framed, for the user to fix.
        EXPECT_TRUE(editor->property("invalid").toBool()) << text.toStdString();
        EXPECT_FALSE(editor->toolTip().isEmpty()) << text.toStdString();
        EXPECT_EQ(undo()->count(), steps) << text.toStdString();
    };
    refused(field<QLineEdit>(Property::Name), QString());
    refused(field<QLineEdit>(Property::Name), QStringLiteral("Intensive Care Station")); // another POI's
    refused(field<QLineEdit>(Property::Email), QStringLiteral("not an email"));
    refused(field<QLineEdit>(Property::Phone), QStringLiteral("call me maybe"));
    auto* pose = field<PoseEditor>(Property::Pose);
    refused(pose->findChild<QDoubleSpinBox*>(QStringLiteral("x")), QStringLiteral("500"), pose);
    const Poi& after = *project().find<Poi>(id);
    EXPECT_EQ(after.name, before.name);
    EXPECT_EQ(after.email, before.email);
    EXPECT_EQ(after.phone, before.phone);
    EXPECT_EQ(after.pose, before.pose);

    // Good values pass and clear the frame.
    auto* email = field<QLineEdit>(Property::Email);
    retype(email, QStringLiteral("ward.7@hospital.example"));
    EXPECT_FALSE(email->property("invalid").toBool());
    EXPECT_EQ(project().find<Poi>(id)->email, QStringLiteral("ward.7@hospital.example"));
    auto* phone = field<QLineEdit>(Property::Phone);
    retype(phone, QStringLiteral("+45 3531 2000"));
    EXPECT_EQ(project().find<Poi>(id)->phone, QStringLiteral("+45 3531 2000"));
}

// Fault 8: a map whose file is missing says so legibly, above its annotations' labels.
TEST_F(EditorFaultsTest, AMissingMapsMessageIsReadable) {
    QFile::remove(demo.dir() + QStringLiteral("/maps/offices.pgm"));
    ASSERT_TRUE(window->openProject(demo.projectPath()));
    window->openMap(QStringLiteral("offices"));
    QApplication::processEvents();
    MapScene* scene = window->mapScene();
    ASSERT_FALSE(scene->gridLayer());
    // The message is whatever the scene holds besides the map's own layers and annotations.
    QGraphicsItem* message = nullptr;
    for (QGraphicsItem* item : scene->items())
        if (!item->parentItem() && !dynamic_cast<AnnotationItem*>(item) &&
            !dynamic_cast<RobotLayerItem*>(item) && !dynamic_cast<TopologyOverlayItem*>(item) &&
            !dynamic_cast<QGraphicsPathItem*>(item) && !dynamic_cast<GridLayerItem*>(item))
            message = item;
    ASSERT_TRUE(message);
    MapView* view = window->mapView();
    const QRect area =
        message->deviceTransform(view->viewportTransform()).mapRect(message->boundingRect()).toAlignedRect() &
        view->viewport()->rect();
    ASSERT_FALSE(area.isEmpty());
    const QImage image = view->viewport()->grab().toImage().copy(area);
    test::saveScreenshot(view->viewport()->grab().toImage(), QStringLiteral("missing_map_message.png"));
    // Its backdrop is its most common colour; its text the colour that stands out most from it.
    QHash<QRgb, int> counts;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            ++counts[image.pixel(x, y) | 0xff000000];
    QRgb backdrop = counts.begin().key();
    for (auto it = counts.begin(); it != counts.end(); ++it)
        if (it.value() > counts[backdrop])
            backdrop = it.key();
    double best = 1;
    for (auto it = counts.begin(); it != counts.end(); ++it)
        if (it.value() >= 20) // a colour of the glyphs, not a stray anti-aliased pixel
            best = std::max(best, contrast(it.key(), backdrop));
    EXPECT_GE(best, 4.5) << "WCAG AA asks 4.5:1 for text";
    // Nothing is drawn over it.
    for (AnnotationItem* item : scene->annotationItems())
        EXPECT_GT(message->zValue(), item->zValue());
}

// Minor: a window with no map (an empty project, or after a file that would not open) says what to do.
TEST_F(EditorFaultsTest, AnEmptyProjectShowsAHintInsteadOfAWhiteMapArea) {
    window->newProject();
    QApplication::processEvents();
    ASSERT_FALSE(window->mapScene());
    const QImage image = window->mapView()->viewport()->grab().toImage();
    test::saveScreenshot(image, QStringLiteral("empty_project.png"));
    EXPECT_GT(test::distinctColors(image, 2), 2); // text on a background, not one flat colour
    EXPECT_LT(qGray(image.pixel(4, 4)), 200);     // the map's dark background, not white
}

// Minor: the undo history names what was moved.
TEST_F(EditorFaultsTest, TheHistoryNamesTheAnnotationThatMoved) {
    window->openMap(QStringLiteral("waiting"));
    selectPoi(QStringLiteral("Waiting Room"));
    window->mapView()->setFocus();
    QTest::keyClick(window->mapView(), Qt::Key_Right);
    EXPECT_EQ(undo()->text(undo()->index() - 1), QStringLiteral("Nudge “Waiting Room”"));
}

// Fault 9: the default layout at the two screen sizes facility PCs have. The map keeps its room, the
// route's legs and a six-floor building fit, Properties shows a pose's three fields and the map's path.
class DefaultLayoutTest : public ::testing::TestWithParam<QSize> {
protected:
    static const Project* project(const std::unique_ptr<MainWindow>& window) {
        return &window->document()->project();
    }
};

TEST_P(DefaultLayoutTest, FitsTheScreen) {
    const QSize size = GetParam();
    // The default layout: none saved by an earlier window.
    QSettings().remove(QStringLiteral("window"));
    RecordedPrompts prompts;
    DemoCopy demo;
    auto window = std::make_unique<MainWindow>();
    window->setPrompts(prompts.prompts());
    window->resize(size);
    window->show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    ASSERT_TRUE(window->openProject(demo.projectPath()));
    // A building of six floors.
    for (int i = 2; i <= 5; ++i)
        window->document()->addFloor(Floor{QStringLiteral("extra-%1").arg(i),
                                           QStringLiteral("Floor %1").arg(i), i, 4.2 * i, std::nullopt});
    window->routePanel()->setStart(project(window)->poiByName(QStringLiteral("Intensive Care Station"))->id);
    window->routePanel()->setGoal(project(window)->poiByName(QStringLiteral("AMA Entrance"))->id);
    QTest::qWait(100);
    const QString name = QStringLiteral("layout_%1x%2.png").arg(size.width()).arg(size.height());
    test::saveScreenshot(window->grab().toImage(), name);

    // The map keeps most of the window; the empty fleet takes none of its height.
    const QWidget* map = window->mapView();
    EXPECT_GE(map->width(), size.width() * 40 / 100) << map->width();
    EXPECT_GE(map->height(), size.height() * 62 / 100) << map->height();

    // Every leg of the route in view, its "From → to" whole.
    auto* legs = window->routePanel()->findChild<QTreeWidget*>();
    ASSERT_TRUE(legs);
    ASSERT_GE(legs->topLevelItemCount(), 4);
    EXPECT_TRUE(legs->isVisible());
    const QTreeWidgetItem* last = legs->topLevelItem(legs->topLevelItemCount() - 1);
    EXPECT_LE(legs->visualItemRect(last).bottom(), legs->viewport()->height())
        << "the last leg needs scrolling";
    // Whole: each word fits its column and the wrapped text fits its row.
    for (int i = 0; i < legs->topLevelItemCount(); ++i)
        for (int column = 0; column < legs->columnCount(); ++column) {
            const QString text = legs->topLevelItem(i)->text(column);
            const int width = legs->columnWidth(column) - 8;
            for (const QString& word : text.split(QLatin1Char(' '), Qt::SkipEmptyParts))
                EXPECT_LE(legs->fontMetrics().horizontalAdvance(word), width)
                    << "cut: " << text.toStdString();
            const QRect needed =
                legs->fontMetrics().boundingRect(QRect(0, 0, width, 1000), Qt::TextWordWrap, text);
            EXPECT_LE(needed.height(), legs->visualItemRect(legs->topLevelItem(i)).height())
                << "cut: " << text.toStdString();
        }

    // The floors tree shows all six floors and their maps without scrolling.
    QTreeWidget* tree = window->mapsFloorsDock()->tree();
    EXPECT_FALSE(tree->verticalScrollBar()->isVisible()) << "the floors tree scrolls";

    // Properties of a switching node placed on two maps: three whole fields for each placement.
    window->jumpTo({ObjectKind::SwitchingNode, QStringLiteral("sn-2")});
    QApplication::processEvents();
    QApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete); // the previous form's fields
    test::saveScreenshot(window->propertiesDock()->grab().toImage(),
                         QStringLiteral("layout_%1x%2_properties.png").arg(size.width()).arg(size.height()));
    for (const auto* box : window->propertiesDock()->findChildren<QDoubleSpinBox*>()) {
        if (!box->isVisible())
            continue;
        EXPECT_GE(box->width(), box->fontMetrics().horizontalAdvance(box->text()) + 20)
            << box->objectName().toStdString() << " cut: " << box->text().toStdString();
        const QRect inDock(box->mapTo(window->propertiesDock(), QPoint()), box->size());
        EXPECT_LE(inDock.right(), window->propertiesDock()->width()) << "off the dock";
    }
    // The map's path shows whole.
    window->jumpTo({ObjectKind::Map, QStringLiteral("waiting")});
    QApplication::processEvents();
    auto* path = qobject_cast<QLineEdit*>(window->propertiesDock()->editor(Property::SourcePath));
    ASSERT_TRUE(path);
    EXPECT_LE(path->fontMetrics().horizontalAdvance(path->text()) + 10, path->width())
        << path->text().toStdString();
}

INSTANTIATE_TEST_SUITE_P(
    Screens, DefaultLayoutTest, ::testing::Values(QSize(1366, 768), QSize(1920, 1080)), [](const auto& info) {
        return QStringLiteral("%1x%2").arg(info.param.width()).arg(info.param.height()).toStdString();
    });
