// The doorplate designer as a user drives it: pick, edit with undo, preview at true size, verify, print.
#include "doorplates/doorplate_test_support.h"

#include "io/code_reader.h"
#include "io/doorplate_renderer.h"
#include "io/doorplate_verifier.h"
#include "io/project_file.h"
#include "model/document.h"
#include "widgets/tag_designer/plate_picker.h"
#include "widgets/tag_designer/plate_preview.h"
#include "widgets/tag_designer/tag_designer.h"
#include "widgets/tag_designer/template_editor.h"

#include <QAction>
#include <QApplication>
#include <QDir>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QPrinter>
#include <QProcess>
#include <QRegularExpression>
#include <QScrollArea>
#include <QSignalSpy>
#include <QTableWidget>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace waymark;

namespace {

std::unique_ptr<Document> demoDocument() {
    return std::make_unique<Document>(test::demoProject(), test::demoProjectPath());
}

/// Lets the designer lay out and verify in the background (as it does when it opens) until every plate
/// is checked. After an edit, tests call verifyNow(), which also lays out what is pending.
bool settle(TagDesigner& designer, int timeoutMs = 20000) {
    QElapsedTimer timer;
    timer.start();
    while (timer.elapsed() < timeoutMs) {
        QApplication::processEvents(QEventLoop::AllEvents, 20);
        const auto& plates = designer.batch().plates;
        if (!plates.empty() && std::none_of(plates.begin(), plates.end(), [](const Doorplate& p) {
                return p.printable() && p.verification.status == PlateVerification::Status::Unchecked;
            }))
            return true;
    }
    return false;
}

/// Where screenshots go for a person to look at (WAYMARK_SCREENSHOT_DIR), if anywhere.
void keepScreenshot(const QImage& image, const QString& name) {
    const QString dir = qEnvironmentVariable("WAYMARK_SCREENSHOT_DIR");
    if (!dir.isEmpty() && QDir().mkpath(dir))
        image.save(QDir(dir).filePath(name));
}

} // namespace

TEST(TagDesigner, OpensOnTheDemoWithEveryPlateVerified) {
    auto doc = demoDocument();
    TagDesigner designer(doc.get());
    designer.resize(1500, 950);
    designer.show();
    ASSERT_TRUE(settle(designer));
    ASSERT_EQ(designer.batch().plates.size(), 14u);
    for (const Doorplate& p : designer.batch().plates)
        EXPECT_EQ(p.verification.status, PlateVerification::Status::Passed)
            << p.verification.message.toStdString();
    QTableWidget* table = designer.plateTable();
    ASSERT_EQ(table->rowCount(), 14);
    // Floor by floor, map by map, as the picker lists them.
    EXPECT_EQ(table->item(0, 0)->text(), QStringLiteral("Main Entrance"));
    // The symbol's size as an independent decoder (libdmtx's dmtxread) finds it in the rendered code, and
    // the module size that gives at the template's code width.
    const Doorplate& first = designer.batch().plates.front();
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("code.png"));
    ASSERT_TRUE(renderPlateRegion(first, verificationRegion(first), 300).save(png));
    QProcess dmtxread; // -v describes the symbol on stderr
    dmtxread.setProcessChannelMode(QProcess::MergedChannels);
    dmtxread.start(QStringLiteral("dmtxread"), {QStringLiteral("-v"), QStringLiteral("-N1"), png});
    ASSERT_TRUE(dmtxread.waitForFinished(60000));
    ASSERT_EQ(dmtxread.exitCode(), 0);
    const QByteArray verbose = dmtxread.readAll();
    const QRegularExpressionMatch size =
        QRegularExpression(QStringLiteral("Matrix Size: (\\d+) x (\\d+)")).match(QString::fromUtf8(verbose));
    ASSERT_TRUE(size.hasMatch()) << verbose.toStdString();
    const int rows = size.captured(1).toInt(), columns = size.captured(2).toInt();
    EXPECT_EQ(table->item(0, 1)->text(), QStringLiteral("Data Matrix %1×%2").arg(rows).arg(columns));
    ASSERT_TRUE(doc->project().doorplateTemplates.empty()); // the built-in plate: a 40 mm code
    const double moduleMm = 40.0 / columns;
    EXPECT_EQ(table->item(0, 2)->text(), QStringLiteral("%1 mm").arg(moduleMm, 0, 'f', 2));
    for (int row = 0; row < 14; ++row)
        EXPECT_EQ(table->item(row, 4)->text(), QStringLiteral("✓ verified")) << row;
    EXPECT_FALSE(doc->isModified()); // looking changes nothing
    keepScreenshot(designer.grab().toImage(), QStringLiteral("tag_designer.png"));
}

