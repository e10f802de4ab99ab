#pragma once

#include "model/geometry.h"

#include <QGraphicsItem>
#include <QHash>
#include <QStaticText>
#include <QTransform>

#include <vector>

namespace waymark {

/// How a robot on the map looks: by its state and how fresh its data is.
enum class RobotLook { Normal, Stale, Lost, Fatal, Offline };

QColor robotColor(RobotLook look);

/// What the map view needs of a live robot on the open map (map-frame pose and trail).
struct RobotMarker {
    QString id; ///< "manufacturer/serial"
    QString label;
    Pose2D pose;
    RobotLook look = RobotLook::Normal;
    std::vector<Point2D> trail;
};

/// Every live robot of the open map, drawn by one item in one pass: bodies with their heading and id at
/// a constant size on screen, trails in the map's scale; grey when their data is stale or lost, red on
/// a FATAL error. One item rather than one per robot, so that a fleet moving at 30 frames a second
/// costs one repaint and no scene-index updates.
class RobotLayerItem : public QGraphicsItem {
public:
    static constexpr int kMaxLabelledRobots = 150;
    static constexpr std::size_t kMaxTrailPoints = 120;

    /// `toScene` maps map-frame metres to scene units; `originYaw` turns map headings into scene ones.
    RobotLayerItem(QTransform toScene, double originYaw, QRectF bounds, QGraphicsItem* parent = nullptr);

    void setRobots(std::vector<RobotMarker> robots);
    const RobotMarker* robot(const QString& id) const;
    std::size_t robotCount() const { return m_robots.size(); }

    QRectF boundingRect() const override { return m_bounds; }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    QTransform m_toScene;
    double m_originYaw;
    QRectF m_bounds;
    std::vector<RobotMarker> m_robots;
    QHash<QString, QStaticText> m_labels;
};

} // namespace waymark
