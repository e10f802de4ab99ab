#pragma once

#include "label_placement.h"

#include "model/geometry.h"

#include <QFont>
#include <QGraphicsItem>
#include <QHash>
#include <QPixmap>
#include <QStaticText>
#include <QTransform>

#include <optional>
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
    /// How many of each robot's latest trail points are drawn in a fleet of this size (a quarter in a crowd,
    /// where a long trail is only clutter).
    static constexpr std::size_t trailPointsDrawn(std::size_t robots) {
        return robots > std::size_t(kMaxLabelledRobots) ? kMaxTrailPoints / 4 : kMaxTrailPoints;
    }
    /// Bodies are drawn from sprites rendered once per look and heading, in steps of 360° / kHeadings.
    static constexpr int kHeadings = 72;
    /// Labels keep this far (pixels) from the body's centre, beside its nose.
    static constexpr double kLabelClearance = 12.0;
    static constexpr LabelSide kPreferredLabelSide = LabelSide::SouthEast;

    /// `toScene` maps map-frame metres to scene units; `originYaw` turns map headings into scene ones.
    RobotLayerItem(QTransform toScene, double originYaw, QRectF bounds, QGraphicsItem* parent = nullptr);

    void setRobots(std::vector<RobotMarker> robots);
    const RobotMarker* robot(const QString& id) const;
    const std::vector<RobotMarker>& robots() const { return m_robots; }
    std::size_t robotCount() const { return m_robots.size(); }

    /// The size of a robot's label box (device pixels).
    QSizeF labelSize(const RobotMarker& robot);
    /// Where each robot's label goes (nullopt: hidden), as the view laid them out; robots not listed keep
    /// theirs on the preferred side.
    void setLabelSides(QHash<QString, std::optional<LabelSide>> sides);
    std::optional<LabelSide> labelSide(const QString& id) const;
    /// A robot's label box relative to its centre on screen; nullopt when it is hidden.
    std::optional<QRectF> labelRect(const QString& id);

    QRectF boundingRect() const override { return m_bounds; }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    /// The body of a robot of this look facing `bucket` × 5° on screen, centred in the pixmap.
    const QPixmap& bodySprite(RobotLook look, int bucket, qreal devicePixelRatio);
    /// The prepared text of a robot's label.
    const QStaticText& labelText(const RobotMarker& robot);

    QTransform m_toScene;
    double m_originYaw;
    QRectF m_bounds;
    std::vector<RobotMarker> m_robots;
    QFont m_font;
    QHash<QString, QStaticText> m_labels;
    QHash<QString, std::optional<LabelSide>> m_labelSides;
    QHash<quint64, QPixmap> m_sprites;
};

} // namespace waymark
