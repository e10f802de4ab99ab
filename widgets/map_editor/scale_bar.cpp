#include "scale_bar.h"

#include <QFontMetricsF>
#include <QPainter>

#include <cmath>

namespace waymark {

namespace {
constexpr double kMargin = 16; ///< from the view's left and bottom edges to the box
constexpr double kPadding = 8; ///< inside the box, around the bar and the label
constexpr double kTick = 6;    ///< half the height of the end ticks
} // namespace

ScaleBar layoutScaleBar(double metresPerPixel, int viewWidth, int viewHeight, const QFont& font) {
    ScaleBar s;
    s.font = font;
    const double wanted = metresPerPixel * viewWidth / 5.0;
    const double magnitude = std::pow(10.0, std::floor(std::log10(wanted)));
    s.metres = magnitude;
    for (double step : {1.0, 2.0, 5.0, 10.0})
        if (step * magnitude <= wanted)
            s.metres = step * magnitude;
    // Centimetres below a metre: "50 cm" reads better than "0.5 m". Rounded, as 0.07 × 100 is not 7.
    s.label = s.metres >= 1.0 ? QStringLiteral("%1 m").arg(s.metres)
                              : QStringLiteral("%1 cm").arg(std::round(s.metres * 1000) / 10);
    const double px = s.metres / metresPerPixel;

    const QFontMetricsF metrics(font);
    const QRectF ink = metrics.boundingRect(s.label);
    // The label's line (ascent + descent) or the ticks, whichever is taller, sets the box's height.
    const double contentHeight = std::max(2 * kTick, metrics.height());
    const double labelWidth = std::max(ink.right(), metrics.horizontalAdvance(s.label));
    s.box = QRectF(kMargin, viewHeight - kMargin - contentHeight - 2 * kPadding,
                   kPadding + px + kPadding + labelWidth + kPadding, contentHeight + 2 * kPadding);
    const double middle = s.box.center().y();
    s.bar = QLineF(s.box.left() + kPadding, middle, s.box.left() + kPadding + px, middle);
    // The text centred on the bar: its line's middle (between ascent and descent) at the bar's height.
    s.labelBaseline = QPointF(s.bar.x2() + kPadding, middle + (metrics.ascent() - metrics.descent()) / 2);
    return s;
}

void paintScaleBar(QPainter& painter, const ScaleBar& s) {
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(255, 255, 255, 210));
    painter.drawRoundedRect(s.box, 4, 4);
    painter.setPen(QPen(Qt::black, 3));
    painter.drawLine(s.bar);
    painter.setPen(QPen(Qt::black, 1.5));
    painter.drawLine(s.bar.p1() + QPointF(0, -kTick), s.bar.p1() + QPointF(0, kTick));
    painter.drawLine(s.bar.p2() + QPointF(0, -kTick), s.bar.p2() + QPointF(0, kTick));
    painter.setFont(s.font);
    painter.drawText(s.labelBaseline, s.label);
    painter.restore();
}

} // namespace waymark
