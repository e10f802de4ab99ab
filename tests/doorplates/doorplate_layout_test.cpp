// Plate layout: what goes where, and the bad input the issue names (payload too large, missing font or
// logo, a template that does not fit).
#include "doorplate_test_support.h"
#include "support/test_files.h"

#include "io/doorplate.h"
#include "model/doorplate_payload.h"

#include <QFontMetricsF>
#include <QImage>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace waymark;

namespace {

QStringList allPois(const Project& p) {
    QStringList ids;
    for (const Poi& poi : p.pois)
        ids << poi.id;
    return ids;
}

QRectF textBox(const PlateText& t) {
    const QFontMetricsF m(plateFont(t.family, t.pt, t.bold));
    return QRectF(t.baselineMm.x(), t.baselineMm.y() - m.ascent() / kTextUnitsPerMm,
                  m.horizontalAdvance(t.text) / kTextUnitsPerMm, m.height() / kTextUnitsPerMm);
}

bool anyContains(const QStringList& list, const QString& text) {
    for (const QString& s : list)
        if (s.contains(text))
            return true;
    return false;
}

} // namespace

TEST(DoorplateLayout, DemoPlatesFitWithTheirTextClearOfTheCode) {
    const Project project = test::demoProject();
    const DoorplateBatch batch =
        layoutDoorplates(project, test::demoProjectPath(), defaultDoorplateTemplate(), allPois(project));
    EXPECT_TRUE(batch.errors.isEmpty());
    EXPECT_TRUE(batch.warnings.isEmpty()) << batch.warnings.join(QLatin1Char('\n')).toStdString();
    ASSERT_EQ(batch.plates.size(), 14u);
    for (const Doorplate& plate : batch.plates) {
        ASSERT_TRUE(plate.printable()) << plate.label.toStdString();
        EXPECT_TRUE(plate.warnings.isEmpty()) << plate.warnings.join(QLatin1Char('\n')).toStdString();
        const QRectF sheet(QPointF(0, 0), plate.sizeMm);
        EXPECT_EQ(plate.codeMm, QRectF(79, 28, 40, 40));
        EXPECT_TRUE(sheet.contains(plate.quietZoneMm()));
        EXPECT_GE(plate.quietZoneMm().top(), plate.headerMm.bottom());
        // What the code carries is the POI's payload, with the printed width.
        const auto payload = parseDoorplatePayload(QString::fromUtf8(plate.payload));
        ASSERT_TRUE(payload.ok());
        EXPECT_EQ(payload.value().poiId, plate.itemId);
        EXPECT_EQ(payload.value().widthMm, 40.0);
        EXPECT_EQ(payload.value().organization, project.name);
        bool nameShown = false, captionShown = false;
        for (const PlateText& text : plate.texts) {
            const QRectF box = textBox(text);
            EXPECT_TRUE(sheet.contains(box)) << text.text.toStdString();
            EXPECT_FALSE(box.intersects(plate.quietZoneMm()))
                << text.text.toStdString() << " on " << plate.label.toStdString();
            nameShown = nameShown || plate.label.startsWith(text.text);
            captionShown =
                captionShown || text.text == QStringLiteral("40 mm · %1").arg(plate.symbol.description);
        }
        EXPECT_TRUE(nameShown) << plate.label.toStdString();
        EXPECT_TRUE(captionShown) << plate.label.toStdString();
    }
}

TEST(DoorplateLayout, PayloadTooLargeNamesThePoiAndTheLimit) {
    Project project = test::demoProject();
    project.pois[2].description = QString(2000, QLatin1Char('x'));
    const DoorplateBatch batch = layoutDoorplates(project, {}, defaultDoorplateTemplate(), allPois(project));
    ASSERT_EQ(batch.plates.size(), 14u);
    const Doorplate& plate = batch.plates[2];
    EXPECT_FALSE(plate.printable());
    EXPECT_EQ(plate.label, project.pois[2].name);
    ASSERT_EQ(plate.errors.size(), 1);
    EXPECT_TRUE(plate.errors.front().contains(QStringLiteral("too large")));
    EXPECT_TRUE(plate.errors.front().contains(QStringLiteral("144×144")))
        << plate.errors.front().toStdString();
    EXPECT_TRUE(plate.errors.front().contains(QStringLiteral("at most 1556 bytes")));
    EXPECT_FALSE(batch.printable());
    EXPECT_TRUE(batch.plates[1].printable());
}

