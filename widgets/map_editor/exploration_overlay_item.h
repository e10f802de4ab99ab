#pragma once

#include <QGraphicsObject>
#include <QLineF>
#include <QPolygonF>
#include <QString>

#include <vector>

namespace waymark {

/// What an exploration run found on a map, in scene coordinates: the robot's path, a ray from the
/// camera to the code for every sighting used, and each code's fused pose with its uncertainty and,
/// for a doorplate, the POI it places.
struct ExplorationOverlay {
    struct Code {
        QPointF position;
        double sceneHeading = 0.0; ///< radians, counter-clockwise on screen
        double radius = 0.0;       ///< two standard deviations, in scene units
        QString label;
        bool accepted = true;
        bool marker = false;
        bool hasPoi = false;
        QPointF poi;
    };
    QPolygonF path;
    std::vector<QLineF> rays;
    std::vector<Code> codes;
};

/// Draws an ExplorationOverlay over the map (cosmetic pens: the same on screen at every zoom).
class ExplorationOverlayItem : public QGraphicsObject {
    Q_OBJECT

public:
    explicit ExplorationOverlayItem(QGraphicsItem* parent = nullptr);

    void setOverlay(ExplorationOverlay overlay);
    const ExplorationOverlay& overlay() const { return m_overlay; }

    QRectF boundingRect() const override { return m_bounds; }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    ExplorationOverlay m_overlay;
    QRectF m_bounds;
};

} // namespace waymark
