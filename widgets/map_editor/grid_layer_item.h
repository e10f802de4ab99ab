#pragma once

#include "io/grid_image.h"
#include "model/occupancy_grid.h"

#include <QCache>
#include <QGraphicsItem>
#include <QImage>

#include <array>
#include <memory>
#include <vector>

namespace waymark {

/// The occupancy grid as a scene item, one scene unit per cell (scene y grows downwards, so grid row r
/// spans scene y in [height - r - 1, height - r]). It paints only the tiles in view, at the level of
/// detail the zoom needs: level L shows 2^L x 2^L cells per texel from a pyramid built on demand, where a
/// texel takes the highest occupancy of its cells so walls stay visible when zoomed out. Rendered tiles
/// are kept in a bounded cache; no image of the whole map is ever made.
class GridLayerItem : public QGraphicsItem {
public:
    static constexpr int kTileTexels = 256;

    explicit GridLayerItem(std::shared_ptr<const OccupancyGrid> grid, QGraphicsItem* parent = nullptr);

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    void setColorScheme(ColorScheme scheme);
    ColorScheme colorScheme() const { return m_scheme; }

    /// The level of detail used for a zoom of `pixelsPerCell` screen pixels per cell.
    static int levelFor(double pixelsPerCell);

    // For tests and benchmarks: what painting cost.
    qint64 cachedBytes() const { return m_tiles.totalCost(); }
    qint64 largestImageBytes() const { return m_largestImageBytes; }
    int tilesRendered() const { return m_tilesRendered; }

private:
    struct Level {
        int width = 0;
        int height = 0;
        std::vector<std::int8_t> cells; ///< row 0 at the bottom, like the grid
    };
    const std::int8_t* levelRow(int level, int row) const;
    int levelWidth(int level) const;
    int levelHeight(int level) const;
    void buildLevel(int level);
    const QImage& tile(int level, int tx, int ty);

    std::shared_ptr<const OccupancyGrid> m_grid;
    std::vector<Level> m_pyramid; ///< m_pyramid[L - 1] is level L; level 0 is the grid itself
    ColorScheme m_scheme = ColorScheme::Map;
    std::array<QRgb, 256> m_palette;
    QCache<quint64, QImage> m_tiles;
    qint64 m_largestImageBytes = 0;
    int m_tilesRendered = 0;
};

} // namespace waymark
