#include "robot_layer_item.h"

#include <QFont>
#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <cmath>

namespace waymark {

QColor robotColor(RobotLook look) {
    switch (look) {
    case RobotLook::Normal:
        return QColor(20, 140, 70);
    case RobotLook::Stale:
        return QColor(150, 150, 150);
    case RobotLook::Lost:
    case RobotLook::Offline:
        return QColor(110, 110, 110);
    case RobotLook::Fatal:
        return QColor(220, 30, 30);
    }
    return Qt::black;
}

RobotLayerItem::RobotLayerItem(QTransform toScene, double originYaw, QRectF bounds, QGraphicsItem* parent)
    : QGraphicsItem(parent)
    , m_toScene(toScene)
    , m_originYaw(originYaw)
    , m_bounds(bounds) {
    setZValue(30);
    setAcceptedMouseButtons(Qt::NoButton);
    m_font = QFont(QStringLiteral("DejaVu Sans"));
    m_font.setPixelSize(11);
    m_font.setBold(true);
}

const QStaticText& RobotLayerItem::labelText(const RobotMarker& robot) {
    auto label = m_labels.find(robot.id);
    if (label == m_labels.end() || label->text() != robot.label) {
        label = m_labels.insert(robot.id, QStaticText(robot.label));
        label->prepare(QTransform(), m_font);
    }
    return *label;
}

QSizeF RobotLayerItem::labelSize(const RobotMarker& robot) {
    return labelText(robot).size() + QSizeF(6, 2);
}

void RobotLayerItem::setLabelSides(QHash<QString, std::optional<LabelSide>> sides) {
    if (sides == m_labelSides)
        return;
    m_labelSides = std::move(sides);
    update();
}

std::optional<LabelSide> RobotLayerItem::labelSide(const QString& id) const {
    return m_labelSides.value(id, kPreferredLabelSide);
}

std::optional<QRectF> RobotLayerItem::labelRect(const QString& id) {
    const RobotMarker* r = robot(id);
    const auto side = labelSide(id);
    if (!r || !side)
        return std::nullopt;
    return labelBox(QPointF(0, 0), labelSize(*r), kLabelClearance, *side);
}

void RobotLayerItem::setRobots(std::vector<RobotMarker> robots) {
    m_robots = std::move(robots);
    update();
}

const RobotMarker* RobotLayerItem::robot(const QString& id) const {
    for (const RobotMarker& r : m_robots)
        if (r.id == id)
            return &r;
    return nullptr;
}

void RobotLayerItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*) {
    if (m_robots.empty())
        return;
    const QTransform toDevice = m_toScene * painter->worldTransform();
    const QRectF view = painter->worldTransform().mapRect(option->exposedRect).adjusted(-40, -40, 40, 40);
    const bool crowded = m_robots.size() > std::size_t(kMaxLabelledRobots);
    painter->save();
    painter->resetTransform();
    painter->setRenderHint(QPainter::Antialiasing, !crowded);

    // Trails first, under every body.
    const std::size_t trailPoints = trailPointsDrawn(m_robots.size());
    for (const RobotMarker& r : m_robots) {
        if (r.trail.size() < 2)
            continue;
        QColor c = robotColor(r.look);
        c.setAlpha(130);
        // A crowd gets one-pixel trails: the raster engine draws those without stroking.
        painter->setPen(QPen(c, crowded ? 1.0 : 2.0));
        QPolygonF line;
        line.reserve(int(std::min(r.trail.size(), trailPoints)));
        for (std::size_t i = r.trail.size() > trailPoints ? r.trail.size() - trailPoints : 0;
             i < r.trail.size(); ++i)
            line << toDevice.map(QPointF(r.trail[i].x, r.trail[i].y));
        if (line.boundingRect().intersects(view))
            painter->drawPolyline(line);
    }

    // Bodies from sprites: stroking a thousand outlines a frame costs more than the rest of the frame.
    painter->setFont(m_font);
    const qreal dpr = painter->device() ? painter->device()->devicePixelRatioF() : 1.0;
    int labelled = 0;
    for (const RobotMarker& r : m_robots) {
        const QPointF at = toDevice.map(QPointF(r.pose.x, r.pose.y));
        if (!view.contains(at))
            continue;
        const double heading = r.pose.theta - m_originYaw; // counter-clockwise on screen
        const int bucket = int(std::lround(heading / (2 * std::numbers::pi) * kHeadings)) % kHeadings;
        const QPixmap& body = bodySprite(r.look, bucket < 0 ? bucket + kHeadings : bucket, dpr);
        const QSizeF size = body.deviceIndependentSize();
        painter->drawPixmap(at - QPointF(size.width() / 2, size.height() / 2), body);
        const QColor colour = robotColor(r.look);
        if (crowded && ++labelled > kMaxLabelledRobots)
            continue;
        const auto side = labelSide(r.id);
        if (!side)
            continue;
        const QStaticText& label = labelText(r);
        const QRectF box = labelBox(at, label.size() + QSizeF(6, 2), kLabelClearance, *side);
        painter->setPen(Qt::NoPen);
        painter->setBrush(QColor(255, 255, 255, 215));
        painter->drawRoundedRect(box, 3, 3);
        painter->setPen(colour.darker(130));
        painter->drawStaticText(box.topLeft() + QPointF(3, 1), label);
    }
    painter->restore();
}

const QPixmap& RobotLayerItem::bodySprite(RobotLook look, int bucket, qreal devicePixelRatio) {
    const quint64 key =
        (quint64(std::lround(devicePixelRatio * 100)) << 16) | (quint64(look) << 8) | quint64(bucket);
    auto it = m_sprites.find(key);
    if (it != m_sprites.end())
        return *it;
    // A round body with a pointed nose, the shape of a small AMR from above; a dashed ring when stale.
    constexpr int kSide = 40;
    QPixmap sprite(QSize(kSide, kSide) * devicePixelRatio);
    sprite.setDevicePixelRatio(devicePixelRatio);
    sprite.fill(Qt::transparent);
    QPainter p(&sprite);
    p.setRenderHint(QPainter::Antialiasing);
    p.translate(kSide / 2.0, kSide / 2.0);
    const double heading = bucket * 2 * std::numbers::pi / kHeadings;
    const double c = std::cos(heading), s = -std::sin(heading); // screen y points down
    const auto rotate = [&](double x, double y) { return QPointF(c * x - s * y, s * x + c * y); };
    const QColor colour = robotColor(look);
    p.setPen(QPen(Qt::white, 1.5));
    p.setBrush(colour);
    p.drawEllipse(QPointF(), 10, 10);
    p.drawPolygon(QPolygonF{rotate(17, 0), rotate(6, -6), rotate(6, 6)});
    if (look == RobotLook::Stale || look == RobotLook::Lost || look == RobotLook::Offline) {
        p.setPen(QPen(colour, 1.5, Qt::DashLine));
        p.setBrush(Qt::NoBrush);
        p.drawEllipse(QPointF(), 15, 15);
    }
    p.end();
    return *m_sprites.insert(key, sprite);
}

} // namespace waymark