TEST(TagDesigner, PreviewIsTrueSizeWithARulerAndShowsTheRealCode) {
    auto doc = demoDocument();
    TagDesigner designer(doc.get());
    designer.show();
    ASSERT_TRUE(settle(designer));
    PlatePreview* preview = designer.preview();
    const double s = preview->pixelsPerMm();
    EXPECT_NEAR(preview->sizeHint().width(), 125.0 * s + 26 + 24, 1.5);
    EXPECT_NEAR(preview->sizeHint().height(), 88.0 * s + 26 + 24, 1.5);
    // At 300 % the modules are about 6 screen pixels: the preview's code reads back as the payload.
    preview->setZoom(3.0);
    const QImage shot = preview->grab().toImage();
    keepScreenshot(shot, QStringLiteral("tag_designer_preview_300.png"));
    const Doorplate& plate = designer.batch().plates.front();
    const double z = s * 3.0;
    const QRectF region = verificationRegion(plate);
    const QRect pixels(QPoint(int((region.left() * z) + 38), int((region.top() * z) + 38)),
                       QSize(int(region.width() * z), int(region.height() * z)));
    EXPECT_EQ(readWithZxing(shot.copy(pixels), Symbology::DataMatrix),
              std::optional<QByteArray>(plate.payload));
    // The ruler's "mm" corner and its ticks are drawn (not the page's white).
    EXPECT_NE(shot.pixelColor(5, 30), QColor(Qt::white));

    // In the window, where the preview sits in a scroll area, the code is drawn where it belongs too.
    designer.resize(1500, 950);
    preview->setZoom(2.0);
    const QRect code(QPoint(int(region.left() * s * 2.0) + 38, int(region.top() * s * 2.0) + 38),
                     QSize(int(region.width() * s * 2.0), int(region.height() * s * 2.0)));
    auto* area = qobject_cast<QScrollArea*>(preview->parentWidget()->parentWidget());
    ASSERT_TRUE(area);
    area->ensureVisible(code.center().x(), code.center().y(), code.width() / 2 + 10, code.height() / 2 + 10);
    QApplication::processEvents();
    const QImage window = designer.grab().toImage();
    keepScreenshot(window, QStringLiteral("tag_designer_zoom_200.png"));
    EXPECT_EQ(readWithZxing(window.copy(code.translated(preview->mapTo(&designer, QPoint(0, 0)))),
                            Symbology::DataMatrix),
              std::optional<QByteArray>(plate.payload));
}

