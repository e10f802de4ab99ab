// A 10000 x 10000 map stays fluid because the view paints tiles at the zoom's level of detail: no frame
// ever allocates an image of the whole map.
#include "widgets/map_editor/grid_layer_item.h"
#include "widgets/map_editor/map_scene.h"
#include "widgets/map_editor/map_view.h"

#include <QTest>

#include <gtest/gtest.h>

using namespace waymark;

TEST(LargeMap, RendersFramesWithoutAFullResolutionCopy) {
    const int n = 10000;
    auto grid = std::make_shared<OccupancyGrid>(n, n, 0.05, Pose2D{}, OccupancyGrid::Free);
    for (int row = 0; row < n; row += 100)
        std::fill_n(grid->row(row), n, OccupancyGrid::Occupied);
    Project project;
    project.maps = {
        LocalMap{QStringLiteral("big"), QStringLiteral("Big"), {}, QStringLiteral("big.yaml"), grid, {}}};
    Document document(std::move(project), QString());
    SelectionModel selection;
    selection.setDocument(&document);
    MapScene scene(&document, &selection, QStringLiteral("big"));
    MapView view;
    view.resize(1200, 800);
    view.setMapScene(&scene);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));

    const qint64 fullResolutionBytes = qint64(n) * n * 4;
    const qint64 tileBytes = qint64(GridLayerItem::kTileTexels) * GridLayerItem::kTileTexels * 4;
    GridLayerItem* layer = scene.gridLayer();

    const QImage fitted = view.grab().toImage();
    EXPECT_FALSE(fitted.isNull());
    EXPECT_GT(layer->tilesRendered(), 0);
    EXPECT_LE(layer->largestImageBytes(), tileBytes);
    EXPECT_LT(layer->cachedBytes(), fullResolutionBytes / 50);
    // Walls survive the reduction: the fitted frame shows dark rows of the map.
    int dark = 0;
    for (int y = 0; y < fitted.height(); ++y)
        dark += qGray(fitted.pixel(fitted.width() / 2, y)) < 60;
    EXPECT_GT(dark, 20);

    // Zoom to cells and pan across: still only tiles.
    for (int i = 0; i < 30; ++i)
        view.zoomBy(1.25, view.viewport()->rect().center());
    view.centerOn(QPointF(n / 2.0, n / 2.0));
    EXPECT_FALSE(view.grab().isNull());
    view.centerOn(QPointF(n * 0.9, n * 0.1));
    EXPECT_FALSE(view.grab().isNull());
    EXPECT_LE(layer->largestImageBytes(), tileBytes);
    EXPECT_LE(layer->cachedBytes(), qint64(48) << 20);
}

TEST(LargeMap, LevelOfDetailFollowsTheZoom) {
    EXPECT_EQ(GridLayerItem::levelFor(4.0), 0);
    EXPECT_EQ(GridLayerItem::levelFor(1.0), 0);
    EXPECT_EQ(GridLayerItem::levelFor(0.5), 1);
    EXPECT_EQ(GridLayerItem::levelFor(0.3), 1);
    EXPECT_EQ(GridLayerItem::levelFor(0.12), 3);
}
