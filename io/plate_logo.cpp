#include "plate_logo.h"

#include <QFile>
#include <QFileInfo>
#include <QImageReader>
#include <QSvgRenderer>

namespace waymark {

std::shared_ptr<const PlateLogo> PlateLogo::load(const QString& path, QString* error) {
    auto logo = std::make_shared<PlateLogo>();
    if (!QFileInfo(path).isFile()) {
        *error = QStringLiteral("%1: no such file").arg(path);
        return nullptr;
    }
    if (path.endsWith(QLatin1String(".svg"), Qt::CaseInsensitive)) {
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly)) {
            *error = QStringLiteral("%1: cannot open: %2").arg(path, file.errorString());
            return nullptr;
        }
        logo->m_svg = file.readAll();
        const QSvgRenderer renderer(logo->m_svg);
        if (!renderer.isValid() || renderer.defaultSize().isEmpty()) {
            *error = QStringLiteral("%1: not a valid SVG image").arg(path);
            return nullptr;
        }
        logo->m_size = renderer.defaultSize();
        return logo;
    }
    QImageReader reader(path);
    logo->m_raster = reader.read();
    if (logo->m_raster.isNull()) {
        *error = QStringLiteral("%1: cannot read the image: %2").arg(path, reader.errorString());
        return nullptr;
    }
    logo->m_size = logo->m_raster.size();
    return logo;
}

double PlateLogo::aspectRatio() const {
    return m_size.width() / m_size.height();
}

void PlateLogo::paint(QPainter& painter, const QRectF& target) const {
    if (!m_svg.isEmpty()) {
        // A renderer per call: QSvgRenderer is not safe to share between threads.
        QSvgRenderer renderer(m_svg);
        renderer.render(&painter, target);
        return;
    }
    painter.save();
    painter.setRenderHint(QPainter::SmoothPixmapTransform);
    painter.drawImage(target, m_raster);
    painter.restore();
}

} // namespace waymark
