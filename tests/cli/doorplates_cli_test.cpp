// End-to-end: `waymark doorplates`, `waymark markers` and `waymark tag` run as CI runs them, with no
// display; their PDFs rasterised by poppler and read by the independent ZXingReader.
#include "doorplates/doorplate_test_support.h"
#include "support/test_files.h"

#include "io/doorplate.h"
#include "io/doorplate_sheet.h"
#include "io/doorplate_verifier.h"
#include "model/doorplate_payload.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <set>

using namespace waymark;

namespace {

struct CliRun {
    int exitCode = -1;
    QString out;
    QString err;
};

CliRun runWaymark(const QStringList& args) {
    QProcess p;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.remove(QStringLiteral("DISPLAY"));
    env.remove(QStringLiteral("WAYLAND_DISPLAY"));
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(WAYMARK_CLI), args);
    if (!p.waitForFinished(120000) || p.exitStatus() != QProcess::NormalExit)
        return {};
    return CliRun{p.exitCode(), QString::fromUtf8(p.readAllStandardOutput()),
                  QString::fromUtf8(p.readAllStandardError())};
}

QString pdfInfo(const QString& pdf, const char* key) {
    QByteArray out;
    EXPECT_EQ(test::runProgram(QStringLiteral("pdfinfo"), {pdf}, &out), 0);
    const auto m = QRegularExpression(QStringLiteral("^%1:\\s*(.*)$").arg(QLatin1String(key)),
                                      QRegularExpression::MultilineOption)
                       .match(QString::fromUtf8(out));
    return m.hasMatch() ? m.captured(1).trimmed() : QString();
}

/// The demo project with `edit` applied, written to `dir` (the doorplates need no map files).
QString editedDemo(const QTemporaryDir& dir, const std::function<void(QJsonObject&)>& edit) {
    QJsonObject root = QJsonDocument::fromJson(test::readFile(test::demoProjectPath())).object();
    edit(root);
    const QString path = dir.filePath(QStringLiteral("edited.waymark"));
    test::writeFile(path, QJsonDocument(root).toJson());
    return path;
}

/// Every plate of a doorplates PDF made with the default template, read by ZXingReader from a 300 dpi
/// raster of its code: the payloads in page order.
std::vector<QByteArray> readPlates(const QString& pdf, Paper paper, int plates, const QTemporaryDir& dir) {
    const SheetLayout layout = sheetLayout(QSizeF(125, 88), paper).value();
    Doorplate plate; // where the default template puts the code; the quiet zone for a 72×72 symbol
    plate.codeMm = QRectF(79, 28, 40, 40);
    plate.sizeMm = QSizeF(125, 88);
    plate.symbol.rows = plate.symbol.cols = 72;
    std::vector<QByteArray> payloads;
    for (int i = 0; i < plates; ++i) {
        const QRect region = test::pixelsOf(verificationRegion(plate).translated(layout.slotMm(i)), 300);
        const QString png = dir.filePath(QStringLiteral("plate-%1.png").arg(i));
        test::rasterisePdfPage(pdf, i / layout.perPage + 1, 300, region).save(png);
        QByteArray bytes;
        EXPECT_EQ(test::runProgram(QStringLiteral("ZXingReader"), {QStringLiteral("-bytes"), png}, &bytes), 0)
            << i;
        payloads.push_back(bytes);
    }
    return payloads;
}

} // namespace

TEST(DoorplatesCli, HelpListsTheCommands) {
    const CliRun help = runWaymark({QStringLiteral("--help")});
    for (const char* command : {"doorplates", "markers", "tag"}) {
        EXPECT_TRUE(help.out.contains(QLatin1String(command))) << command;
        const CliRun commandHelp = runWaymark({QLatin1String(command), QStringLiteral("--help")});
        EXPECT_EQ(commandHelp.exitCode, 0) << command;
        EXPECT_TRUE(commandHelp.out.contains(QStringLiteral("--dpi"))) << command;
    }
}

