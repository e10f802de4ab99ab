// Verification: a plate passes only when its rendered code gives back exactly its payload.
#include "doorplate_test_support.h"

#include "io/doorplate_verifier.h"
#include "model/scan_range.h"

#include <gtest/gtest.h>

#include <algorithm>

using namespace waymark;

namespace {

std::vector<Doorplate> demoPlates(const DoorplateTemplate& t = defaultDoorplateTemplate(),
                                  const Project& project = test::demoProject()) {
    QStringList ids;
    for (const Poi& poi : project.pois)
        ids << poi.id;
    return layoutDoorplates(project, {}, t, ids).plates;
}

} // namespace

TEST(DoorplateVerifier, DemoPlatesReadBackWithBothReaders) {
    for (CodeReader reader : {CodeReader::Zxing, CodeReader::Libdmtx}) {
        std::vector<Doorplate> plates = demoPlates();
        VerifyOptions options;
        options.reader = reader;
        verifyPlates(plates, options);
        for (const Doorplate& p : plates) {
            EXPECT_EQ(p.verification.status, PlateVerification::Status::Passed)
                << toString(reader).toStdString() << ": " << p.label.toStdString() << ": "
                << p.verification.message.toStdString();
            EXPECT_TRUE(p.verification.message.contains(
                QStringLiteral(
                    "reads the %1 payload bytes back at 300 dpi (X-WAYMARK-POI %2, X-WAYMARK-WIDTH-MM 40)")
                    .arg(p.payload.size())
                    .arg(p.itemId)))
                << p.verification.message.toStdString();
            EXPECT_GT(p.verification.range.farthestM, p.verification.range.nearestM);
        }
    }
}

TEST(DoorplateVerifier, FoldedCardsReadBackWithBothReaders) {
    // Long names, notes and addresses: vCard lines over 75 octets are folded (RFC 2425 §5.8.1), and the
    // codes carry the folded text byte for byte.
    Project project = test::demoProject();
    for (Poi& poi : project.pois) {
        poi.name += QStringLiteral(" — afsnit for røntgen og ultralyd, indgang øst");
        poi.description = QStringLiteral("Henvendelse i skranken; ring på klokken og vent, så kommer en "
                                         "sygeplejerske og henter dig. Tak! 😷");
    }
    for (CodeReader reader : {CodeReader::Zxing, CodeReader::Libdmtx}) {
        std::vector<Doorplate> plates = demoPlates(defaultDoorplateTemplate(), project);
        VerifyOptions options;
        options.reader = reader;
        verifyPlates(plates, options);
        int folded = 0;
        for (const Doorplate& p : plates) {
            folded += p.payload.contains("\r\n ");
            if (!p.printable())
                continue; // a payload too large for the template is refused before it is verified
            EXPECT_EQ(p.verification.status, PlateVerification::Status::Passed)
                << toString(reader).toStdString() << ": " << p.label.toStdString() << ": "
                << p.verification.message.toStdString();
        }
        EXPECT_EQ(folded, int(plates.size()));
        EXPECT_GT(
            std::count_if(plates.begin(), plates.end(), [](const Doorplate& p) { return p.printable(); }), 5);
    }
}

TEST(DoorplateVerifier, QrPlatesReadBack) {
    DoorplateTemplate t = defaultDoorplateTemplate();
    t.symbology = Symbology::Qr;
    t.qrErrorCorrection = QrErrorCorrection::Low;
    std::vector<Doorplate> plates = demoPlates(t);
    verifyPlates(plates);
    for (const Doorplate& p : plates)
        EXPECT_EQ(p.verification.status, PlateVerification::Status::Passed)
            << p.verification.message.toStdString();
}

