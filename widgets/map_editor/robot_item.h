#pragma once

#include "model/geometry.h"

#include <QGraphicsItem>
#include <QGraphicsPathItem>

#include <vector>

namespace waymark {

/// How a robot on the map looks: by its state and how fresh its data is.
enum class RobotLook { Normal, Stale, Lost, Fatal, Offline };

/// What the map view needs of a live robot on the open map (map-frame pose and trail).
struct RobotMarker {
    QString id; ///< "manufacturer/serial"
    QString label;
    Pose2D pose;
    RobotLook look = RobotLook::Normal;
    std::vector<Point2D> trail;
};

/// A robot drawn on the map: a body with its heading and its id, constant size on screen; grey when its
/// data is stale or lost, red on a FATAL error.
class RobotItem : public QGraphicsItem {
public:
    explicit RobotItem(QString id, QGraphicsItem* parent = nullptr);

    const QString& id() const { return m_id; }
    void setMarker(const RobotMarker& marker, double sceneHeading);
    RobotLook look() const { return m_look; }

    QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    QString m_id;
    QString m_label;
    double m_heading = 0.0;
    RobotLook m_look = RobotLook::Normal;
};

QColor robotColor(RobotLook look);

} // namespace waymark