TEST(DoorplatesCli, DemoProjectEveryPlateVerifiedAndReadableFromThePdf) {
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("demo.pdf"));
    const CliRun r =
        runWaymark({QStringLiteral("doorplates"), test::demoProjectPath(), QStringLiteral("--out"), pdf});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_TRUE(r.err.isEmpty()) << r.err.toStdString();
    EXPECT_EQ(r.out.count(QStringLiteral("verified  ")), 14) << r.out.toStdString();
    EXPECT_TRUE(
        r.out.contains(QStringLiteral("Intensive Care Station: Data Matrix 72×72, 40 mm, module 0.56 mm")));
    EXPECT_TRUE(r.out.contains(
        QStringLiteral("wrote %1: 14 plate(s) on 4 A4 page(s), 4 to a page (landscape)").arg(pdf)));
    EXPECT_EQ(pdfInfo(pdf, "Pages"), QStringLiteral("4"));
    EXPECT_TRUE(pdfInfo(pdf, "Page size").startsWith(QStringLiteral("842 x 595 pts (A4)")))
        << pdfInfo(pdf, "Page size").toStdString();

    const Project project = test::demoProject();
    std::set<QString> pois;
    for (const QByteArray& bytes : readPlates(pdf, Paper::A4, 14, dir)) {
        const auto payload = parseDoorplatePayload(QString::fromUtf8(bytes));
        ASSERT_TRUE(payload.ok()) << bytes.toStdString();
        EXPECT_EQ(payload.value().widthMm, 40.0);
        const Poi* poi = project.find<Poi>(payload.value().poiId);
        ASSERT_TRUE(poi);
        EXPECT_EQ(payload.value().name, poi->name);
        EXPECT_EQ(payload.value().mapId, poi->mapId);
        pois.insert(poi->id);
    }
    EXPECT_EQ(pois.size(), 14u);
}

TEST(DoorplatesCli, SelectionSymbologyAndPaper) {
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("some.pdf"));
    const CliRun two =
        runWaymark({QStringLiteral("doorplates"), test::demoProjectPath(), QStringLiteral("--out"), pdf,
                    QStringLiteral("--poi"), QStringLiteral("Kitchen"), QStringLiteral("--poi"),
                    QStringLiteral("AMA Entrance")});
    ASSERT_EQ(two.exitCode, 0) << two.err.toStdString();
    EXPECT_EQ(two.out.count(QStringLiteral("verified  ")), 2);
    EXPECT_EQ(pdfInfo(pdf, "Pages"), QStringLiteral("1"));
    const auto payloads = readPlates(pdf, Paper::A4, 2, dir);
    EXPECT_TRUE(payloads[0].contains("\r\nX-WAYMARK-POI:poi-12\r\n"));
    EXPECT_TRUE(payloads[1].contains("\r\nX-WAYMARK-POI:poi-2\r\n"));

    const CliRun ground =
        runWaymark({QStringLiteral("doorplates"), test::demoProjectPath(), QStringLiteral("--out"), pdf,
                    QStringLiteral("--floor"), QStringLiteral("ground"), QStringLiteral("--symbology"),
                    QStringLiteral("qr"), QStringLiteral("--paper"), QStringLiteral("letter")});
    ASSERT_EQ(ground.exitCode, 0) << ground.err.toStdString();
    EXPECT_EQ(ground.out.count(QStringLiteral(": QR ")), 7) << ground.out.toStdString();
    EXPECT_EQ(pdfInfo(pdf, "Pages"), QStringLiteral("2"));
    EXPECT_TRUE(pdfInfo(pdf, "Page size").contains(QStringLiteral("(letter)")))
        << pdfInfo(pdf, "Page size").toStdString();

    for (const QStringList& bad : {QStringList{QStringLiteral("--poi"), QStringLiteral("Roof")},
                                   QStringList{QStringLiteral("--floor"), QStringLiteral("attic")}}) {
        const CliRun r = runWaymark(
            QStringList{QStringLiteral("doorplates"), test::demoProjectPath(), QStringLiteral("--out"), pdf} +
            bad);
        EXPECT_EQ(r.exitCode, 1) << bad.join(' ').toStdString();
        EXPECT_TRUE(r.err.contains(QStringLiteral("“Roof”")) || r.err.contains(QStringLiteral("“attic”")));
    }
    EXPECT_EQ(runWaymark({QStringLiteral("doorplates"), test::demoProjectPath()}).exitCode,
              2); // --out missing
    EXPECT_EQ(runWaymark({QStringLiteral("doorplates"), test::demoProjectPath(), QStringLiteral("--out"), pdf,
                          QStringLiteral("--paper"), QStringLiteral("a3")})
                  .exitCode,
              2);
}

TEST(DoorplatesCli, PayloadTooLargeNamesThePoiAndTheLimit) {
    QTemporaryDir dir;
    const QString project = editedDemo(dir, [](QJsonObject& root) {
        QJsonArray pois = root.value(QStringLiteral("pois")).toArray();
        QJsonObject kitchen = pois[11].toObject();
        kitchen.insert(QStringLiteral("description"), QString(3000, QLatin1Char('x')));
        pois[11] = kitchen;
        root.insert(QStringLiteral("pois"), pois);
    });
    const QString pdf = dir.filePath(QStringLiteral("out.pdf"));
    const CliRun r = runWaymark({QStringLiteral("doorplates"), project, QStringLiteral("--out"), pdf});
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_TRUE(r.err.contains(QStringLiteral("POI “Kitchen” (poi-12): its payload is too large")))
        << r.err.toStdString();
    EXPECT_TRUE(
        r.err.contains(QStringLiteral("Data Matrix, 144×144 (1558 data codewords, at most 1556 bytes)")));
    EXPECT_TRUE(r.err.contains(QStringLiteral("1 of 14 plate(s) failed; nothing written")));
    EXPECT_FALSE(QFile::exists(pdf));
}

