#include "annotation_item.h"

#include "io/map_image_renderer.h"

#include <QFont>
#include <QPainter>

#include <cmath>

namespace waymark {

namespace {
constexpr double kMarkerRadiusPx = 16.0;
} // namespace

AnnotationItem::AnnotationItem(ObjectRef ref, QGraphicsItem* parent)
    : QGraphicsItem(parent)
    , m_ref(std::move(ref)) {
    setFlag(ItemIgnoresTransformations);
    setZValue(10);
    // Markers are drawn once into a pixmap and blitted on every frame after that.
    setCacheMode(DeviceCoordinateCache);
}

void AnnotationItem::setCompact(bool compact) {
    if (compact == m_compact)
        return;
    m_compact = compact; // the bounds hold the label either way: no scene index update for a crowd
    update();
}

void AnnotationItem::setLabelSide(std::optional<LabelSide> side) {
    if (side == m_labelSide)
        return;
    prepareGeometryChange();
    m_labelSide = side;
    updateGeometry();
    update();
}

std::optional<QRectF> AnnotationItem::labelRect() const {
    // The selection always shows its label, until the view finds it a better side.
    const auto side = m_labelSide     ? m_labelSide
                      : m_highlighted ? std::optional(preferredLabelSide())
                                      : std::nullopt;
    if ((m_compact && !m_highlighted) || !side || m_labelSize.isEmpty())
        return std::nullopt;
    return labelBox(QPointF(0, 0), m_labelSize, labelClearance(), *side);
}

void AnnotationItem::setHeading(double radians) {
    if (radians == m_heading)
        return;
    prepareGeometryChange();
    m_heading = radians;
    updateGeometry();
    update(); // also refreshes the cached pixmap
}

void AnnotationItem::setLabel(const QString& label) {
    if (label == m_label)
        return;
    prepareGeometryChange();
    m_label = label;
    updateGeometry();
    update();
}

void AnnotationItem::setHighlighted(bool highlighted) {
    if (highlighted == m_highlighted)
        return;
    m_highlighted = highlighted;
    setZValue(highlighted ? 20 : 10);
    update();
}

void AnnotationItem::setWarning(const QString& warning) {
    if (warning == m_warning)
        return;
    m_warning = warning;
    setToolTip(warning);
    update();
}

QPointF AnnotationItem::handleOffset() const {
    return {kHandleDistancePx * std::cos(m_heading), -kHandleDistancePx * std::sin(m_heading)};
}

void AnnotationItem::updateGeometry() {
    const QString text = markerLabel();
    m_labelSize = text.isEmpty() ? QSizeF() : markerLabelBox(text).size();
    const double r = kHandleDistancePx + kHandleRadiusPx + 2;
    m_bounds = QRectF(-r, -r, 2 * r, 2 * r);
    // Where the label is or, hidden, where it shows when selected: compact or not, highlighted or not.
    if (!m_labelSize.isEmpty())
        m_bounds = m_bounds.united(
            labelBox(QPointF(0, 0), m_labelSize, labelClearance(), m_labelSide.value_or(preferredLabelSide()))
                .adjusted(-1, -1, 1, 1));
}

QRectF AnnotationItem::boundingRect() const {
    return m_bounds;
}

QPainterPath AnnotationItem::shape() const {
    QPainterPath path;
    path.addEllipse(QPointF(0, 0), kMarkerRadiusPx, kMarkerRadiusPx);
    if (m_highlighted)
        path.addEllipse(handleOffset(), kHandleRadiusPx + 3, kHandleRadiusPx + 3);
    return path;
}

void AnnotationItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) {
    painter->setRenderHint(QPainter::Antialiasing);
    if (m_compact && !m_highlighted) {
        const QColor colour = m_ref.kind == ObjectKind::Poi ? QColor(0, 122, 204) : QColor(230, 120, 0);
        painter->setPen(QPen(colour, 2));
        painter->drawLine(QPointF(0, 0), QPointF(9 * std::cos(m_heading), -9 * std::sin(m_heading)));
        painter->setPen(QPen(Qt::white, 1));
        painter->setBrush(m_warning.isEmpty() ? colour : QColor(220, 40, 30));
        painter->drawEllipse(QPointF(0, 0), 4, 4);
        return;
    }
    if (m_highlighted) {
        painter->setPen(QPen(QColor(255, 170, 0), 2.5));
        painter->setBrush(QColor(255, 200, 0, 60));
        painter->drawEllipse(QPointF(0, 0), kMarkerRadiusPx, kMarkerRadiusPx);
    }
    paintMarker(painter);
    if (const auto box = labelRect())
        drawMarkerLabel(*painter, *box, markerLabel(), labelColor());
    if (m_highlighted) {
        const QPointF handle = handleOffset();
        painter->setPen(QPen(QColor(255, 170, 0), 1.5, Qt::DashLine));
        painter->drawLine(QPointF(0, 0), handle);
        painter->setPen(QPen(Qt::white, 1.5));
        painter->setBrush(QColor(255, 140, 0));
        painter->drawEllipse(handle, kHandleRadiusPx, kHandleRadiusPx);
    }
    if (!m_warning.isEmpty()) {
        QPolygonF triangle{QPointF(-20, -6), QPointF(-28, 8), QPointF(-12, 8)};
        painter->setPen(QPen(Qt::white, 1));
        painter->setBrush(QColor(220, 40, 30));
        painter->drawPolygon(triangle);
        painter->setPen(Qt::white);
        QFont font(QStringLiteral("DejaVu Sans"));
        font.setPixelSize(10);
        font.setBold(true);
        painter->setFont(font);
        painter->drawText(QRectF(-28, -4, 16, 12), Qt::AlignCenter, QStringLiteral("!"));
    }
}

PoiItem::PoiItem(const QString& poiId, QGraphicsItem* parent)
    : AnnotationItem({ObjectKind::Poi, poiId}, parent) {
    setLabelSide(preferredLabelSide());
}

void PoiItem::paintMarker(QPainter* painter) const {
    drawPoiSymbol(*painter, QPointF(0, 0), heading());
}

QColor PoiItem::labelColor() const {
    return kPoiLabelColor;
}

SwitchingNodeItem::SwitchingNodeItem(const QString& nodeId, QGraphicsItem* parent)
    : AnnotationItem({ObjectKind::SwitchingNode, nodeId}, parent) {
    setLabelSide(preferredLabelSide());
}

void SwitchingNodeItem::setTagId(int tagId) {
    if (tagId == m_tagId)
        return;
    prepareGeometryChange();
    m_tagId = tagId;
    updateGeometry();
    update();
}

QString SwitchingNodeItem::markerLabel() const {
    return QStringLiteral("tag %1").arg(m_tagId);
}

void SwitchingNodeItem::paintMarker(QPainter* painter) const {
    drawSwitchingNodeSymbol(*painter, QPointF(0, 0), heading());
}

QColor SwitchingNodeItem::labelColor() const {
    return kSwitchingNodeLabelColor;
}

} // namespace waymark
