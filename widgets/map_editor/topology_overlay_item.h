#pragma once

#include <QGraphicsItem>
#include <QPolygonF>

#include <vector>

namespace waymark {

/// The local topology of the open map: a path for every pair of nodes a robot can travel between, and a
/// dashed red line for pairs it cannot. Drawn under the annotations with a cosmetic pen.
class TopologyOverlayItem : public QGraphicsItem {
public:
    explicit TopologyOverlayItem(QGraphicsItem* parent = nullptr);

    void setPaths(std::vector<QPolygonF> reachable, std::vector<QLineF> unreachable);
    std::size_t pathCount() const { return m_reachable.size(); }
    std::size_t unreachableCount() const { return m_unreachable.size(); }

    QRectF boundingRect() const override { return m_bounds; }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    std::vector<QPolygonF> m_reachable;
    std::vector<QLineF> m_unreachable;
    QRectF m_bounds;
};

} // namespace waymark