TEST(DoorplateLayout, MissingFontAndLogoFallBackWithAWarning) {
    const Project project = test::demoProject();
    DoorplateTemplate t = defaultDoorplateTemplate();
    t.fontFamily = QStringLiteral("No Such Font Family 9000");
    t.logoPath = QStringLiteral("logos/missing.svg");
    const DoorplateBatch batch =
        layoutDoorplates(project, test::demoProjectPath(), t, {QStringLiteral("poi-1")});
    ASSERT_EQ(batch.plates.size(), 1u);
    EXPECT_TRUE(batch.plates[0].printable());
    EXPECT_TRUE(
        anyContains(batch.warnings, QStringLiteral("font “No Such Font Family 9000” is not installed; "
                                                   "using “DejaVu Sans”")));
    EXPECT_TRUE(anyContains(batch.warnings, QStringLiteral("logo left out")));
    EXPECT_TRUE(anyContains(batch.warnings, QStringLiteral("logos/missing.svg: no such file")));
    EXPECT_FALSE(batch.plates[0].logo);
    for (const PlateText& text : batch.plates[0].texts)
        EXPECT_EQ(text.family, QStringLiteral("DejaVu Sans"));
}

TEST(DoorplateLayout, LogoRelativeToTheProjectGoesInTheHeader) {
    QTemporaryDir dir;
    QImage logo(200, 100, QImage::Format_RGB32);
    logo.fill(Qt::red);
    ASSERT_TRUE(logo.save(dir.filePath(QStringLiteral("logo.png"))));
    test::writeFile(dir.filePath(QStringLiteral("broken.png")), "not a png");
    DoorplateTemplate t = defaultDoorplateTemplate();
    t.logoPath = QStringLiteral("logo.png");
    const QString projectPath = dir.filePath(QStringLiteral("p.waymark"));
    const DoorplateBatch batch =
        layoutDoorplates(test::demoProject(), projectPath, t, {QStringLiteral("poi-1")});
    EXPECT_TRUE(batch.warnings.isEmpty()) << batch.warnings.join(QLatin1Char('\n')).toStdString();
    const Doorplate& plate = batch.plates.at(0);
    ASSERT_TRUE(plate.logo);
    EXPECT_DOUBLE_EQ(plate.logoMm.height(), 13.0);
    EXPECT_DOUBLE_EQ(plate.logoMm.width(), 26.0);
    EXPECT_TRUE(plate.headerMm.contains(plate.logoMm));
    for (const PlateText& text : plate.texts)
        EXPECT_FALSE(textBox(text).intersects(plate.logoMm)) << text.text.toStdString();

    t.logoPath = QStringLiteral("broken.png");
    const DoorplateBatch bad =
        layoutDoorplates(test::demoProject(), projectPath, t, {QStringLiteral("poi-1")});
    EXPECT_TRUE(anyContains(bad.warnings, QStringLiteral("cannot read the image")))
        << bad.warnings.join(QLatin1Char('\n')).toStdString();
}

TEST(DoorplateLayout, TemplateThatDoesNotFitIsRefusedWithTheReason) {
    DoorplateTemplate t = defaultDoorplateTemplate();
    t.codeXMm = 100; // the 40 mm code would stick out of the 125 mm plate
    const DoorplateBatch batch = layoutDoorplates(test::demoProject(), {}, t, {QStringLiteral("poi-1")});
    EXPECT_TRUE(batch.plates.empty());
    EXPECT_FALSE(batch.printable());
    ASSERT_FALSE(batch.errors.isEmpty());
    EXPECT_TRUE(batch.errors.front().contains(QStringLiteral("does not fit inside the margins")));
    // An ArUco template does not make doorplates, nor a doorplate template ceiling markers.
    EXPECT_FALSE(
        layoutDoorplates(test::demoProject(), {}, defaultCeilingMarkerTemplate(), {}).errors.isEmpty());
    EXPECT_FALSE(
        layoutCeilingMarkers(test::demoProject(), {}, defaultDoorplateTemplate(), {}).errors.isEmpty());
}

TEST(DoorplateLayout, QuietZoneIsCheckedPerPlate) {
    DoorplateTemplate t = defaultDoorplateTemplate();
    t.codeYMm = 23; // 2 mm below the header: room for 2 modules of 0.56 mm
    const Project project = test::demoProject();
    EXPECT_TRUE(layoutDoorplates(project, {}, t, {QStringLiteral("poi-1")}).printable());
    t.symbology = Symbology::Qr;
    t.quietZoneModules = 4; // QR's own rule: 4 modules of 0.5 mm reach into the header
    const DoorplateBatch qr = layoutDoorplates(project, {}, t, {QStringLiteral("poi-1")});
    ASSERT_EQ(qr.plates.size(), 1u);
    EXPECT_FALSE(qr.plates[0].printable());
    EXPECT_TRUE(anyContains(qr.plates[0].errors, QStringLiteral("overlaps the header band")))
        << qr.plates[0].errors.join(QLatin1Char('\n')).toStdString();
}

