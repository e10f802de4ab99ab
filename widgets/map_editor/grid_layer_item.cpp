#include "grid_layer_item.h"

#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <cmath>

namespace waymark {

namespace {
constexpr qint64 kTileCacheBytes = qint64(48) << 20;
constexpr int kMaxLevel = 12;
} // namespace

GridLayerItem::GridLayerItem(std::shared_ptr<const OccupancyGrid> grid, QGraphicsItem* parent)
    : QGraphicsItem(parent)
    , m_grid(std::move(grid))
    , m_palette(cellPalette(m_scheme))
    , m_tiles(kTileCacheBytes) {
    setFlag(ItemUsesExtendedStyleOption);
    setZValue(-100);
}

QRectF GridLayerItem::boundingRect() const {
    return QRectF(0, 0, m_grid->width(), m_grid->height());
}

void GridLayerItem::setColorScheme(ColorScheme scheme) {
    if (scheme == m_scheme)
        return;
    m_scheme = scheme;
    m_palette = cellPalette(scheme);
    m_tiles.clear();
    update();
}

int GridLayerItem::levelFor(double pixelsPerCell) {
    if (pixelsPerCell >= 1.0 || pixelsPerCell <= 0)
        return 0;
    return std::min(kMaxLevel, int(std::floor(std::log2(1.0 / pixelsPerCell))));
}

int GridLayerItem::levelWidth(int level) const {
    return level == 0 ? m_grid->width() : m_pyramid[std::size_t(level - 1)].width;
}

int GridLayerItem::levelHeight(int level) const {
    return level == 0 ? m_grid->height() : m_pyramid[std::size_t(level - 1)].height;
}

const std::int8_t* GridLayerItem::levelRow(int level, int row) const {
    if (level == 0)
        return m_grid->row(row);
    const Level& l = m_pyramid[std::size_t(level - 1)];
    return l.cells.data() + std::size_t(row) * std::size_t(l.width);
}

void GridLayerItem::buildLevel(int level) {
    while (int(m_pyramid.size()) < level) {
        const int below = int(m_pyramid.size()); // build level below + 1 from level `below`
        const int w = levelWidth(below), h = levelHeight(below);
        Level next;
        next.width = (w + 1) / 2;
        next.height = (h + 1) / 2;
        next.cells.resize(std::size_t(next.width) * std::size_t(next.height));
        for (int r = 0; r < next.height; ++r) {
            const std::int8_t* a = levelRow(below, 2 * r);
            const std::int8_t* b = levelRow(below, std::min(2 * r + 1, h - 1));
            std::int8_t* dst = next.cells.data() + std::size_t(r) * std::size_t(next.width);
            for (int c = 0; c < next.width; ++c) {
                const int c1 = std::min(2 * c + 1, w - 1);
                // Unknown is -1, so the maximum prefers any known cell and, among them, occupancy.
                dst[c] = std::max(std::max(a[2 * c], a[c1]), std::max(b[2 * c], b[c1]));
            }
        }
        m_pyramid.push_back(std::move(next));
    }
}

const QImage& GridLayerItem::tile(int level, int tx, int ty) {
    const quint64 key = quint64(level) << 48 | quint64(tx) << 24 | quint64(ty);
    if (const QImage* cached = m_tiles.object(key))
        return *cached;
    buildLevel(level);
    const int w = levelWidth(level), h = levelHeight(level);
    // Texel rows of this tile, counted from the top of the level like the scene.
    const int x0 = tx * kTileTexels, top = ty * kTileTexels;
    const int tw = std::min(kTileTexels, w - x0), th = std::min(kTileTexels, h - top);
    auto* image = new QImage(tw, th, QImage::Format_RGB32);
    for (int y = 0; y < th; ++y) {
        const std::int8_t* src = levelRow(level, h - 1 - (top + y));
        auto* dst = reinterpret_cast<QRgb*>(image->scanLine(y));
        for (int x = 0; x < tw; ++x)
            dst[x] = m_palette[static_cast<std::uint8_t>(src[x0 + x])];
    }
    const qint64 bytes = image->sizeInBytes();
    m_largestImageBytes = std::max(m_largestImageBytes, bytes);
    ++m_tilesRendered;
    m_tiles.insert(key, image, bytes);
    return *m_tiles.object(key);
}

void GridLayerItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) {
    const double pixelsPerCell =
        QStyleOptionGraphicsItem::levelOfDetailFromTransform(painter->worldTransform());
    const int level = levelFor(pixelsPerCell);
    const int scale = 1 << level; // cells per texel
    const QRectF exposed = option->exposedRect.intersected(boundingRect());
    if (exposed.isEmpty())
        return;
    // The level's texel grid is aligned with the top-left corner of the scene rect of the map: the
    // last texel row/column may cover fewer cells than `scale`.
    const int h = m_grid->height();
    buildLevel(level);
    const int levelH = levelHeight(level);
    const double topOffset = double(levelH) * scale - h; // level rows start above the map's top
    const int tileCells = kTileTexels * scale;
    const int tx0 = std::max(0, int(std::floor(exposed.left() / tileCells)));
    const int tx1 = int(std::floor((exposed.right() - 1e-9) / tileCells));
    const int ty0 = std::max(0, int(std::floor((exposed.top() + topOffset) / tileCells)));
    const int ty1 = int(std::floor((exposed.bottom() + topOffset - 1e-9) / tileCells));
    painter->setRenderHint(QPainter::SmoothPixmapTransform, false);
    const QRectF clip = boundingRect();
    for (int ty = ty0; ty <= ty1; ++ty)
        for (int tx = tx0; tx <= tx1; ++tx) {
            if (tx * kTileTexels >= levelWidth(level) || ty * kTileTexels >= levelH)
                continue;
            const QImage& img = tile(level, tx, ty);
            const QRectF target(double(tx) * tileCells, double(ty) * tileCells - topOffset,
                                double(img.width()) * scale, double(img.height()) * scale);
            // Clip texels that overhang the map's edge at coarse levels.
            const QRectF visible = target.intersected(clip);
            const QRectF source((visible.left() - target.left()) / scale,
                                (visible.top() - target.top()) / scale, visible.width() / scale,
                                visible.height() / scale);
            painter->drawImage(visible, img, source);
        }
}

} // namespace waymark
