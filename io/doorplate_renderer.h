#pragma once

#include "doorplate.h"

#include "model/result.h"

#include <QImage>
#include <QPaintDevice>
#include <QPainter>
#include <QTransform>

namespace waymark {

struct PlateRenderOptions {
    bool outline = false;       ///< a hairline around the plate, for the preview (a sheet has crop marks)
    bool showQuietZone = false; ///< the quiet zone tinted, for the designer
    /// Plates whose code failed verification get a red mark, plates that cannot be printed their reason.
    bool markProblems = true;
};

/// Millimetres to the device's pixels (printer dots): what a painter on `device` is set to before
/// paintPlate. Devices report their resolution as logical DPI (QImage through its dots per metre,
/// QPdfWriter, QPrinter and QSvgGenerator through their resolution).
QTransform millimetresToDevice(const QPaintDevice& device);

/// The one renderer: draws a plate with its top-left corner at `topLeftMm`. The painter's transform must
/// map millimetres to the device (millimetresToDevice, times a zoom for the preview); it is left as it
/// was. Text is set for the device's resolution; the code is drawn by paintCode.
void paintPlate(QPainter& painter, const Doorplate& plate, const QPointF& topLeftMm,
                const PlateRenderOptions& options = {});

/// Draws a symbol's modules into `rectMm` with every module edge on the device's pixel grid: the code's
/// corners go to the nearest device pixel and module i starts at round(i · width / modules) pixels, so
/// each module is a whole number of printer dots (k or k + 1) and the code's width is exact to half a
/// dot. Under a rotating transform (never used for printing) the modules are drawn as they fall.
void paintCode(QPainter& painter, const SymbolMatrix& symbol, const QRectF& rectMm,
               const QColor& ink = Qt::black);

/// The plate alone on a white image at `dpi` (RGB32, dots per metre set).
QImage renderPlateImage(const Doorplate& plate, double dpi, const PlateRenderOptions& options = {});
/// The part `regionMm` of a plate (plate coordinates) at `dpi`, greyscale, no marks: what verification
/// decodes.
QImage renderPlateRegion(const Doorplate& plate, const QRectF& regionMm, double dpi);

/// The plate as PNG or SVG at exact size (`dpi` sets the pixel grid the code is drawn on). Atomic.
Status writePlatePng(const QString& path, const Doorplate& plate, double dpi);
Status writePlateSvg(const QString& path, const Doorplate& plate, double dpi);

} // namespace waymark
