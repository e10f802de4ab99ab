#include "doorplate_sheet.h"

#include <QPdfWriter>
#include <QSaveFile>

#include <cmath>

namespace waymark {

namespace {

constexpr double kMarkOffsetMm = 1.5; // crop marks start this far from the plate's corner
constexpr double kMarkLengthMm = 4.0;

struct Fit {
    int columns = 0;
    int rows = 0;
};

Fit fit(const QSizeF& usable, const QSizeF& plate) {
    const auto count = [](double room, double size) {
        return room < size ? 0 : 1 + int(std::floor((room - size) / (size + kSheetGapMm) + 1e-9));
    };
    return {count(usable.width(), plate.width()), count(usable.height(), plate.height())};
}

void paintCropMarks(QPainter& painter, const QRectF& plate) {
    painter.save();
    painter.setPen(QPen(Qt::black, 0.15)); // 0.15 mm hairline
    const double o = kMarkOffsetMm, l = kMarkLengthMm;
    for (const QPointF& corner :
         {plate.topLeft(), plate.topRight(), plate.bottomLeft(), plate.bottomRight()}) {
        const double sx = corner.x() == plate.left() ? -1.0 : 1.0;
        const double sy = corner.y() == plate.top() ? -1.0 : 1.0;
        painter.drawLine(QPointF(corner.x() + sx * o, corner.y()),
                         QPointF(corner.x() + sx * (o + l), corner.y()));
        painter.drawLine(QPointF(corner.x(), corner.y() + sy * o),
                         QPointF(corner.x(), corner.y() + sy * (o + l)));
    }
    painter.restore();
}

template <class Paint>
Status writePdf(const QString& path, const QPageLayout& layout, double dpi, const QString& title,
                Paint paint) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return Error::io(path, QStringLiteral("cannot write: %1").arg(file.errorString()));
    {
        QPdfWriter writer(&file);
        writer.setCreator(QStringLiteral("Waymark %1").arg(QStringLiteral(WAYMARK_VERSION)));
        writer.setTitle(title);
        writer.setResolution(int(std::lround(dpi)));
        writer.setPageLayout(layout);
        QPainter painter(&writer);
        painter.setTransform(millimetresToDevice(writer));
        paint(writer, painter);
    }
    if (!file.commit())
        return Error::io(path, QStringLiteral("cannot write: %1").arg(file.errorString()));
    return std::nullopt;
}

} // namespace

QString toString(Paper paper) {
    return paper == Paper::A4 ? QStringLiteral("a4") : QStringLiteral("letter");
}

std::optional<Paper> paperFromString(const QString& text) {
    for (Paper p : {Paper::A4, Paper::Letter})
        if (text.compare(toString(p), Qt::CaseInsensitive) == 0)
            return p;
    return std::nullopt;
}

QPageSize pageSize(Paper paper) {
    return QPageSize(paper == Paper::A4 ? QPageSize::A4 : QPageSize::Letter);
}

QPointF SheetLayout::slotMm(int i) const {
    const int slot = perPage > 0 ? i % perPage : 0;
    return firstMm + QPointF((slot % columns) * (plateMm.width() + gapMm),
                             (slot / columns) * (plateMm.height() + gapMm));
}

Result<SheetLayout> sheetLayout(const QSizeF& plateMm, Paper paper, int maxPerPage) {
    const QSizeF portrait = pageSize(paper).size(QPageSize::Millimeter);
    SheetLayout best;
    for (bool landscape : {false, true}) {
        const QSizeF page = landscape ? portrait.transposed() : portrait;
        const QSizeF usable = page - QSizeF(2 * kSheetMarginMm, 2 * kSheetMarginMm);
        const Fit f = fit(usable, plateMm);
        if (f.columns * f.rows > best.columns * best.rows) {
            best.landscape = landscape;
            best.pageMm = page;
            best.columns = f.columns;
            best.rows = f.rows;
        }
    }
    if (best.columns * best.rows == 0)
        return Error{
            {},
            {},
            QStringLiteral("a %1 × %2 mm plate does not fit on %3 paper (%4 × %5 mm less %6 mm margins), "
                           "upright or turned")
                .arg(plateMm.width(), 0, 'f', 1)
                .arg(plateMm.height(), 0, 'f', 1)
                .arg(paper == Paper::A4 ? QStringLiteral("A4") : QStringLiteral("Letter"))
                .arg(portrait.width(), 0, 'f', 1)
                .arg(portrait.height(), 0, 'f', 1)
                .arg(kSheetMarginMm),
            {}};
    best.paper = paper;
    best.plateMm = plateMm;
    best.gapMm = kSheetGapMm;
    best.perPage = best.columns * best.rows;
    if (maxPerPage > 0 && maxPerPage < best.perPage) {
        best.perPage = maxPerPage;
        best.rows = (maxPerPage + best.columns - 1) / best.columns;
    }
    const QSizeF grid(best.columns * plateMm.width() + (best.columns - 1) * kSheetGapMm,
                      best.rows * plateMm.height() + (best.rows - 1) * kSheetGapMm);
    best.firstMm =
        QPointF((best.pageMm.width() - grid.width()) / 2, (best.pageMm.height() - grid.height()) / 2);
    return best;
}

void paintSheet(QPainter& painter, const SheetLayout& layout, const std::vector<const Doorplate*>& plates,
                const PlateRenderOptions& options) {
    for (int i = 0; i < int(plates.size()) && i < layout.perPage; ++i) {
        if (!plates[std::size_t(i)])
            continue;
        const QPointF at = layout.slotMm(i);
        paintPlate(painter, *plates[std::size_t(i)], at, options);
        paintCropMarks(painter, QRectF(at, layout.plateMm));
    }
}

Status writePlatePdf(const QString& path, const Doorplate& plate, double dpi) {
    const QPageLayout layout(QPageSize(plate.sizeMm, QPageSize::Millimeter, QString(), QPageSize::ExactMatch),
                             QPageLayout::Portrait, QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter);
    return writePdf(path, layout, dpi, plate.label,
                    [&](QPdfWriter&, QPainter& painter) { paintPlate(painter, plate, QPointF(0, 0)); });
}

Status writeDoorplatePdf(const QString& path, const std::vector<const Doorplate*>& plates,
                         const SheetLayout& layout, double dpi, const QString& title) {
    const QPageLayout page(pageSize(layout.paper),
                           layout.landscape ? QPageLayout::Landscape : QPageLayout::Portrait,
                           QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter);
    return writePdf(path, page, dpi, title, [&](QPdfWriter& writer, QPainter& painter) {
        for (int p = 0; p < layout.pageCount(int(plates.size())); ++p) {
            if (p > 0)
                writer.newPage();
            const auto first = plates.begin() + std::ptrdiff_t(p) * layout.perPage;
            const auto last =
                plates.begin() + std::min<std::ptrdiff_t>(std::ptrdiff_t(plates.size()),
                                                          std::ptrdiff_t(p + 1) * layout.perPage);
            paintSheet(painter, layout, std::vector<const Doorplate*>(first, last));
        }
    });
}

} // namespace waymark
