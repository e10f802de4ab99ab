// The renderer's outputs at exact size: the dot grid, PNG, SVG and the PDF sheets checked by rasterising
// them with poppler and decoding the codes from the raster (with our readers and the independent
// ZXingReader and dmtxread).
#include "doorplate_test_support.h"

#include "io/code_reader.h"
#include "io/doorplate_renderer.h"
#include "io/doorplate_sheet.h"
#include "io/doorplate_verifier.h"

#include <QFile>
#include <QPainter>
#include <QRegularExpression>
#include <QSvgRenderer>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>
#include <set>

using namespace waymark;

namespace {

DoorplateBatch demoPlates(const DoorplateTemplate& t = defaultDoorplateTemplate()) {
    const Project project = test::demoProject();
    QStringList ids;
    for (const Poi& poi : project.pois)
        ids << poi.id;
    return layoutDoorplates(project, test::demoProjectPath(), t, ids);
}

std::vector<const Doorplate*> pointers(const std::vector<Doorplate>& plates) {
    std::vector<const Doorplate*> out;
    for (const Doorplate& p : plates)
        out.push_back(&p);
    return out;
}

} // namespace

TEST(DoorplateOutput, ModulesAreWholeDotsAndTheWidthIsExact) {
    const Doorplate plate = demoPlates().plates.at(0);
    ASSERT_EQ(plate.symbol.cols, 72);
    for (int dpi : {300, 600, 1200}) {
        const QImage image = renderPlateImage(plate, dpi).convertToFormat(QImage::Format_Grayscale8);
        const QRect code = test::darkBoundingBox(image, test::pixelsOf(plate.quietZoneMm(), dpi));
        EXPECT_EQ(code.width(), std::lround(40.0 * dpi / 25.4)) << dpi;
        EXPECT_EQ(code.height(), std::lround(40.0 * dpi / 25.4)) << dpi;
        // Only black and white inside the code: no module edge falls between two dots.
        for (int y = code.top(); y <= code.bottom(); ++y)
            for (int x = code.left(); x <= code.right(); ++x)
                ASSERT_TRUE(image.constScanLine(y)[x] == 0 || image.constScanLine(y)[x] == 255) << dpi;
        // The bottom row is solid and the top row alternates: its runs are the module widths, k or k + 1
        // dots.
        const double exact = 40.0 * dpi / 25.4 / 72;
        std::set<int> widths;
        const uchar* top = image.constScanLine(code.top());
        int run = 1;
        for (int x = code.left() + 1; x <= code.right() + 1; ++x, ++run)
            if (x > code.right() || (top[x] < 128) != (top[x - 1] < 128)) {
                widths.insert(run);
                run = 0;
            }
        EXPECT_LE(widths.size(), 2u) << dpi;
        EXPECT_EQ(*widths.begin(), int(std::floor(exact))) << dpi;
        EXPECT_LE(*widths.rbegin(), int(std::floor(exact)) + 1) << dpi;
    }
}

