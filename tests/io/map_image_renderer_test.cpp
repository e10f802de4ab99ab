#include "io/map_image_renderer.h"

#include <gtest/gtest.h>

using namespace waymark;

namespace {

Project oneMap(std::shared_ptr<const OccupancyGrid> grid) {
    Project p;
    p.maps = {LocalMap{
        QStringLiteral("m"), QStringLiteral("Ward"), {}, QStringLiteral("m.yaml"), std::move(grid), {}}};
    Poi poi;
    poi.id = QStringLiteral("p");
    poi.name = QStringLiteral("Nurse station");
    poi.mapId = QStringLiteral("m");
    poi.pose = {2.0, 3.0, 0.0};
    p.pois = {poi};
    SwitchingNode node{QStringLiteral("s"), {}, 7, {}};
    node.placements.insert(QStringLiteral("m"), {8.0, 3.0, 0.0});
    p.switchingNodes = {node};
    return p;
}

} // namespace

TEST(MapImageRenderer, SmallMapsAreEnlargedByWholePixelsPerCell) {
    const auto grid = std::make_shared<const OccupancyGrid>(100, 50, 0.1, Pose2D{}, OccupancyGrid::Free);
    const QImage img = renderAnnotatedMap(oneMap(grid), oneMap(grid).maps[0]);
    EXPECT_EQ(img.size(), QSize(1600, 800));
}

TEST(MapImageRenderer, LargeMapsAreReduced) {
    const auto grid = std::make_shared<const OccupancyGrid>(4000, 1000, 0.05, Pose2D{}, OccupancyGrid::Free);
    const QImage img = renderAnnotatedMap(oneMap(grid), oneMap(grid).maps[0]);
    EXPECT_EQ(img.size(), QSize(1600, 400));
}

TEST(MapImageRenderer, CellsAndMarkersLandWhereTheyBelong) {
    auto grid = std::make_shared<OccupancyGrid>(100, 50, 0.1, Pose2D{}, OccupancyGrid::Free);
    for (int col = 0; col < 100; ++col)
        grid->set(col, 49, OccupancyGrid::Occupied); // top row of the grid: top of the image
    const Project p = oneMap(grid);
    MapImageOptions options;
    options.legend = false;
    const QImage img = renderAnnotatedMap(p, p.maps[0], options);
    const int s = 16; // pixels per cell
    EXPECT_EQ(QColor(img.pixel(800, 2)), QColor(0, 0, 0));
    EXPECT_EQ(QColor(img.pixel(800, 400)), QColor(254, 254, 254));
    // The POI at (2, 3) m: the red dot at pixel (20 * s, (50 - 30) * s).
    EXPECT_EQ(QColor(img.pixel(20 * s, 20 * s)), QColor(214, 39, 40));
    // The arrow points along +x.
    EXPECT_EQ(QColor(img.pixel(20 * s + 15, 20 * s)), QColor(0, 122, 204));
    // The tag at (8, 3) m is a black square.
    EXPECT_EQ(QColor(img.pixel(80 * s + 6, 20 * s - 6)), QColor(0, 0, 0));
    // And the labels were drawn to the right of the markers.
    int labelPixels = 0;
    for (int x = 20 * s + 12; x < 20 * s + 120; ++x)
        for (int y = 20 * s - 26; y < 20 * s - 8; ++y)
            labelPixels += QColor(img.pixel(x, y)) == QColor(0, 70, 140);
    EXPECT_GT(labelPixels, 20);
}

TEST(MapImageRenderer, TransformHonoursTheOriginYaw) {
    const OccupancyGrid grid(10, 10, 1.0, {5, 5, std::numbers::pi / 2}, OccupancyGrid::Free);
    const QTransform t = mapToImageTransform(grid, 1.0);
    // The map-frame point (5, 6) is 1 m along the grid's x axis (rotated to +y): cell column 1, bottom row.
    const QPointF px = t.map(QPointF(5, 6));
    EXPECT_NEAR(px.x(), 1.0, 1e-9);
    EXPECT_NEAR(px.y(), 10.0, 1e-9);
}

TEST(MapImageRenderer, PalettesDistinguishTheClasses) {
    for (ColorScheme s : {ColorScheme::Map, ColorScheme::HighContrast, ColorScheme::Costmap}) {
        const auto pal = cellPalette(s);
        EXPECT_NE(pal[0], pal[100]);
        EXPECT_NE(pal[0], pal[255]);
        EXPECT_NE(pal[100], pal[255]);
        EXPECT_EQ(colorSchemeFromString(toString(s)), s);
    }
}