TEST(DoorplatesCli, TemplateProblemsAndFallbacks) {
    QTemporaryDir dir;
    const QString project = editedDemo(dir, [](QJsonObject& root) {
        root.insert(
            QStringLiteral("doorplate_templates"),
            QJsonArray{QJsonObject{{QStringLiteral("id"), QStringLiteral("wide")},
                                   {QStringLiteral("name"), QStringLiteral("Too wide a code")},
                                   {QStringLiteral("code_x_mm"), 100}},
                       QJsonObject{{QStringLiteral("id"), QStringLiteral("plain")},
                                   {QStringLiteral("name"), QStringLiteral("Plain")},
                                   {QStringLiteral("font_family"), QStringLiteral("Frutiger Hospital")},
                                   {QStringLiteral("logo_path"), QStringLiteral("logo/missing.png")}}});
    });
    const QString pdf = dir.filePath(QStringLiteral("out.pdf"));
    const CliRun wide = runWaymark({QStringLiteral("doorplates"), project, QStringLiteral("--out"), pdf,
                                    QStringLiteral("--template"), QStringLiteral("wide")});
    EXPECT_EQ(wide.exitCode, 1);
    EXPECT_TRUE(wide.err.contains(QStringLiteral("the template “Too wide a code” does not fit the plate")))
        << wide.err.toStdString();
    EXPECT_TRUE(
        wide.err.contains(QStringLiteral("does not fit inside the margins of the 125.0 mm × 88.0 mm plate")));
    EXPECT_FALSE(QFile::exists(pdf));

    const CliRun plain = runWaymark({QStringLiteral("doorplates"), project, QStringLiteral("--out"), pdf,
                                     QStringLiteral("--template"), QStringLiteral("Plain"),
                                     QStringLiteral("--poi"), QStringLiteral("Kitchen")});
    EXPECT_EQ(plain.exitCode, 0) << plain.err.toStdString();
    EXPECT_TRUE(plain.err.contains(QStringLiteral("warning: font “Frutiger Hospital” is not installed; using "
                                                  "“DejaVu Sans”")));
    EXPECT_TRUE(plain.err.contains(QStringLiteral("warning: logo left out: ")));
    EXPECT_TRUE(QFile::exists(pdf));
    EXPECT_EQ(runWaymark({QStringLiteral("doorplates"), project, QStringLiteral("--out"), pdf,
                          QStringLiteral("--template"), QStringLiteral("nope")})
                  .exitCode,
              2);
}

TEST(DoorplatesCli, FailedVerificationExitsOneAndWritesOnlyWhenForced) {
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("fine.pdf"));
    const QStringList args{QStringLiteral("doorplates"), test::demoProjectPath(),
                           QStringLiteral("--out"),      pdf,
                           QStringLiteral("--poi"),      QStringLiteral("Kitchen"),
                           QStringLiteral("--width-mm"), QStringLiteral("6")};
    const CliRun refused = runWaymark(args);
    EXPECT_EQ(refused.exitCode, 1);
    EXPECT_TRUE(refused.out.contains(QStringLiteral("FAILED    Kitchen")));
    EXPECT_TRUE(refused.out.contains(QStringLiteral("zxing-cpp finds no readable code at 300 dpi")));
    EXPECT_FALSE(QFile::exists(pdf));
    const CliRun forced = runWaymark(args + QStringList{QStringLiteral("--force")});
    EXPECT_EQ(forced.exitCode, 1);
    EXPECT_TRUE(QFile::exists(pdf));
}

