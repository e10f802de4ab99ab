#include "plate_preview.h"

#include "io/doorplate_renderer.h"

#include <QPaintEvent>
#include <QPainter>
#include <QScreen>

#include <cmath>

namespace waymark {

namespace {
constexpr int kRuler = 26;   // pixels
constexpr int kPadding = 12; // around the content
} // namespace

PlatePreview::PlatePreview(QWidget* parent)
    : QWidget(parent) {
    setBackgroundRole(QPalette::Dark);
    setAutoFillBackground(true);
}

void PlatePreview::showPlate(const Doorplate& plate) {
    m_mode = Mode::Plate;
    m_plates = {plate};
    contentChanged();
}

void PlatePreview::showSheet(const SheetLayout& layout, const std::vector<const Doorplate*>& plates) {
    m_mode = Mode::Sheet;
    m_layout = layout;
    m_plates.clear();
    for (const Doorplate* p : plates)
        m_plates.push_back(p ? *p : Doorplate{});
    contentChanged();
}

void PlatePreview::clear(const QString& message) {
    m_mode = Mode::Empty;
    m_plates.clear();
    m_message = message;
    contentChanged();
}

void PlatePreview::setZoom(double zoom) {
    m_zoom = std::clamp(zoom, 0.1, 8.0);
    contentChanged();
}

void PlatePreview::setShowQuietZone(bool show) {
    m_showQuietZone = show;
    update();
}

double PlatePreview::pixelsPerMm() const {
    const QScreen* s = screen();
    const double physical = s ? s->physicalDotsPerInchX() : 0.0;
    const double dpi = physical >= 50.0 && physical <= 400.0 ? physical : logicalDpiX();
    return dpi / 25.4;
}

QSizeF PlatePreview::contentMm() const {
    switch (m_mode) {
    case Mode::Plate:
        return m_plates.front().sizeMm;
    case Mode::Sheet:
        return m_layout.pageMm;
    case Mode::Empty:
        break;
    }
    return {};
}

QSize PlatePreview::sizeHint() const {
    const QSizeF mm = contentMm();
    if (mm.isEmpty())
        return {320, 240};
    const double s = pixelsPerMm() * m_zoom;
    return QSize(int(std::ceil(mm.width() * s)) + kRuler + 2 * kPadding,
                 int(std::ceil(mm.height() * s)) + kRuler + 2 * kPadding);
}

void PlatePreview::contentChanged() {
    updateGeometry();
    adjustSize(); // in a scroll area: the content's size at this zoom
    update();
}

void PlatePreview::paintEvent(QPaintEvent*) {
    QPainter painter(this);
    if (m_mode == Mode::Empty) {
        painter.setPen(palette().color(QPalette::BrightText));
        painter.drawText(rect(), Qt::AlignCenter | Qt::TextWordWrap, m_message);
        return;
    }
    const double s = pixelsPerMm() * m_zoom;
    const QSizeF mm = contentMm();
    const QPointF origin(kRuler + kPadding, kRuler + kPadding);

    // Rulers: a tick every millimetre (when they are at least 3 px apart), longer every 5, labelled every 10.
    painter.fillRect(QRect(0, 0, width(), kRuler), palette().color(QPalette::Window));
    painter.fillRect(QRect(0, 0, kRuler, height()), palette().color(QPalette::Window));
    painter.setPen(palette().color(QPalette::WindowText));
    QFont small = font();
    small.setPixelSize(9);
    painter.setFont(small);
    const int step = s >= 3.0 ? 1 : 5;
    for (int v = 0; v <= int(std::max(mm.width(), mm.height())); v += step) {
        const int len = v % 10 == 0 ? 10 : v % 5 == 0 ? 6 : 3;
        if (v <= mm.width()) {
            const double x = origin.x() + v * s;
            painter.drawLine(QPointF(x, kRuler - len), QPointF(x, kRuler));
            if (v % 10 == 0 && (s >= 2.0 || v % 50 == 0))
                painter.drawText(QPointF(x + 2, 10), QString::number(v));
        }
        if (v <= mm.height()) {
            const double y = origin.y() + v * s;
            painter.drawLine(QPointF(kRuler - len, y), QPointF(kRuler, y));
            if (v % 10 == 0 && (s >= 2.0 || v % 50 == 0))
                painter.drawText(QPointF(1, y - 2), QString::number(v));
        }
    }
    painter.drawText(QRect(0, 0, kRuler, kRuler), Qt::AlignCenter, QStringLiteral("mm"));

    painter.save();
    painter.translate(origin);
    painter.scale(s, s);
    painter.setClipRect(QRectF(QPointF(0, 0), mm));
    PlateRenderOptions options;
    options.showQuietZone = m_showQuietZone;
    if (m_mode == Mode::Plate) {
        options.outline = true;
        paintPlate(painter, m_plates.front(), QPointF(0, 0), options);
    } else {
        painter.fillRect(QRectF(QPointF(0, 0), mm), Qt::white);
        std::vector<const Doorplate*> slots;
        for (const Doorplate& p : m_plates)
            slots.push_back(p.symbol.isNull() && p.texts.empty() ? nullptr : &p);
        paintSheet(painter, m_layout, slots, options);
    }
    painter.restore();
}

} // namespace waymark
