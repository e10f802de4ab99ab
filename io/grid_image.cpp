#include "grid_image.h"

#include <algorithm>

namespace waymark {

QString toString(ColorScheme scheme) {
    switch (scheme) {
    case ColorScheme::Map:
        return QStringLiteral("map");
    case ColorScheme::HighContrast:
        return QStringLiteral("high-contrast");
    case ColorScheme::Costmap:
        return QStringLiteral("costmap");
    }
    return QStringLiteral("map");
}

std::optional<ColorScheme> colorSchemeFromString(const QString& text) {
    for (ColorScheme s : {ColorScheme::Map, ColorScheme::HighContrast, ColorScheme::Costmap})
        if (toString(s) == text)
            return s;
    return std::nullopt;
}

std::array<QRgb, 256> cellPalette(ColorScheme scheme) {
    std::array<QRgb, 256> palette{};
    for (int i = 0; i < 256; ++i) {
        const int v = static_cast<std::int8_t>(i);
        const bool known = v >= 0 && v <= 100;
        QRgb c = 0;
        switch (scheme) {
        case ColorScheme::Map: {
            const int grey = known ? 254 - (254 * v) / 100 : 205;
            c = qRgb(grey, grey, grey);
            break;
        }
        case ColorScheme::HighContrast:
            if (!known)
                c = qRgb(40, 70, 150);
            else
                c = v >= 50 ? qRgb(0, 0, 0) : qRgb(255, 255, 255);
            break;
        case ColorScheme::Costmap:
            if (!known)
                c = qRgb(112, 137, 134);
            else if (v == 0)
                c = qRgb(24, 24, 40);
            else if (v == 100)
                c = qRgb(255, 0, 255);
            else if (v >= 99)
                c = qRgb(0, 255, 255);
            else
                c = qRgb(std::clamp(v * 255 / 98, 0, 255), 0, std::clamp(255 - v * 255 / 98, 0, 255));
            break;
        }
        palette[std::size_t(i)] = c;
    }
    return palette;
}

QImage renderGridRegion(const OccupancyGrid& grid, const QRect& cells, const std::array<QRgb, 256>& palette) {
    QImage image(cells.size(), QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::transparent);
    const QRect inside = cells.intersected(QRect(0, 0, grid.width(), grid.height()));
    for (int row = inside.top(); row <= inside.bottom(); ++row) {
        const std::int8_t* src = grid.row(row);
        // Image row 0 shows the highest grid row of the region.
        auto* dst = reinterpret_cast<QRgb*>(image.scanLine(cells.bottom() - row));
        for (int col = inside.left(); col <= inside.right(); ++col)
            dst[col - cells.left()] = palette[static_cast<std::uint8_t>(src[col])];
    }
    return image;
}

} // namespace waymark
