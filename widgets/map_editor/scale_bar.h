#pragma once

#include <QFont>
#include <QLineF>
#include <QRectF>
#include <QString>

class QPainter;

namespace waymark {

/// The map view's scale bar: a round length (1, 2 or 5 × 10ⁿ m) about a fifth of the view wide, its
/// label beside it, on a light box in the lower left corner. Every size comes from the label font's
/// metrics, so the box holds its label at any length and in any font the user has set.
struct ScaleBar {
    double metres = 0;
    QString label;         ///< "10 m", "50 cm"
    QLineF bar;            ///< view pixels
    QPointF labelBaseline; ///< where the label's text starts
    QRectF box;            ///< the light background, holding the bar, its end ticks and the label
    QFont font;
};

/// The bar for a view `viewWidth` × `viewHeight` pixels at `metresPerPixel`, labelled in `font`.
ScaleBar layoutScaleBar(double metresPerPixel, int viewWidth, int viewHeight, const QFont& font);
void paintScaleBar(QPainter& painter, const ScaleBar& bar);

} // namespace waymark
