#include "quantity_layer_item.h"

#include "io/pressure_map_image.h"

#include <QFont>
#include <QPainter>

namespace waymark {

namespace {

/// The colour scale with its values, drawn at screen size beside the layer.
class LegendItem : public QGraphicsItem {
public:
    LegendItem(const QuantityGrid& grid, MapQuantity quantity, QGraphicsItem* parent)
        : QGraphicsItem(parent)
        , m_min(grid.min)
        , m_max(grid.max)
        , m_quantity(quantity) {
        setFlag(ItemIgnoresTransformations);
    }

    // Left of its anchor, the layer's top-left corner: beside the layer rather than over it.
    QRectF boundingRect() const override { return QRectF(-150, 0, 140, 190); }

    void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override {
        const bool pressure = m_quantity == MapQuantity::Pressure;
        painter->setPen(Qt::NoPen);
        painter->setBrush(QColor(255, 255, 255, 230));
        painter->drawRoundedRect(boundingRect(), 4, 4);
        painter->translate(-150, 0);
        QFont font(QStringLiteral("DejaVu Sans"));
        font.setPixelSize(12);
        painter->setFont(font);
        painter->setPen(Qt::black);
        painter->drawText(QPointF(8, 16),
                          pressure ? QStringLiteral("pressure, hPa") : QStringLiteral("temperature, °C"));
        const QRectF bar(10, 26, 16, 150);
        for (int y = 0; y < int(bar.height()); ++y) {
            painter->setPen(QColor(viridis(1.0 - y / bar.height())));
            painter->drawLine(QPointF(bar.left(), bar.top() + y), QPointF(bar.right(), bar.top() + y));
        }
        painter->setPen(Qt::black);
        painter->setBrush(Qt::NoBrush);
        painter->drawRect(bar);
        for (int k = 0; k <= 4; ++k) {
            const double u = k / 4.0;
            const double y = bar.bottom() - u * bar.height();
            painter->drawText(QPointF(bar.right() + 6, y + 4),
                              QString::number(m_min + u * (m_max - m_min), 'f', pressure ? 3 : 2));
        }
    }

private:
    double m_min, m_max;
    MapQuantity m_quantity;
};

/// An elevator candidate: a ring at screen size, around the switching node that is usually there.
class CandidateItem : public QGraphicsItem {
public:
    CandidateItem(int number, QGraphicsItem* parent)
        : QGraphicsItem(parent)
        , m_label(QStringLiteral("elevator? %1").arg(number)) {
        setFlag(ItemIgnoresTransformations);
    }

    QRectF boundingRect() const override {
        return QRectF(-kRadius - 3, -kRadius - 3, 2 * kRadius + 100, 2 * kRadius + 6);
    }

    void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override {
        painter->setPen(QPen(QColor(230, 0, 160), 3));
        painter->setBrush(Qt::NoBrush);
        painter->drawEllipse(QPointF(0, 0), kRadius, kRadius);
        QFont font(QStringLiteral("DejaVu Sans"));
        font.setPixelSize(12);
        font.setBold(true);
        painter->setFont(font);
        painter->drawText(QPointF(kRadius + 4, -kRadius + 4), m_label);
    }

    static constexpr double kRadius = 20;

private:
    QString m_label;
};

} // namespace

QuantityLayerItem::QuantityLayerItem(const PressureMap& layer, MapQuantity quantity,
                                     const QTransform& toScene)
    : m_layer(layer)
    , m_quantity(quantity)
    , m_cellsToScene(layerToMapTransform(layer.grid) * toScene)
    , m_toScene(toScene)
    , m_image(renderQuantityLayer(layer.grid, 1.0)) {
    setZValue(1); // over the grid, under the annotations
    m_legend = new LegendItem(layer.grid, quantity, this);
    m_legend->setPos(m_cellsToScene.mapRect(QRectF(0, 0, layer.grid.width, layer.grid.height)).topLeft());
    for (std::size_t k = 0; k < layer.candidates.size(); ++k) {
        auto* marker = new CandidateItem(int(k + 1), this);
        marker->setPos(m_toScene.map(QPointF(layer.candidates[k].x, layer.candidates[k].y)));
    }
}

void QuantityLayerItem::setLayerOpacity(double opacity) {
    m_opacity = std::clamp(opacity, 0.0, 1.0);
    update();
}

QRectF QuantityLayerItem::boundingRect() const {
    return m_cellsToScene.mapRect(QRectF(0, 0, m_layer.grid.width, m_layer.grid.height));
}

void QuantityLayerItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    painter->save();
    painter->setOpacity(m_opacity);
    painter->setTransform(m_cellsToScene, true);
    painter->drawImage(QPointF(0, 0), m_image);
    painter->restore();
}

} // namespace waymark