TEST(TagDesigner, TemplateEditsGoThroughTheDocumentAndUndo) {
    auto doc = demoDocument();
    TagDesigner designer(doc.get());
    designer.show();
    ASSERT_TRUE(settle(designer));
    auto* width =
        qobject_cast<QDoubleSpinBox*>(designer.templateEditor()->field(QStringLiteral("code width")));
    ASSERT_TRUE(width);
    EXPECT_EQ(width->value(), 40.0);

    width->setValue(38.0); // the built-in template goes into the project with the edit: one step
    ASSERT_EQ(doc->project().doorplateTemplates.size(), 1u);
    EXPECT_EQ(doc->project().doorplateTemplates[0].codeWidthMm, 38.0);
    EXPECT_EQ(doc->undoStack()->count(), 1);
    EXPECT_TRUE(doc->isModified());
    width->setValue(37.0);
    width->setValue(36.0); // merges with the 37
    EXPECT_EQ(doc->undoStack()->count(), 2);
    designer.verifyNow();
    ASSERT_FALSE(designer.batch().plates.empty());
    EXPECT_NEAR(designer.batch().plates.front().codeMm.width(), 36.0, 1e-9);

    // Too wide a code for the plate: the template is refused with the reason, nothing is laid out.
    width->setValue(47.0);
    designer.verifyNow();
    EXPECT_TRUE(designer.batch().plates.empty());
    EXPECT_TRUE(designer.printRefusal().contains(QStringLiteral("does not fit inside the margins")));
    // 47 merged with 37 and 36 (the same setting, edit after edit): one undo goes back to 38.
    EXPECT_EQ(doc->undoStack()->count(), 2);
    doc->undoStack()->undo();
    EXPECT_EQ(width->value(), 38.0);
    doc->undoStack()->undo();
    EXPECT_TRUE(doc->project().doorplateTemplates.empty());
    EXPECT_EQ(width->value(), 40.0);
    designer.verifyNow();
    ASSERT_FALSE(designer.batch().plates.empty());
    EXPECT_NEAR(designer.batch().plates.front().codeMm.width(), 40.0, 1e-9);
    doc->undoStack()->redo();
    EXPECT_EQ(doc->project().doorplateTemplates.at(0).codeWidthMm, 38.0);
    EXPECT_EQ(width->value(), 38.0);
    EXPECT_FALSE(doc->isModified() && doc->undoStack()->index() == 0);
}

TEST(TagDesigner, PicksAFloorAndSwitchesToCeilingMarkers) {
    auto doc = demoDocument();
    TagDesigner designer(doc.get());
    designer.show();
    ASSERT_TRUE(settle(designer));
    designer.picker()->checkFloor(QStringLiteral("ground"));
    designer.verifyNow();
    EXPECT_EQ(designer.batch().plates.size(), 7u);

    designer.selectTemplate(QStringLiteral("ceiling-marker"));
    designer.verifyNow();
    EXPECT_EQ(designer.picker()->items(), PlatePicker::Items::SwitchingNodes);
    ASSERT_EQ(designer.batch().plates.size(), 8u);
    for (const Doorplate& p : designer.batch().plates) {
        EXPECT_EQ(p.symbology, Symbology::Aruco);
        EXPECT_EQ(p.verification.status, PlateVerification::Status::Passed)
            << p.verification.message.toStdString();
    }
    keepScreenshot(designer.grab().toImage(), QStringLiteral("tag_designer_markers.png"));
}

TEST(TagDesigner, PrintsToAPrinterAtItsResolution) {
    auto doc = demoDocument();
    TagDesigner designer(doc.get());
    ASSERT_TRUE(settle(designer));
    QTemporaryDir dir;
    QPrinter printer(QPrinter::HighResolution);
    printer.setOutputFormat(QPrinter::PdfFormat);
    printer.setOutputFileName(dir.filePath(QStringLiteral("printed.pdf")));
    QSignalSpy status(&designer, &TagDesigner::statusMessage);
    ASSERT_TRUE(designer.printTo(&printer)) << designer.printRefusal().toStdString();
    EXPECT_TRUE(status.last().at(0).toString().contains(QStringLiteral("14 plate(s) on 4 page(s)")));
    // The printed page, rasterised: each code of page 1 is 40 mm wide and reads back.
    const SheetLayout layout = designer.sheet();
    for (int slot = 0; slot < 4; ++slot) {
        const Doorplate& plate = designer.batch().plates[std::size_t(slot)];
        const QRect region = test::pixelsOf(verificationRegion(plate).translated(layout.slotMm(slot)), 600);
        const QImage raster = test::rasterisePdfPage(printer.outputFileName(), 1, 600, region);
        const QRect quiet = test::pixelsOf(plate.quietZoneMm().translated(layout.slotMm(slot)), 600)
                                .translated(-region.topLeft());
        EXPECT_NEAR(test::darkBoundingBox(raster, quiet).width() * 25.4 / 600, 40.0, 0.1);
        EXPECT_EQ(readWithZxing(raster, Symbology::DataMatrix), std::optional<QByteArray>(plate.payload));
    }
}

