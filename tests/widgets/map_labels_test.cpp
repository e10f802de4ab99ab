// The map view's labels (issue 14, "overlapping map labels"): in a crowd no label covers another, the
// selection and the marker under the cursor always show theirs, robots come before POIs, and zooming in
// gives the hidden ones room again. Boxes are read from the items in viewport pixels and checked against
// what was painted there.
#include "widgets/map_editor/annotation_item.h"
#include "widgets/map_editor/map_scene.h"
#include "widgets/map_editor/map_view.h"
#include "widgets/map_editor/robot_layer_item.h"

#include "io/project_file.h"

#include "floor_stack/screenshot.h"
#include "support/test_files.h"

#include <QMouseEvent>
#include <QTest>

#include <gtest/gtest.h>

#include <random>

using namespace waymark;

namespace {

struct Label {
    QString what;
    QRectF box; ///< viewport pixels
};

/// Thirty POIs (and five tags) scattered over 2 m × 2 m in the middle of a 20 m empty room.
Project clusterProject() {
    auto grid = std::make_shared<OccupancyGrid>(400, 400, 0.05, Pose2D{}, OccupancyGrid::Free);
    Project project;
    project.maps = {
        LocalMap{QStringLiteral("room"), QStringLiteral("Room"), {}, QStringLiteral("room.yaml"), grid, {}}};
    std::mt19937 random(14);
    std::uniform_real_distribution<double> within(9.0, 11.0), heading(-3.1, 3.1);
    const QStringList words = {QStringLiteral("Ward"), QStringLiteral("Pharmacy"), QStringLiteral("Lab"),
                               QStringLiteral("Radiology reception"), QStringLiteral("Store")};
    for (int i = 0; i < 30; ++i) {
        Poi poi;
        poi.id = QStringLiteral("poi-%1").arg(i);
        poi.name = QStringLiteral("%1 %2").arg(words[i % words.size()]).arg(i);
        poi.mapId = QStringLiteral("room");
        poi.pose = {within(random), within(random), heading(random)};
        project.pois.push_back(poi);
    }
    for (int i = 0; i < 5; ++i)
        project.switchingNodes.push_back(
            SwitchingNode{QStringLiteral("sn-%1").arg(i),
                          QStringLiteral("Door %1").arg(i),
                          10 + i,
                          {{QStringLiteral("room"), Pose2D{within(random), within(random), 0}}}});
    return project;
}

class MapLabelsTest : public ::testing::Test {
protected:
    void open(Project project, const QString& mapId, QSize size = {900, 640}) {
        document = std::make_unique<Document>(std::move(project), QString());
        selection.setDocument(document.get());
        scene = std::make_unique<MapScene>(document.get(), &selection, mapId);
        view.resize(size);
        view.setMapScene(scene.get());
        view.show();
        ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
        settle();
    }

    void settle() {
        QApplication::processEvents();
        QApplication::processEvents();
    }

    /// Zooms so that the cluster's 2 m span `pixels` view pixels, centred on it.
    void zoomCluster(double pixels) {
        const double wanted = pixels / (2.0 / scene->resolution());
        view.zoomBy(wanted / view.pixelsPerCell(), view.viewport()->rect().center());
        view.centerOnMapPoint({10.0, 10.0});
        settle();
    }

    /// The cursor moves over the map to `at` (viewport pixels).
    void hover(const QPoint& at) {
        QMouseEvent move(QEvent::MouseMove, at, view.viewport()->mapToGlobal(at), Qt::NoButton, Qt::NoButton,
                         Qt::NoModifier);
        QApplication::sendEvent(view.viewport(), &move);
        settle();
    }

