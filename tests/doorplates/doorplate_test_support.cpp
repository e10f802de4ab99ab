#include "doorplate_test_support.h"

#include "support/test_files.h"

#include "io/project_file.h"

#include <QImageReader>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>

namespace waymark::test {

QString demoProjectPath() {
    return sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark"));
}

Project demoProject() {
    auto project = readProjectFile(demoProjectPath());
    EXPECT_TRUE(project.ok()) << (project.ok() ? "" : project.error().toString().toStdString());
    return project.ok() ? project.value() : Project{};
}

int runProgram(const QString& program, const QStringList& args, QByteArray* out, int timeoutMs) {
    QProcess p;
    p.start(program, args);
    if (!p.waitForStarted() || !p.waitForFinished(timeoutMs))
        return -1;
    if (out)
        *out = p.readAllStandardOutput();
    return p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1;
}

QImage rasterisePdfPage(const QString& pdf, int page, int dpi, const QRect& crop) {
    QTemporaryDir dir;
    const QString prefix = dir.filePath(QStringLiteral("page"));
    QStringList args{QStringLiteral("-r"),   QString::number(dpi),          QStringLiteral("-gray"),
                     QStringLiteral("-png"), QStringLiteral("-singlefile"), QStringLiteral("-f"),
                     QString::number(page),  QStringLiteral("-l"),          QString::number(page)};
    if (!crop.isNull())
        args << QStringLiteral("-x") << QString::number(crop.x()) << QStringLiteral("-y")
             << QString::number(crop.y()) << QStringLiteral("-W") << QString::number(crop.width())
             << QStringLiteral("-H") << QString::number(crop.height());
    const int code = runProgram(QStringLiteral("pdftoppm"), args << pdf << prefix);
    EXPECT_EQ(code, 0) << "pdftoppm (poppler-utils) failed on " << pdf.toStdString();
    QImageReader reader(prefix + QStringLiteral(".png"));
    reader.setAllocationLimit(1024); // MiB: an A4 page at 600 dpi is 35 million pixels
    return reader.read().convertToFormat(QImage::Format_Grayscale8);
}

QRect darkBoundingBox(const QImage& grey, const QRect& area) {
    const QRect a = area.intersected(grey.rect());
    int left = a.right() + 1, right = a.left() - 1, top = a.bottom() + 1, bottom = a.top() - 1;
    for (int y = a.top(); y <= a.bottom(); ++y) {
        const uchar* row = grey.constScanLine(y);
        for (int x = a.left(); x <= a.right(); ++x)
            if (row[x] < 128) {
                left = std::min(left, x);
                right = std::max(right, x);
                top = std::min(top, y);
                bottom = std::max(bottom, y);
            }
    }
    return right < left ? QRect() : QRect(QPoint(left, top), QPoint(right, bottom));
}

QRect pixelsOf(const QRectF& rectMm, int dpi) {
    const double s = dpi / 25.4;
    return QRect(QPoint(int(std::floor(rectMm.left() * s)), int(std::floor(rectMm.top() * s))),
                 QPoint(int(std::ceil(rectMm.right() * s)), int(std::ceil(rectMm.bottom() * s))));
}

} // namespace waymark::test