TEST(DoorplateOutput, PngAndSvgAreExactSizeAndDecode) {
    const Doorplate plate = demoPlates().plates.at(3);
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("plate.png"));
    ASSERT_FALSE(writePlatePng(png, plate, 600));
    const QImage image(png);
    EXPECT_EQ(image.width(), int(std::ceil(125.0 * 600 / 25.4)));
    EXPECT_EQ(image.dotsPerMeterX(), std::lround(600 / 0.0254));
    const QImage crop = image.copy(test::pixelsOf(verificationRegion(plate), 600));
    EXPECT_EQ(readWithZxing(crop, Symbology::DataMatrix), std::optional<QByteArray>(plate.payload));

    const QString svg = dir.filePath(QStringLiteral("plate.svg"));
    ASSERT_FALSE(writePlateSvg(svg, plate, 600));
    QFile file(svg);
    ASSERT_TRUE(file.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(file.readAll());
    const auto size =
        QRegularExpression(QStringLiteral("width=\"([0-9.]+)mm\" height=\"([0-9.]+)mm\"")).match(text);
    ASSERT_TRUE(size.hasMatch()) << text.left(400).toStdString();
    EXPECT_NEAR(size.captured(1).toDouble(), 125.0, 0.05);
    EXPECT_NEAR(size.captured(2).toDouble(), 88.0, 0.05);
    // Rendered by Qt's SVG renderer at 300 dpi, the code reads back.
    QSvgRenderer renderer(svg);
    ASSERT_TRUE(renderer.isValid());
    QImage raster(int(125 / 25.4 * 300), int(88 / 25.4 * 300), QImage::Format_RGB32);
    raster.fill(Qt::white);
    {
        QPainter painter(&raster);
        renderer.render(&painter);
    }
    EXPECT_EQ(
        readWithZxing(raster.copy(test::pixelsOf(verificationRegion(plate), 300)), Symbology::DataMatrix),
        std::optional<QByteArray>(plate.payload));
}

TEST(DoorplateOutput, SheetLayouts) {
    const auto a4 = sheetLayout(QSizeF(125, 88), Paper::A4);
    ASSERT_TRUE(a4.ok());
    EXPECT_TRUE(a4.value().landscape);
    EXPECT_EQ(a4.value().perPage, 4);
    EXPECT_EQ(a4.value().pageCount(13), 4);
    const auto letter = sheetLayout(QSizeF(125, 88), Paper::Letter);
    ASSERT_TRUE(letter.ok());
    EXPECT_EQ(letter.value().perPage, 4);
    const auto marker = sheetLayout(QSizeF(180, 240), Paper::Letter);
    ASSERT_TRUE(marker.ok());
    EXPECT_FALSE(marker.value().landscape);
    EXPECT_EQ(marker.value().perPage, 1);
    const auto small = sheetLayout(QSizeF(60, 40), Paper::A4, 5);
    ASSERT_TRUE(small.ok());
    EXPECT_EQ(small.value().perPage, 5);
    // Every slot on the page, clear of the paper's margin, plates apart by the gap.
    for (const SheetLayout& l : {a4.value(), letter.value(), small.value()})
        for (int i = 0; i < l.perPage; ++i) {
            const QRectF slot(l.slotMm(i), l.plateMm);
            EXPECT_TRUE(QRectF(QPointF(0, 0), l.pageMm).adjusted(9.99, 9.99, -9.99, -9.99).contains(slot))
                << i;
        }
    const auto huge = sheetLayout(QSizeF(250, 250), Paper::A4);
    ASSERT_FALSE(huge.ok());
    EXPECT_TRUE(huge.error().message.contains(QStringLiteral("does not fit on A4")));
}

