#include "model/doorplate_payload.h"
#include "model/vcard.h"

#include "support/test_files.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace waymark;

namespace {

Poi xray() {
    Poi poi;
    poi.id = QStringLiteral("poi-7");
    poi.name = QStringLiteral("Røntgen");
    poi.mapId = QStringLiteral("icu");
    poi.department = QStringLiteral("Radiology; imaging");
    poi.room = QStringLiteral("60.1.46");
    poi.phone = QStringLiteral("+45 3863 5046");
    poi.email = QStringLiteral("xray@hospital.example");
    poi.url = QStringLiteral("https://hospital.example/røntgen?a=1,2;b");
    poi.hours = QStringLiteral("Mon-Fri 08:00-16:00");
    poi.description = QStringLiteral("Ring the bell,\nthen wait; \\ thanks");
    return poi;
}

} // namespace

TEST(DoorplatePayload, FromPoiIsTheExpectedVCard) {
    Project project;
    project.name = QStringLiteral("Bispebjerg Hospital, building 60");
    const DoorplatePayload p = payloadForPoi(project, xray(), 40.0);
    EXPECT_EQ(p.note, QStringLiteral("Hours: Mon-Fri 08:00-16:00\nRing the bell,\nthen wait; \\ thanks"));
    EXPECT_EQ(
        doorplatePayloadText(p),
        QStringLiteral("BEGIN:VCARD\r\n"
                       "VERSION:3.0\r\n"
                       "N:Røntgen;;;;\r\n"
                       "FN:Røntgen\r\n"
                       "ORG:Bispebjerg Hospital\\, building 60;Radiology\\; imaging\r\n"
                       "ADR;TYPE=WORK:;60.1.46;;;;;\r\n"
                       "TEL;TYPE=WORK,VOICE:+45 3863 5046\r\n"
                       "EMAIL;TYPE=INTERNET:xray@hospital.example\r\n"
                       "URL:https://hospital.example/røntgen?a=1,2;b\r\n"
                       "NOTE:Hours: Mon-Fri 08:00-16:00\\nRing the bell\\,\\nthen wait\\; \\\\ thanks\r\n"
                       "X-WAYMARK-POI:poi-7\r\n"
                       "X-WAYMARK-MAP:icu\r\n"
                       "X-WAYMARK-WIDTH-MM:40\r\n"
                       "END:VCARD\r\n"));
}

TEST(DoorplatePayload, RoundTripsEdgeCases) {
    DoorplatePayload base;
    base.poiId = QStringLiteral("poi-1");
    base.widthMm = 37.5;
    std::vector<DoorplatePayload> cases;
    auto with = [&](auto set) {
        DoorplatePayload p = base;
        set(p);
        cases.push_back(p);
    };
    with([](DoorplatePayload& p) { p.name = QStringLiteral("Røntgen"); });
    with([](DoorplatePayload& p) { p.name = QStringLiteral("Ward 3, east wing"); });
    with([](DoorplatePayload& p) { p.name = QStringLiteral("Lab; B"); });
    with([](DoorplatePayload& p) { p.name = QStringLiteral("Two\nlines"); });
    with([](DoorplatePayload& p) { p.name = QStringLiteral("back\\slash\\"); });
    with([](DoorplatePayload& p) { p.name = QStringLiteral("Ω ≠ 😷 中文"); });
    with([](DoorplatePayload& p) { p.department = QStringLiteral("only a department; no hospital"); });
    with([](DoorplatePayload& p) { p.organization = QStringLiteral("Only, a hospital"); });
    with([](DoorplatePayload& p) {
        p.name = QStringLiteral(":colon: at the start");
        p.room = QStringLiteral("1;2,3");
        p.phone = QStringLiteral("+45 1");
        p.email = QStringLiteral("a,b@example");
        p.url = QStringLiteral("http://x/;,\\");
        p.note = QStringLiteral("\n\nleading newlines\r\n");
        p.mapId = QStringLiteral("map;1");
        p.poiId = QStringLiteral("poi,2");
        p.widthMm = 12.25;
    });
    for (const DoorplatePayload& p : cases) {
        const QString text = doorplatePayloadText(p);
        const auto parsed = parseDoorplatePayload(text);
        ASSERT_TRUE(parsed.ok()) << parsed.error().toString().toStdString();
        DoorplatePayload expected = p;
        expected.note.replace(QStringLiteral("\r\n"), QStringLiteral("\n"));
        EXPECT_EQ(parsed.value(), expected) << text.toStdString();
    }
}

TEST(DoorplatePayload, EmptyFieldsAreLeftOut) {
    DoorplatePayload p;
    p.name = QStringLiteral("Kitchen");
    p.poiId = QStringLiteral("poi-12");
    p.widthMm = 30;
    const QString text = doorplatePayloadText(p);
    for (const char* absent : {"ORG", "ADR", "TEL", "EMAIL", "URL", "NOTE", "X-WAYMARK-MAP"})
        EXPECT_FALSE(text.contains(QStringLiteral("\r\n%1").arg(QLatin1String(absent)))) << absent;
    EXPECT_TRUE(text.contains(QStringLiteral("\r\nX-WAYMARK-WIDTH-MM:30\r\n")));
}

