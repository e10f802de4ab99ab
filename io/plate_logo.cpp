#include "plate_logo.h"

#include "bounded_file.h"

#include <QFile>
#include <QFileInfo>
#include <QImageReader>
#include <QSvgRenderer>

namespace waymark {

namespace {
// A logo is a few hundred KiB; a photograph of one a few MiB.
constexpr qint64 kMaxLogoBytes = qint64(32) << 20;
} // namespace

std::shared_ptr<const PlateLogo> PlateLogo::load(const QString& path, QString* error) {
    auto logo = std::make_shared<PlateLogo>();
    if (!QFileInfo::exists(path)) {
        *error = QStringLiteral("%1: no such file").arg(path);
        return nullptr;
    }
    if (path.endsWith(QLatin1String(".svg"), Qt::CaseInsensitive)) {
        auto svg = readBoundedFile(path, kMaxLogoBytes, QStringLiteral("a logo"));
        if (!svg) {
            *error = svg.error().toString();
            return nullptr;
        }
        logo->m_svg = svg.value();
        const QSvgRenderer renderer(logo->m_svg);
        if (!renderer.isValid() || renderer.defaultSize().isEmpty()) {
            *error = QStringLiteral("%1: not a valid SVG image").arg(path);
            return nullptr;
        }
        logo->m_size = renderer.defaultSize();
        return logo;
    }
    QFile file;
    if (Status s = openRegularFile(file, path, QStringLiteral("a logo"))) {
        *error = s->toString();
        return nullptr;
    }
    if (file.size() > kMaxLogoBytes) {
        *error = QStringLiteral("%1: is larger than %2 MiB; not a logo").arg(path).arg(kMaxLogoBytes >> 20);
        return nullptr;
    }
    QImageReader reader(&file);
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