TEST(DoorplateLayout, LongTextIsSetSmallerThenShortenedWithAWarning) {
    Project project = test::demoProject();
    project.pois[0].name =
        QStringLiteral("Department of Extraordinarily Long Names and Even Longer Titles, Annex");
    project.pois[0].email = QStringLiteral("a-very-long-mailbox-name-indeed@a-very-long-domain.example");
    const DoorplateBatch batch =
        layoutDoorplates(project, {}, defaultDoorplateTemplate(), {QStringLiteral("poi-1")});
    const Doorplate& plate = batch.plates.at(0);
    EXPECT_TRUE(plate.printable());
    EXPECT_TRUE(anyContains(plate.warnings, QStringLiteral("the name shortened to fit")));
    EXPECT_TRUE(anyContains(plate.warnings, QStringLiteral("the e-mail address shortened to fit")));
    double titlePt = 0;
    for (const PlateText& text : plate.texts)
        if (text.bold && text.color == QStringLiteral("#1a1a1a"))
            titlePt = text.pt;
    EXPECT_NEAR(titlePt, defaultDoorplateTemplate().titlePt * 0.7, 0.01);
}

TEST(DoorplateLayout, QrTemplatesAndCeilingMarkers) {
    const Project project = test::demoProject();
    DoorplateTemplate qr = defaultDoorplateTemplate();
    qr.symbology = Symbology::Qr;
    qr.qrErrorCorrection = QrErrorCorrection::Low;
    const DoorplateBatch plates = layoutDoorplates(project, {}, qr, {QStringLiteral("poi-4")});
    ASSERT_TRUE(plates.printable()) << plates.plates[0].errors.join(QLatin1Char('\n')).toStdString();
    EXPECT_TRUE(plates.plates[0].symbol.description.startsWith(QStringLiteral("QR ")));

    QStringList nodes;
    for (const SwitchingNode& s : project.switchingNodes)
        nodes << s.id;
    const DoorplateBatch markers = layoutCeilingMarkers(project, {}, defaultCeilingMarkerTemplate(), nodes);
    ASSERT_EQ(markers.plates.size(), 8u);
    for (const Doorplate& m : markers.plates) {
        ASSERT_TRUE(m.printable()) << m.errors.join(QLatin1Char('\n')).toStdString();
        EXPECT_EQ(m.symbol.description, QStringLiteral("ArUco 4x4_50 #%1").arg(m.markerId));
        // The id in plain text under the marker.
        bool idShown = false;
        for (const PlateText& text : m.texts)
            idShown = idShown ||
                      (text.text == QString::number(m.markerId) && textBox(text).top() > m.codeMm.bottom());
        EXPECT_TRUE(idShown) << m.markerId;
    }
    Project big = project;
    big.switchingNodes[0].tagId = 77;
    const DoorplateBatch beyond = layoutCeilingMarkers(big, {}, defaultCeilingMarkerTemplate(), nodes);
    EXPECT_TRUE(anyContains(beyond.plates[0].errors,
                            QStringLiteral("tag id 77 is not in the ArUco dictionary 4x4_50")));
}

TEST(DoorplateLayout, SelectsPoisByNameAndFloor) {
    const Project project = test::demoProject();
    EXPECT_EQ(selectPois(project, {}, {}).value().size(), 14);
    EXPECT_EQ(selectPois(project, {}, QStringLiteral("ground")).value().size(), 7);
    EXPECT_EQ(selectPois(project, {}, QStringLiteral("1st floor")).value().size(), 7);
    EXPECT_EQ(selectPois(project, {QStringLiteral("Kitchen"), QStringLiteral("AMA Entrance")}, {}).value(),
              (QStringList{QStringLiteral("poi-12"), QStringLiteral("poi-2")}));
    const auto unknown = selectPois(project, {QStringLiteral("Roof")}, {});
    ASSERT_FALSE(unknown.ok());
    EXPECT_EQ(unknown.error().message, QStringLiteral("no POI named “Roof”"));
    EXPECT_FALSE(selectPois(project, {}, QStringLiteral("attic")).ok());
    EXPECT_EQ(selectSwitchingNodes(project, {}, QStringLiteral("ground")).value().size(), 4);
    EXPECT_EQ(selectSwitchingNodes(project, {QStringLiteral("12")}, {}).value(),
              QStringList{QStringLiteral("sn-12")});
    EXPECT_FALSE(selectSwitchingNodes(project, {QStringLiteral("99")}, {}).ok());
}