    /// Every label drawn in the viewport: annotations' and robots'.
    std::vector<Label> visibleLabels() const {
        std::vector<Label> out;
        const QRectF viewport = view.viewport()->rect();
        for (AnnotationItem* item : scene->annotationItems())
            if (const auto box = item->labelRect()) {
                const QRectF r = item->deviceTransform(view.viewportTransform()).mapRect(*box);
                if (r.intersects(viewport))
                    out.push_back({item->labelText(), r});
            }
        for (const RobotMarker& r : scene->robots())
            if (const auto box = scene->robotLayer()->labelRect(r.id)) {
                const QPointF at = view.viewportTransform().map(scene->toScene({r.pose.x, r.pose.y}));
                if (box->translated(at).intersects(viewport))
                    out.push_back({r.label, box->translated(at)});
            }
        return out;
    }

    static void expectNoOverlap(const std::vector<Label>& labels, const std::string& where) {
        for (std::size_t i = 0; i < labels.size(); ++i)
            for (std::size_t j = i + 1; j < labels.size(); ++j)
                EXPECT_FALSE(labels[i].box.intersects(labels[j].box))
                    << where << ": “" << labels[i].what.toStdString() << "” covers “"
                    << labels[j].what.toStdString() << "”";
    }

    static bool shows(const std::vector<Label>& labels, const QString& text) {
        return std::any_of(labels.begin(), labels.end(), [&](const Label& l) { return l.what == text; });
    }

    /// The share of a box's pixels that are light (the label's white background, not the grey map or a
    /// marker), in a fresh grab of the viewport.
    double lightShare(const QRectF& box) const {
        const QImage image = view.viewport()->grab().toImage();
        const QRect r = box.toAlignedRect().adjusted(2, 2, -2, -2) & image.rect();
        int light = 0;
        for (int y = r.top(); y <= r.bottom(); ++y)
            for (int x = r.left(); x <= r.right(); ++x)
                light += qGray(image.pixel(x, y)) > 200;
        return r.isEmpty() ? 0.0 : double(light) / (r.width() * r.height());
    }

    std::unique_ptr<Document> document;
    SelectionModel selection;
    std::unique_ptr<MapScene> scene;
    MapView view;
};

} // namespace

TEST_F(MapLabelsTest, ThirtyPoisInATwoMetreClusterDoNotCoverEachOther) {
    open(clusterProject(), QStringLiteral("room"));
    const QString selectedName = document->project().find<Poi>(QStringLiteral("poi-7"))->name;
    selection.setSelection({ObjectRef{ObjectKind::Poi, QStringLiteral("poi-7")}});
    settle();

    std::vector<std::size_t> shown;
    for (const double span : {40.0, 80.0, 150.0, 300.0, 600.0}) {
        zoomCluster(span);
        const std::vector<Label> labels = visibleLabels();
        const std::string where = "cluster " + std::to_string(int(span)) + " px wide";
        expectNoOverlap(labels, where);
        EXPECT_TRUE(shows(labels, selectedName)) << where;
        // A label is hidden only for want of room: wherever around its marker it could go, it would touch
        // (come within 3 px of) a label that is shown.
        for (AnnotationItem* item : scene->annotationItems()) {
            if (item->labelRect())
                continue;
            const QPointF anchor = view.viewportTransform().map(item->pos());
            for (int side = 0; side < 8; ++side) {
                const QRectF candidate =
                    labelBox(anchor, item->labelSize(), item->labelClearance(), LabelSide(side))
                        .adjusted(-3, -3, 3, 3);
                EXPECT_TRUE(std::any_of(labels.begin(), labels.end(),
                                        [&](const Label& l) { return l.box.intersects(candidate); }))
                    << where << ": “" << item->labelText().toStdString() << "” hidden with room on side "
                    << side;
            }
        }
        shown.push_back(labels.size());
        test::saveScreenshot(view.viewport()->grab().toImage(),
                             QStringLiteral("map_labels_cluster_%1px.png").arg(int(span)));
    }
    // Crowded, most of the 35 labels give way; spread out, most find room again.
    EXPECT_LT(shown.front(), 35u / 2);
    EXPECT_GT(shown.back(), 35u * 3 / 4);

    // What the items report is what was painted: the selected label's box is its light background.
    for (const Label& l : visibleLabels()) {
        if (l.what == selectedName) {
            EXPECT_GT(lightShare(l.box), 0.4);
        }
    }
}

