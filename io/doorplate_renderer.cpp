#include "doorplate_renderer.h"

#include <QFont>
#include <QFontMetricsF>
#include <QSaveFile>
#include <QSvgGenerator>

#include <cmath>

namespace waymark {

namespace {

const QColor kProblem(0xc0, 0x10, 0x10);

/// Draws text at a baseline given in millimetres, in the text units plateFont is sized in.
void drawPlateText(QPainter& painter, const QPointF& baselineMm, const QString& text, const QFont& font) {
    painter.save();
    painter.translate(baselineMm);
    painter.scale(1.0 / kTextUnitsPerMm, 1.0 / kTextUnitsPerMm);
    painter.setFont(font);
    painter.drawText(QPointF(0, 0), text);
    painter.restore();
}

void paintProblem(QPainter& painter, const Doorplate& plate, const QRectF& area, const QString& title,
                  const QString& text) {
    painter.save();
    painter.setPen(QPen(kProblem, 0.6));
    painter.setBrush(QColor(0xc0, 0x10, 0x10, 28));
    painter.drawRect(area);
    painter.setPen(kProblem);
    const double pt = std::clamp(area.width() / 12.0 * 72.0 / 25.4, 5.0, 10.0);
    const QRectF inner = area.adjusted(1, 1, -1, -1);
    painter.translate(inner.topLeft());
    painter.scale(1.0 / kTextUnitsPerMm, 1.0 / kTextUnitsPerMm);
    painter.setFont(plateFont(
        plate.texts.empty() ? QStringLiteral("DejaVu Sans") : plate.texts.front().family, pt, true));
    painter.drawText(QRectF(QPointF(0, 0), inner.size() * kTextUnitsPerMm),
                     Qt::AlignCenter | Qt::TextWordWrap, title + QLatin1Char('\n') + text);
    painter.restore();
}

} // namespace

QTransform millimetresToDevice(const QPaintDevice& device) {
    return QTransform::fromScale(device.logicalDpiX() / 25.4, device.logicalDpiY() / 25.4);
}

void paintCode(QPainter& painter, const SymbolMatrix& symbol, const QRectF& rectMm, const QColor& ink) {
    if (symbol.isNull())
        return;
    const QTransform toDevice = painter.deviceTransform();
    painter.save();
    painter.setPen(Qt::NoPen);
    painter.setRenderHint(QPainter::Antialiasing, false);
    if (toDevice.type() > QTransform::TxScale) {
        const double mw = rectMm.width() / symbol.cols, mh = rectMm.height() / symbol.rows;
        for (int r = 0; r < symbol.rows; ++r)
            for (int c = 0; c < symbol.cols; ++c)
                if (symbol.dark(r, c))
                    painter.fillRect(QRectF(rectMm.left() + c * mw, rectMm.top() + r * mh, mw, mh), ink);
        painter.restore();
        return;
    }
    const QPointF tl = toDevice.map(rectMm.topLeft());
    const QPointF br = toDevice.map(rectMm.bottomRight());
    const long x0 = std::lround(tl.x()), y0 = std::lround(tl.y());
    const long width = std::lround(br.x() - tl.x()), height = std::lround(br.y() - tl.y());
    auto edgeX = [&](int i) { return double(x0 + (width * i + symbol.cols / 2) / symbol.cols); };
    auto edgeY = [&](int i) { return double(y0 + (height * i + symbol.rows / 2) / symbol.rows); };
    // Device rectangles with whole-pixel edges, drawn through the inverse of the painter's own transform
    // (which may hold a widget's offset in its window), so they land on exactly those pixels.
    const QTransform toLogical = toDevice.inverted();
    for (int r = 0; r < symbol.rows; ++r) {
        const double top = edgeY(r), bottom = edgeY(r + 1);
        for (int c = 0; c < symbol.cols;) {
            if (!symbol.dark(r, c)) {
                ++c;
                continue;
            }
            const int start = c;
            while (c < symbol.cols && symbol.dark(r, c))
                ++c;
            painter.fillRect(toLogical.mapRect(QRectF(QPointF(edgeX(start), top), QPointF(edgeX(c), bottom))),
                             ink);
        }
    }
    painter.restore();
}

void paintPlate(QPainter& painter, const Doorplate& plate, const QPointF& topLeftMm,
                const PlateRenderOptions& options) {
    painter.save();
    painter.translate(topLeftMm);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::TextAntialiasing);
    const QRectF sheet(QPointF(0, 0), plate.sizeMm);
    painter.fillRect(sheet, Qt::white);
    if (!plate.headerMm.isEmpty())
        painter.fillRect(plate.headerMm, QColor(plate.accentColor));
    if (plate.logo)
        plate.logo->paint(painter, plate.logoMm);

