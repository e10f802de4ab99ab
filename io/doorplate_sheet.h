#pragma once

#include "doorplate.h"
#include "doorplate_renderer.h"

#include "model/result.h"

#include <QPageSize>
#include <QPainter>
#include <QSizeF>

#include <optional>
#include <vector>

namespace waymark {

enum class Paper { A4, Letter };
QString toString(Paper paper);
std::optional<Paper> paperFromString(const QString& text);
QPageSize pageSize(Paper paper);

/// Where plates go on a page: a grid centred on the page, in the orientation that holds the most, with
/// gaps between plates for the crop marks.
struct SheetLayout {
    Paper paper = Paper::A4;
    bool landscape = false;
    QSizeF pageMm;
    QSizeF plateMm;
    int columns = 0;
    int rows = 0;
    int perPage = 0; ///< columns × rows, or fewer when asked
    QPointF firstMm; ///< the top-left corner of the first plate
    double gapMm = 0.0;

    /// The top-left corner of slot `i` (row-major) on a page.
    QPointF slotMm(int i) const;
    int pageCount(int plates) const { return perPage > 0 ? (plates + perPage - 1) / perPage : 0; }
};

constexpr double kSheetMarginMm = 10.0; ///< kept free at the paper's edge: printers cannot print there
constexpr double kSheetGapMm = 8.0;     ///< between plates, room for the crop marks

/// Fails, saying why, when the plate does not fit the paper either way round.
Result<SheetLayout> sheetLayout(const QSizeF& plateMm, Paper paper, int maxPerPage = 0);

/// Paints one page: the plates (at most layout.perPage; null entries leave their slot empty) and the crop
/// marks at their corners. The painter must map millimetres to the device, with the page's top-left at 0.
void paintSheet(QPainter& painter, const SheetLayout& layout, const std::vector<const Doorplate*>& plates,
                const PlateRenderOptions& options = {});

/// Writes the plates to a PDF, layout.perPage to a page, with the code drawn on a `dpi` dot grid (a
/// whole number of dots of a printer with that resolution per module). Atomic.
Status writeDoorplatePdf(const QString& path, const std::vector<const Doorplate*>& plates,
                         const SheetLayout& layout, double dpi, const QString& title);

/// One plate on a page of exactly its size (for `waymark tag`), the code on a `dpi` dot grid. Atomic.
Status writePlatePdf(const QString& path, const Doorplate& plate, double dpi);

} // namespace waymark