TEST(DoorplateOutput, PdfRasterDecodesAtTheRequestedWidth) {
    for (const Paper paper : {Paper::A4, Paper::Letter}) {
        const DoorplateBatch batch = demoPlates();
        ASSERT_TRUE(batch.printable());
        const SheetLayout layout = sheetLayout(QSizeF(125, 88), paper).value();
        QTemporaryDir dir;
        const QString pdf = dir.filePath(QStringLiteral("plates.pdf"));
        ASSERT_FALSE(writeDoorplatePdf(pdf, pointers(batch.plates), layout, 600, QStringLiteral("test")));
        constexpr int dpi = 600;
        for (int page = 0; page < layout.pageCount(13); ++page) {
            const QImage whole = test::rasterisePdfPage(pdf, page + 1, 72);
            ASSERT_FALSE(whole.isNull());
            EXPECT_NEAR(whole.width() * 25.4 / 72, layout.pageMm.width(), 0.4);
            EXPECT_NEAR(whole.height() * 25.4 / 72, layout.pageMm.height(), 0.4);
            for (int slot = 0; slot < layout.perPage && page * layout.perPage + slot < 13; ++slot) {
                const Doorplate& plate = batch.plates[std::size_t(page * layout.perPage + slot)];
                const QPointF at = layout.slotMm(slot);
                // The code's part of the page at 600 dpi: 0.04 mm a pixel.
                const QRect region = test::pixelsOf(verificationRegion(plate).translated(at), dpi);
                const QImage raster = test::rasterisePdfPage(pdf, page + 1, dpi, region);
                ASSERT_EQ(raster.size(), region.size());
                const QRect quiet =
                    test::pixelsOf(plate.quietZoneMm().translated(at), dpi).translated(-region.topLeft());
                const QRect code = test::darkBoundingBox(raster, quiet);
                EXPECT_NEAR(code.width() * 25.4 / dpi, 40.0, 0.1) << plate.label.toStdString();
                EXPECT_NEAR(code.height() * 25.4 / dpi, 40.0, 0.1) << plate.label.toStdString();
                EXPECT_NEAR((region.left() + code.left()) * 25.4 / dpi, at.x() + plate.codeMm.left(), 0.1);
                EXPECT_NEAR((region.top() + code.top()) * 25.4 / dpi, at.y() + plate.codeMm.top(), 0.1);
                EXPECT_EQ(readWithZxing(raster, Symbology::DataMatrix),
                          std::optional<QByteArray>(plate.payload))
                    << plate.label.toStdString();
            }
        }
    }
}

TEST(DoorplateOutput, IndependentReadersDecodeThePdf) {
    const DoorplateBatch batch = demoPlates();
    const SheetLayout layout = sheetLayout(QSizeF(125, 88), Paper::A4).value();
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("plates.pdf"));
    ASSERT_FALSE(writeDoorplatePdf(pdf, pointers(batch.plates), layout, 600, QStringLiteral("test")));
    for (int slot = 0; slot < 4; ++slot) {
        const Doorplate& plate = batch.plates[std::size_t(4 + slot)]; // page 2
        const QString png = dir.filePath(QStringLiteral("code-%1.png").arg(slot));
        const QRect region = test::pixelsOf(verificationRegion(plate).translated(layout.slotMm(slot)), 300);
        ASSERT_TRUE(test::rasterisePdfPage(pdf, 2, 300, region).save(png));
        QByteArray zxing, dmtx;
        // -bytes: the decoded bytes as they are.
        ASSERT_EQ(test::runProgram(QStringLiteral("ZXingReader"), {QStringLiteral("-bytes"), png}, &zxing), 0)
            << "ZXingReader (zxing-cpp-tools) cannot read " << plate.label.toStdString();
        EXPECT_EQ(zxing, plate.payload);
        ASSERT_EQ(test::runProgram(QStringLiteral("dmtxread"), {QStringLiteral("-N1"), png}, &dmtx), 0)
            << "dmtxread (dmtx-utils) cannot read " << plate.label.toStdString();
        EXPECT_EQ(dmtx, plate.payload);
    }
}

TEST(DoorplateOutput, PdfOfOneTagHasThePageSizeOfTheTag) {
    DoorplateTemplate t;
    const Doorplate tag = layoutTag(QByteArrayLiteral("https://waymark.example/poi-1"), 25.0, t);
    ASSERT_TRUE(tag.printable());
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("tag.pdf"));
    ASSERT_FALSE(writePlatePdf(pdf, tag, 600));
    const QImage raster = test::rasterisePdfPage(pdf, 1, 600);
    EXPECT_NEAR(raster.width() * 25.4 / 600, tag.sizeMm.width(), 0.1);
    const QRect code = test::darkBoundingBox(raster, raster.rect());
    EXPECT_NEAR(code.width() * 25.4 / 600, 25.0, 0.1);
    EXPECT_EQ(readWithZxing(raster, Symbology::DataMatrix), std::optional<QByteArray>(tag.payload));
}