TEST(TagDesigner, RefusesFailingCodesUnlessOverridden) {
    auto doc = demoDocument();
    TagDesigner designer(doc.get());
    ASSERT_TRUE(settle(designer));
    auto* width =
        qobject_cast<QDoubleSpinBox*>(designer.templateEditor()->field(QStringLiteral("code width")));
    width->setValue(6.0); // 0.08 mm modules: one dot at 300 dpi
    EXPECT_EQ(designer.verifyNow(), 14);
    EXPECT_EQ(designer.plateTable()->item(0, 4)->text(), QStringLiteral("✗ failed"));
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("refused.pdf"));
    EXPECT_FALSE(designer.exportPdf(pdf));
    EXPECT_FALSE(QFile::exists(pdf));
    EXPECT_TRUE(designer.printRefusal().contains(QStringLiteral("14 code(s) failed verification")))
        << designer.printRefusal().toStdString();
    designer.setOverride(true);
    EXPECT_TRUE(designer.exportPdf(pdf));
    EXPECT_TRUE(QFile::exists(pdf));

    // A plate that cannot be printed at all is refused even then.
    designer.setOverride(true);
    width->setValue(40.0);
    Poi huge = doc->project().pois.front();
    doc->setProperty(ObjectKind::Poi, huge.id, Property::Description, QString(3000, QLatin1Char('x')));
    designer.verifyNow();
    EXPECT_TRUE(designer.printRefusal().contains(QStringLiteral("cannot be printed")))
        << designer.printRefusal().toStdString();
}

TEST(TagDesigner, ExportsThePdfTheCommandLineWrites) {
    auto doc = demoDocument();
    TagDesigner designer(doc.get());
    ASSERT_TRUE(settle(designer));
    designer.setPaper(Paper::Letter);
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("designer.pdf"));
    QSignalSpy exported(&designer, &TagDesigner::exported);
    ASSERT_TRUE(designer.exportPdf(pdf));
    ASSERT_EQ(exported.count(), 1);
    QByteArray info;
    ASSERT_EQ(test::runProgram(QStringLiteral("pdfinfo"), {pdf}, &info), 0);
    EXPECT_TRUE(info.contains("Pages:           4"));
    EXPECT_TRUE(info.contains("(letter)"));
    keepScreenshot(test::rasterisePdfPage(pdf, 1, 100), QStringLiteral("tag_designer_export_page1.png"));

    // The sheet view shows the page as it prints: Letter, landscape, four plates.
    designer.setSheetView(true);
    EXPECT_NEAR(designer.preview()->contentMm().width(), 279.4, 0.1);
    EXPECT_NEAR(designer.preview()->contentMm().height(), 215.9, 0.1);
    designer.preview()->setZoom(0.5);
    keepScreenshot(designer.preview()->grab().toImage(), QStringLiteral("tag_designer_sheet.png"));
}

// Issue 14 (minor): the designer's undo takes back template edits, never a project edit made elsewhere.
TEST(TagDesigner, ItsUndoTakesBackTemplateEditsOnly) {
    auto doc = demoDocument();
    TagDesigner designer(doc.get());
    designer.show();
    ASSERT_TRUE(settle(designer));
    QAction* undo = nullptr;
    for (QAction* a : designer.actions())
        if (a->shortcut() == QKeySequence(QKeySequence::Undo))
            undo = a;
    ASSERT_TRUE(undo);
    doc->setProperty(ObjectKind::Poi, doc->project().pois.front().id, Property::Name,
                     QStringLiteral("Renamed"));
    EXPECT_FALSE(undo->isEnabled()) << undo->text().toStdString();
    auto* width =
        qobject_cast<QDoubleSpinBox*>(designer.templateEditor()->field(QStringLiteral("code width")));
    width->setValue(38.0);
    ASSERT_TRUE(undo->isEnabled());
    EXPECT_TRUE(undo->text().startsWith(QStringLiteral("Undo "))) << undo->text().toStdString();
    undo->trigger();
    EXPECT_TRUE(doc->project().doorplateTemplates.empty());
    EXPECT_EQ(doc->project().pois.front().name, QStringLiteral("Renamed"));
    EXPECT_FALSE(undo->isEnabled());
}
