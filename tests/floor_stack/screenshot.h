#pragma once

#include <QDir>
#include <QImage>
#include <QSet>
#include <QString>

namespace waymark::test {

/// Saves a screenshot where a developer can look at it: $WAYMARK_SCREENSHOT_DIR, else
/// <tmp>/waymark-screenshots. Returns the path.
inline QString saveScreenshot(const QImage& image, const QString& name) {
    QString dir = qEnvironmentVariable("WAYMARK_SCREENSHOT_DIR");
    if (dir.isEmpty())
        dir = QDir::temp().filePath(QStringLiteral("waymark-screenshots"));
    QDir().mkpath(dir);
    const QString path = QDir(dir).filePath(name);
    image.save(path);
    return path;
}

/// Distinct colours in an image (sampled on a grid): a black or blank render has one or two.
inline int distinctColors(const QImage& image, int step = 3) {
    QSet<QRgb> colors;
    for (int y = 0; y < image.height(); y += step)
        for (int x = 0; x < image.width(); x += step)
            colors.insert(image.pixel(x, y) | 0xff000000);
    return int(colors.size());
}

/// Share of sampled pixels that are almost black.
inline double blackShare(const QImage& image, int step = 3) {
    int black = 0, all = 0;
    for (int y = 0; y < image.height(); y += step)
        for (int x = 0; x < image.width(); x += step, ++all)
            black += qGray(image.pixel(x, y)) < 20;
    return all ? double(black) / all : 1.0;
}

} // namespace waymark::test
