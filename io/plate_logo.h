#pragma once

#include <QByteArray>
#include <QImage>
#include <QPainter>
#include <QRectF>
#include <QSizeF>
#include <QString>

#include <memory>

namespace waymark {

/// A logo for the plates: an SVG (drawn as vectors, sharp in the PDF) or a raster image (PNG, JPEG...).
class PlateLogo {
public:
    /// Loads the file; on failure returns null and sets `error`.
    static std::shared_ptr<const PlateLogo> load(const QString& path, QString* error);

    /// Width / height.
    double aspectRatio() const;
    /// Draws the logo into `target` (in the painter's units). Safe to call from several threads.
    void paint(QPainter& painter, const QRectF& target) const;

private:
    QByteArray m_svg;
    QImage m_raster;
    QSizeF m_size;
};

} // namespace waymark
