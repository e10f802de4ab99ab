#pragma once

#include "model/project.h"

#include <QImage>
#include <QRectF>
#include <QString>
#include <QStringList>

#include <optional>

namespace waymark::test {

/// The demo hospital (13 POIs, 6 switching nodes), read from resources/demo; fails the test if it cannot.
Project demoProject();
QString demoProjectPath();

/// Runs an external program; returns its exit code (-1 when it could not run) and fills stdout.
int runProgram(const QString& program, const QStringList& args, QByteArray* out = nullptr,
               int timeoutMs = 120000);

/// One page of a PDF rasterised by poppler's pdftoppm (greyscale), or a null image; with `crop` (pixels
/// at `dpi`) only that part of the page.
QImage rasterisePdfPage(const QString& pdf, int page, int dpi, const QRect& crop = {});

/// The bounding box in pixels of the dark (< 128) pixels inside `area` of a greyscale image.
QRect darkBoundingBox(const QImage& grey, const QRect& area);

/// The pixels of `rectMm` (millimetres from the image's top-left) in an image of `dpi`.
QRect pixelsOf(const QRectF& rectMm, int dpi);

} // namespace waymark::test