    for (const PlateText& text : plate.texts) {
        painter.setPen(QColor(text.color));
        drawPlateText(painter, text.baselineMm, text.text, plateFont(text.family, text.pt, text.bold));
    }

    if (options.showQuietZone && !plate.symbol.isNull()) {
        painter.fillRect(plate.quietZoneMm(), QColor(0x2e, 0x86, 0xde, 40));
        painter.fillRect(plate.codeMm, Qt::white);
    }
    paintCode(painter, plate.symbol, plate.codeMm);

    if (options.markProblems) {
        if (!plate.errors.isEmpty()) {
            const QRectF area = plate.symbol.isNull()
                                    ? QRectF(plate.sizeMm.width() * 0.55, plate.sizeMm.height() * 0.3,
                                             plate.sizeMm.width() * 0.4, plate.sizeMm.height() * 0.5)
                                    : plate.quietZoneMm();
            paintProblem(painter, plate, area, QStringLiteral("CANNOT BE PRINTED"),
                         plate.errors.join(QLatin1Char('\n')));
        } else if (plate.verification.status == PlateVerification::Status::Failed) {
            painter.save();
            painter.setPen(QPen(kProblem, 0.8));
            painter.setBrush(Qt::NoBrush);
            painter.drawRect(plate.quietZoneMm());
            const QFont font = plateFont(
                plate.texts.empty() ? QStringLiteral("DejaVu Sans") : plate.texts.front().family, 7.0, true);
            const QString text = QStringLiteral("CODE FAILED VERIFICATION");
            const double w = QFontMetricsF(font).horizontalAdvance(text) / kTextUnitsPerMm;
            drawPlateText(painter,
                          QPointF(plate.quietZoneMm().center().x() - w / 2, plate.quietZoneMm().top() - 1.0),
                          text, font);
            painter.restore();
        }
    }
    if (options.outline) {
        painter.setPen(QPen(QColor(0x9a, 0x9a, 0x9a), 0.0));
        painter.setBrush(Qt::NoBrush);
        painter.drawRect(sheet);
    }
    painter.restore();
}

QImage renderPlateImage(const Doorplate& plate, double dpi, const PlateRenderOptions& options) {
    const int w = int(std::ceil(plate.sizeMm.width() * dpi / 25.4));
    const int h = int(std::ceil(plate.sizeMm.height() * dpi / 25.4));
    QImage image(std::max(w, 1), std::max(h, 1), QImage::Format_RGB32);
    image.setDotsPerMeterX(int(std::lround(dpi / 0.0254)));
    image.setDotsPerMeterY(int(std::lround(dpi / 0.0254)));
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setTransform(QTransform::fromScale(dpi / 25.4, dpi / 25.4));
    paintPlate(painter, plate, QPointF(0, 0), options);
    return image;
}

QImage renderPlateRegion(const Doorplate& plate, const QRectF& regionMm, double dpi) {
    const double scale = dpi / 25.4;
    const int w = int(std::ceil(regionMm.width() * scale));
    const int h = int(std::ceil(regionMm.height() * scale));
    QImage image(std::max(w, 1), std::max(h, 1), QImage::Format_RGB32);
    image.setDotsPerMeterX(int(std::lround(dpi / 0.0254)));
    image.setDotsPerMeterY(int(std::lround(dpi / 0.0254)));
    image.fill(Qt::white);
    {
        QPainter painter(&image);
        painter.setTransform(QTransform::fromScale(scale, scale));
        PlateRenderOptions bare;
        bare.markProblems = false;
        paintPlate(painter, plate, -regionMm.topLeft(), bare);
    }
    return image.convertToFormat(QImage::Format_Grayscale8);
}

Status writePlatePng(const QString& path, const Doorplate& plate, double dpi) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly) || !renderPlateImage(plate, dpi).save(&file, "PNG") ||
        !file.commit())
        return Error::io(path, QStringLiteral("cannot write: %1").arg(file.errorString()));
    return std::nullopt;
}

Status writePlateSvg(const QString& path, const Doorplate& plate, double dpi) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return Error::io(path, QStringLiteral("cannot write: %1").arg(file.errorString()));
    {
        QSvgGenerator svg;
        svg.setOutputDevice(&file);
        svg.setResolution(int(std::lround(dpi)));
        const QSizeF px = plate.sizeMm * (dpi / 25.4);
        svg.setSize(px.toSize());
        svg.setViewBox(QRectF(QPointF(0, 0), px));
        svg.setTitle(plate.label);
        svg.setDescription(QStringLiteral("Waymark: %1").arg(plate.symbol.description));
        QPainter painter(&svg);
        painter.setTransform(millimetresToDevice(svg));
        paintPlate(painter, plate, QPointF(0, 0));
    }
    if (!file.commit())
        return Error::io(path, QStringLiteral("cannot write: %1").arg(file.errorString()));
    return std::nullopt;
}

} // namespace waymark