TEST_F(MapLabelsTest, TheMarkerUnderTheCursorShowsItsHiddenLabel) {
    open(clusterProject(), QStringLiteral("room"));
    zoomCluster(80);
    // A marker whose label found no room, with no other marker on top of it under the cursor.
    const auto topMarkerAt = [&](const QPoint& at) -> AnnotationItem* {
        for (QGraphicsItem* item : view.items(at))
            if (auto* a = dynamic_cast<AnnotationItem*>(item))
                return a;
        return nullptr;
    };
    AnnotationItem* hidden = nullptr;
    for (AnnotationItem* item : scene->annotationItems())
        if (!item->labelRect() && topMarkerAt(view.mapFromScene(item->pos())) == item) {
            hidden = item;
            break;
        }
    ASSERT_TRUE(hidden) << "every label found room: the cluster is not crowded enough to test hiding";
    hover(view.mapFromScene(hidden->pos()));
    const std::vector<Label> labels = visibleLabels();
    EXPECT_TRUE(shows(labels, hidden->labelText()));
    expectNoOverlap(labels, "hovering");

    hover(QPoint(5, 5)); // away, over the empty room
    EXPECT_FALSE(hidden->labelRect());
}

TEST_F(MapLabelsTest, RobotsComeBeforePoisAndTheSelectionBeforeRobots) {
    open(clusterProject(), QStringLiteral("room"));
    zoomCluster(300);
    // Three robots standing on POIs.
    std::vector<RobotMarker> robots;
    for (const char* id : {"poi-3", "poi-11", "poi-20"}) {
        const Poi* poi = document->project().find<Poi>(QString::fromLatin1(id));
        robots.push_back({QStringLiteral("acme/%1").arg(id),
                          QStringLiteral("AMR at %1").arg(poi->name),
                          poi->pose,
                          RobotLook::Normal,
                          {}});
    }
    scene->setRobots(robots);
    settle();
    std::vector<Label> labels = visibleLabels();
    expectNoOverlap(labels, "robots");
    for (const RobotMarker& r : robots)
        EXPECT_TRUE(shows(labels, r.label)) << r.label.toStdString();

    // Selecting the POIs under the robots shows theirs too, still without overlaps.
    for (const char* id : {"poi-3", "poi-11", "poi-20"})
        selection.add({ObjectKind::Poi, QString::fromLatin1(id)});
    settle();
    labels = visibleLabels();
    test::saveScreenshot(view.viewport()->grab().toImage(), QStringLiteral("map_labels_robots.png"));
    expectNoOverlap(labels, "robots and selected POIs");
    for (const char* id : {"poi-3", "poi-11", "poi-20"})
        EXPECT_TRUE(shows(labels, document->project().find<Poi>(QString::fromLatin1(id))->name)) << id;
}

TEST_F(MapLabelsTest, NoLabelCoversAnotherOnAnyDemoMap) {
    const QString path = test::sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark"));
    auto demo = readProjectFile(path);
    ASSERT_TRUE(demo);
    Project project = std::move(demo).value();
    ASSERT_TRUE(loadProjectMaps(project, path).empty());
    std::vector<QString> maps;
    for (const LocalMap& m : project.maps)
        maps.push_back(m.id);
    open(std::move(project), maps.front(), {1000, 700});
    for (const QString& id : maps) {
        scene = std::make_unique<MapScene>(document.get(), &selection, id);
        view.setMapScene(scene.get());
        settle();
        EXPECT_EQ(visibleLabels().empty(), scene->annotationItems().isEmpty()) << id.toStdString();
        for (int zoom = 0; zoom < 3; ++zoom) {
            expectNoOverlap(visibleLabels(), id.toStdString() + " zoom " + std::to_string(zoom));
            view.zoomBy(1.6, view.viewport()->rect().center());
            settle();
        }
    }
}