TEST(DoorplatesCli, CeilingMarkers) {
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("markers.pdf"));
    const CliRun r =
        runWaymark({QStringLiteral("markers"), test::demoProjectPath(), QStringLiteral("--out"), pdf});
    ASSERT_EQ(r.exitCode, 0) << r.err.toStdString();
    EXPECT_EQ(r.out.count(QStringLiteral("verified  ")), 8);
    EXPECT_TRUE(r.out.contains(QStringLiteral("OpenCV finds marker 12 at 300 dpi")));
    EXPECT_EQ(pdfInfo(pdf, "Pages"), QStringLiteral("8"));
    const CliRun one =
        runWaymark({QStringLiteral("markers"), test::demoProjectPath(), QStringLiteral("--out"), pdf,
                    QStringLiteral("--tag"), QStringLiteral("12"), QStringLiteral("--dictionary"),
                    QStringLiteral("apriltag_36h11")});
    ASSERT_EQ(one.exitCode, 0) << one.err.toStdString();
    EXPECT_TRUE(one.out.contains(QStringLiteral("ArUco apriltag_36h11 #12")));
    const CliRun small =
        runWaymark({QStringLiteral("markers"), test::demoProjectPath(), QStringLiteral("--out"), pdf,
                    QStringLiteral("--dictionary"), QStringLiteral("apriltag_16h5"), QStringLiteral("--tag"),
                    QStringLiteral("1")});
    EXPECT_EQ(small.exitCode, 0) << small.err.toStdString();
    const CliRun unknown =
        runWaymark({QStringLiteral("markers"), test::demoProjectPath(), QStringLiteral("--out"), pdf,
                    QStringLiteral("--tag"), QStringLiteral("99")});
    EXPECT_EQ(unknown.exitCode, 1);
    EXPECT_TRUE(unknown.err.contains(QStringLiteral("no switching node with tag id or name “99”")));
}

TEST(DoorplatesCli, TagInEveryFormatAtExactSize) {
    QTemporaryDir dir;
    const QString text = QStringLiteral("Røntgen, 60.1.46; https://hospital.example/xray");
    for (const char* suffix : {"png", "svg", "pdf"}) {
        const QString out = dir.filePath(QStringLiteral("tag.%1").arg(QLatin1String(suffix)));
        const CliRun r = runWaymark({QStringLiteral("tag"), text, QStringLiteral("--out"), out,
                                     QStringLiteral("--width-mm"), QStringLiteral("30")});
        ASSERT_EQ(r.exitCode, 0) << suffix << r.err.toStdString();
        EXPECT_TRUE(r.out.contains(QStringLiteral("verified  the tag: Data Matrix"))) << r.out.toStdString();
        ASSERT_TRUE(QFile::exists(out));
    }
    QByteArray read;
    ASSERT_EQ(test::runProgram(QStringLiteral("ZXingReader"),
                               {QStringLiteral("-bytes"), dir.filePath(QStringLiteral("tag.png"))}, &read),
              0);
    EXPECT_EQ(QString::fromUtf8(read), text);
    // The PDF's page is the tag with its quiet zone; the code in it is 30 mm wide.
    const QImage raster = test::rasterisePdfPage(dir.filePath(QStringLiteral("tag.pdf")), 1, 600);
    const QRect code = test::darkBoundingBox(raster, raster.rect());
    EXPECT_NEAR(code.width() * 25.4 / 600, 30.0, 0.1);
    EXPECT_TRUE(test::readFile(dir.filePath(QStringLiteral("tag.svg"))).contains("mm\""));

    const CliRun qr = runWaymark({QStringLiteral("tag"), text, QStringLiteral("--out"),
                                  dir.filePath(QStringLiteral("qr.png")), QStringLiteral("--width-mm"),
                                  QStringLiteral("30"), QStringLiteral("--symbology"), QStringLiteral("qr"),
                                  QStringLiteral("--ec"), QStringLiteral("H"), QStringLiteral("--quiet-zone"),
                                  QStringLiteral("4")});
    ASSERT_EQ(qr.exitCode, 0) << qr.err.toStdString();
    EXPECT_TRUE(qr.out.contains(QRegularExpression(QStringLiteral("the tag: QR \\d+-H, 30 mm"))))
        << qr.out.toStdString();

    const CliRun tiny = runWaymark({QStringLiteral("tag"), QString(600, QLatin1Char('a')),
                                    QStringLiteral("--out"), dir.filePath(QStringLiteral("tiny.png")),
                                    QStringLiteral("--width-mm"), QStringLiteral("6")});
    EXPECT_EQ(tiny.exitCode, 1);
    EXPECT_FALSE(QFile::exists(dir.filePath(QStringLiteral("tiny.png"))));
    const CliRun huge = runWaymark({QStringLiteral("tag"), QString(4000, QLatin1Char('\x7f')),
                                    QStringLiteral("--out"), dir.filePath(QStringLiteral("huge.png")),
                                    QStringLiteral("--width-mm"), QStringLiteral("100")});
    EXPECT_EQ(huge.exitCode, 1);
    EXPECT_TRUE(huge.err.contains(QStringLiteral("do not fit the largest Data Matrix, 144×144")))
        << huge.err.toStdString();
    EXPECT_EQ(runWaymark({QStringLiteral("tag"), text, QStringLiteral("--out"),
                          dir.filePath(QStringLiteral("t.bmp")), QStringLiteral("--width-mm"),
                          QStringLiteral("30")})
                  .exitCode,
              2);
}
