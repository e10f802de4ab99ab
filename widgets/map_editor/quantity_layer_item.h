#pragma once

#include "model/pressure_map.h"

#include <QGraphicsItem>
#include <QImage>

namespace waymark {

/// A pressure or temperature map (thesis §4.5) drawn over the grid of a map scene: the layer's cells in
/// viridis at an opacity, and, at their size on screen, the elevator candidates as rings and a legend.
/// Scene units are the map's cells (y down); `toScene` takes map-frame metres there.
class QuantityLayerItem : public QGraphicsItem {
public:
    QuantityLayerItem(const PressureMap& layer, MapQuantity quantity, const QTransform& toScene);

    const PressureMap& layer() const { return m_layer; }
    MapQuantity quantity() const { return m_quantity; }
    /// Of the cells only (the candidates and the legend stay opaque), 0–1.
    void setLayerOpacity(double opacity);
    double layerOpacity() const { return m_opacity; }

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    PressureMap m_layer;
    MapQuantity m_quantity;
    QTransform m_cellsToScene; ///< layer pixel -> scene
    QTransform m_toScene;
    QImage m_image;
    double m_opacity = 0.8;
    QGraphicsItem* m_legend = nullptr;
};

} // namespace waymark