TEST(DoorplateVerifier, ACodeTooFineForThePrinterFails) {
    DoorplateTemplate t = defaultDoorplateTemplate();
    t.codeWidthMm = 6; // 72 modules of 0.08 mm: one dot each at 300 dpi
    std::vector<Doorplate> plates = demoPlates(t);
    Doorplate& plate = plates.at(0);
    ASSERT_TRUE(plate.printable());
    verifyPlate(plate);
    EXPECT_EQ(plate.verification.status, PlateVerification::Status::Failed);
    EXPECT_EQ(plate.verification.message, QStringLiteral("zxing-cpp finds no readable code at 300 dpi"));
    // The same code, rendered at 1200 dpi, is fine: it is the resolution, not the code.
    VerifyOptions fine;
    fine.dpi = 1200;
    verifyPlate(plate, fine);
    EXPECT_EQ(plate.verification.status, PlateVerification::Status::Passed)
        << plate.verification.message.toStdString();
}

TEST(DoorplateVerifier, ACodeThatSaysSomethingElseFails) {
    std::vector<Doorplate> plates = demoPlates();
    Doorplate& plate = plates.at(0);
    const QByteArray encoded = plate.payload;
    plate.payload.replace("poi-1", "poi-9"); // the plate claims one payload, its code carries another
    verifyPlate(plate);
    EXPECT_EQ(plate.verification.status, PlateVerification::Status::Failed);
    EXPECT_TRUE(
        plate.verification.message.contains(QStringLiteral("differ from the %1-byte payload from byte %2 on")
                                                .arg(encoded.size())
                                                .arg(encoded.indexOf("poi-1") + 4)))
        << plate.verification.message.toStdString();

    // A card that reads back but states another width than the code is printed at would mislead a robot.
    Doorplate resized = plates.at(2);
    resized.codeMm.setSize(QSizeF(36, 36));
    verifyPlate(resized);
    EXPECT_EQ(resized.verification.status, PlateVerification::Status::Failed);
    EXPECT_TRUE(resized.verification.message.endsWith(
        QStringLiteral("but they name POI poi-3 at 40 mm; the plate is poi-3, its code 36 mm")))
        << resized.verification.message.toStdString();

    Doorplate unprintable = plates.at(1);
    unprintable.errors << QStringLiteral("its payload is too large");
    verifyPlate(unprintable);
    EXPECT_EQ(unprintable.verification.status, PlateVerification::Status::Failed);
}

TEST(DoorplateVerifier, CeilingMarkersAreDetectedWithTheirIdOnly) {
    const Project project = test::demoProject();
    DoorplateBatch batch = layoutCeilingMarkers(project, {}, defaultCeilingMarkerTemplate(),
                                                {QStringLiteral("sn-1"), QStringLiteral("sn-12")});
    verifyPlates(batch.plates);
    for (const Doorplate& p : batch.plates)
        EXPECT_EQ(p.verification.status, PlateVerification::Status::Passed)
            << p.verification.message.toStdString();
    Doorplate wrong = batch.plates.at(1);
    wrong.markerId = 13;
    verifyPlate(wrong);
    EXPECT_EQ(wrong.verification.status, PlateVerification::Status::Failed);
    EXPECT_EQ(wrong.verification.message, QStringLiteral("OpenCV finds marker(s) 12, expected 13 only"));
}

TEST(ScanRange, FollowsTheStatedRule) {
    const ReferenceCamera camera; // 640 × 480, 60°, 3 px per module
    const double f = 320.0 / std::tan(30.0 * 3.14159265358979 / 180.0);
    EXPECT_NEAR(camera.focalLengthPx(), f, 1e-9);
    const ScanRange r = scanRange(0.5, 40.0, camera);
    EXPECT_NEAR(r.nearestM, 0.040 * f / 480, 1e-12);   // 40 mm across the 480 px height
    EXPECT_NEAR(r.farthestM, 0.0005 * f / 3.0, 1e-12); // 0.5 mm module on 3 px
    // Twice the module, twice as far.
    EXPECT_NEAR(scanRange(1.0, 40.0, camera).farthestM, 2 * r.farthestM, 1e-12);
}
