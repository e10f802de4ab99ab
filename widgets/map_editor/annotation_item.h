#pragma once

#include "label_placement.h"
#include "selection_model.h"

#include <QGraphicsItem>

#include <optional>

namespace waymark {

/// A POI or a switching node placement drawn on the map view. It keeps a constant size on screen
/// (ItemIgnoresTransformations: local units are device pixels) and shows the same marker as the exported
/// images. Items never edit the document; tools move them for previews and then push commands, and the
/// scene sets them back from the document on every change.
class AnnotationItem : public QGraphicsItem {
public:
    static constexpr double kHandleDistancePx = 34.0;
    static constexpr double kHandleRadiusPx = 5.0;

    explicit AnnotationItem(ObjectRef ref, QGraphicsItem* parent = nullptr);

    const ObjectRef& ref() const { return m_ref; }

    /// Heading on screen, radians counter-clockwise (the map heading minus the grid's origin yaw).
    void setHeading(double radians);
    double heading() const { return m_heading; }
    void setLabel(const QString& label);
    const QString& label() const { return m_label; }
    void setHighlighted(bool highlighted);
    bool isHighlighted() const { return m_highlighted; }
    /// A warning shown as a marker with a tooltip; empty for none.
    void setWarning(const QString& warning);
    const QString& warning() const { return m_warning; }

    /// Compact items draw a small dot with a heading tick and no label: used when so many annotations are
    /// in view that labels would only cover each other (and cost frame time).
    void setCompact(bool compact);
    bool isCompact() const { return m_compact; }

    /// The label's text, its box's size, how far it keeps from the marker and the side it prefers.
    QString labelText() const { return markerLabel(); }
    QSizeF labelSize() const { return m_labelSize; }
    virtual double labelClearance() const = 0;
    virtual LabelSide preferredLabelSide() const = 0;
    /// Puts the label on a side of the marker (the view lays labels out so that none covers another), or
    /// hides it (nullopt).
    void setLabelSide(std::optional<LabelSide> side);
    std::optional<LabelSide> labelSide() const { return m_labelSide; }
    /// The label's box as drawn, item (device pixel) coordinates; nullopt when none is drawn.
    std::optional<QRectF> labelRect() const;

    /// Where the heading handle is, in item (device pixel) coordinates.
    QPointF handleOffset() const;

    QRectF boundingRect() const override;
    QPainterPath shape() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

protected:
    virtual void paintMarker(QPainter* painter) const = 0;
    virtual QString markerLabel() const = 0;
    virtual QColor labelColor() const = 0;
    /// Recomputes the bounds from the label; subclasses call it once constructed and on label changes.
    void updateGeometry();

private:
    ObjectRef m_ref;
    double m_heading = 0.0;
    QString m_label;
    bool m_highlighted = false;
    bool m_compact = false;
    std::optional<LabelSide> m_labelSide;
    QString m_warning;
    QSizeF m_labelSize;
    QRectF m_bounds;
};

class PoiItem : public AnnotationItem {
public:
    explicit PoiItem(const QString& poiId, QGraphicsItem* parent = nullptr);
    double labelClearance() const override { return 7.0; }
    LabelSide preferredLabelSide() const override { return LabelSide::NorthEast; }

protected:
    void paintMarker(QPainter* painter) const override;
    QString markerLabel() const override { return label(); }
    QColor labelColor() const override;
};

class SwitchingNodeItem : public AnnotationItem {
public:
    explicit SwitchingNodeItem(const QString& nodeId, QGraphicsItem* parent = nullptr);
    void setTagId(int tagId);
    int tagId() const { return m_tagId; }
    double labelClearance() const override { return 9.0; }
    LabelSide preferredLabelSide() const override { return LabelSide::SouthEast; }

protected:
    void paintMarker(QPainter* painter) const override;
    QString markerLabel() const override;
    QColor labelColor() const override;

private:
    int m_tagId = 0;
};

} // namespace waymark