TEST(DoorplatePayload, RefusesCardsThatAreNotDoorplates) {
    const auto noPoi = parseDoorplatePayload(
        QStringLiteral("BEGIN:VCARD\r\nVERSION:3.0\r\nFN:x\r\nX-WAYMARK-WIDTH-MM:40\r\nEND:VCARD\r\n"));
    ASSERT_FALSE(noPoi.ok());
    EXPECT_EQ(noPoi.error().location, QStringLiteral("X-WAYMARK-POI"));
    for (const char* width : {"0", "-3", "wide", "nan"}) {
        const auto bad = parseDoorplatePayload(
            QStringLiteral(
                "BEGIN:VCARD\r\nVERSION:3.0\r\nX-WAYMARK-POI:p\r\nX-WAYMARK-WIDTH-MM:%1\r\nEND:VCARD\r\n")
                .arg(QLatin1String(width)));
        ASSERT_FALSE(bad.ok()) << width;
        EXPECT_EQ(bad.error().location, QStringLiteral("X-WAYMARK-WIDTH-MM")) << width;
    }
    EXPECT_FALSE(parseDoorplatePayload(QStringLiteral("not a vcard")).ok());
}

TEST(DoorplatePayload, FormatsWidths) {
    EXPECT_EQ(formatWidthMm(40.0), QStringLiteral("40"));
    EXPECT_EQ(formatWidthMm(37.5), QStringLiteral("37.5"));
    EXPECT_EQ(formatWidthMm(12.25), QStringLiteral("12.25"));
    EXPECT_EQ(formatWidthMm(12.254), QStringLiteral("12.25"));
    EXPECT_EQ(formatWidthMm(100.0), QStringLiteral("100"));
}

TEST(DoorplatePayload, LongFieldsAreFoldedAndAnIndependentReaderReadsThem) {
    // A phone-like reader: python3-vobject (contact apps' and CardDAV servers' parser), which unfolds.
    Poi poi = xray();
    poi.name = QStringLiteral("Røntgen og ultralyd, Bispebjerg 😷 afsnit for billeddiagnostik øst");
    poi.url = QStringLiteral("https://hospital.example/afdelinger/billeddiagnostik/røntgen-og-ultralyd");
    poi.description = QStringLiteral("Henvendelse i skranken ved indgang 7; ring på klokken og vent, "
                                     "så kommer en sygeplejerske og henter dig. Tak!");
    Project project;
    project.name = QStringLiteral("Bispebjerg Hospital, building 60");
    const DoorplatePayload p = payloadForPoi(project, poi, 40.0);
    const QString text = doorplatePayloadText(p);
    for (const QByteArray& line : text.toUtf8().split('\n'))
        EXPECT_LE(line.size(), 76) << line.toStdString(); // 75 octets and the CR
    EXPECT_TRUE(text.contains(QStringLiteral("\r\n "))) << "nothing was folded";

    const auto back = parseDoorplatePayload(text);
    ASSERT_TRUE(back.ok()) << back.error().toString().toStdString();
    EXPECT_EQ(back.value(), p);

    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("plate.vcf"));
    test::writeFile(file, text.toUtf8());
    QProcess python;
    python.start(QStringLiteral("/usr/bin/python3"),
                 {test::sourcePath(QStringLiteral("tests/model/read_vcard.py")), file});
    ASSERT_TRUE(python.waitForFinished(30000));
    ASSERT_EQ(python.exitCode(), 0) << python.readAllStandardError().toStdString();
    const QJsonObject read = QJsonDocument::fromJson(python.readAllStandardOutput()).object();
    auto first = [&](const char* name) { return read.value(QLatin1String(name)).toArray().at(0); };
    EXPECT_EQ(first("FN").toString(), poi.name);
    EXPECT_EQ(first("N").toArray().at(0).toString(), poi.name);
    EXPECT_EQ(first("ORG").toArray().at(0).toString(), project.name);
    EXPECT_EQ(first("ORG").toArray().at(1).toString(), poi.department);
    EXPECT_EQ(first("ADR").toArray().at(1).toString(), poi.room);
    EXPECT_EQ(first("TEL").toString(), poi.phone);
    EXPECT_EQ(first("EMAIL").toString(), poi.email);
    EXPECT_EQ(first("URL").toString(), poi.url);
    EXPECT_EQ(first("NOTE").toString(), QStringLiteral("Hours: %1\n%2").arg(poi.hours, poi.description));
    EXPECT_EQ(first("X-WAYMARK-POI").toString(), poi.id);
    EXPECT_EQ(first("X-WAYMARK-WIDTH-MM").toString(), QStringLiteral("40"));
}

TEST(DoorplatePayload, CompactCarriesTheNameAndTheWaymarkFieldsOnly) {
    Project project;
    project.name = QStringLiteral("Bispebjerg Hospital");
    const QString text = doorplatePayloadText(payloadForPoi(project, xray(), 150, CodePayload::Compact));
    // Read back by the vCard reader: nothing of the contact but the name.
    auto card = parseVCard(text);
    ASSERT_TRUE(card);
    QStringList names;
    for (const VCardProperty& p : card.value().properties)
        names << p.name;
    EXPECT_EQ(names, (QStringList{QStringLiteral("N"), QStringLiteral("FN"), QStringLiteral("X-WAYMARK-POI"),
                                  QStringLiteral("X-WAYMARK-MAP"), QStringLiteral("X-WAYMARK-WIDTH-MM")}));
    auto parsed = parseDoorplatePayload(text);
    ASSERT_TRUE(parsed);
    EXPECT_EQ(parsed.value().poiId, QStringLiteral("poi-7"));
    EXPECT_EQ(parsed.value().widthMm, 150.0);
    EXPECT_LT(text.toUtf8().size() * 2,
              doorplatePayloadText(payloadForPoi(project, xray(), 150)).toUtf8().size());
}
