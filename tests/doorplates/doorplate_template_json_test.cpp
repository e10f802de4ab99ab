// Templates in the project file: the optional top-level "doorplate_templates".
#include "doorplate_test_support.h"

#include "io/project_file.h"
#include "support/test_files.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

#include <gtest/gtest.h>

using namespace waymark;

namespace {

DoorplateTemplate unusual() {
    DoorplateTemplate t = defaultDoorplateTemplate();
    t.id = QStringLiteral("ward-plate");
    t.name = QStringLiteral("Ward plate, “large”");
    t.widthMm = 150.5;
    t.heightMm = 99;
    t.marginLeftMm = 7;
    t.marginTopMm = 8;
    t.marginRightMm = 9;
    t.marginBottomMm = 10;
    t.headerHeightMm = 0;
    t.symbology = Symbology::Qr;
    t.codeWidthMm = 44.5;
    t.codeXMm = 12;
    t.codeYMm = 30;
    t.quietZoneModules = 4;
    t.dataMatrixSize = *DataMatrixSize::fromString(QStringLiteral("16x48"));
    t.qrErrorCorrection = QrErrorCorrection::Quartile;
    t.arucoDictionary = QStringLiteral("apriltag_36h11");
    t.fields = {PlateField::Name, PlateField::Url, PlateField::Description};
    t.fontFamily = QStringLiteral("DejaVu Serif");
    t.titlePt = 30;
    t.roomPt = 40;
    t.bodyPt = 12;
    t.logoPath = QStringLiteral("logos/hospital.svg");
    t.logoHeightMm = 20;
    t.accentColor = QStringLiteral("#aa3300");
    t.codePayload = CodePayload::Compact;
    return t;
}

QString firstError(const QJsonArray& templates) {
    QJsonObject root = QJsonDocument::fromJson(projectToJson(test::demoProject())).object();
    root.insert(QStringLiteral("doorplate_templates"), templates);
    const auto read = projectFromJson(QJsonDocument(root).toJson(), QStringLiteral("p.waymark"));
    return read.ok() ? QString() : read.error().toString();
}

} // namespace

TEST(DoorplateTemplateJson, RoundTripsThroughTheProjectFile) {
    Project project = test::demoProject();
    project.doorplateTemplates = {unusual(), defaultDoorplateTemplate(), defaultCeilingMarkerTemplate()};
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("p.waymark"));
    ASSERT_FALSE(writeProjectFile(path, project));
    const auto read = readProjectFile(path);
    ASSERT_TRUE(read.ok()) << read.error().toString().toStdString();
    EXPECT_EQ(read.value().doorplateTemplates, project.doorplateTemplates);
    EXPECT_EQ(read.value().pois, project.pois);
}

TEST(DoorplateTemplateJson, AbsentKeyIsNoTemplatesAndNothingIsWrittenForNone) {
    const Project project = test::demoProject();
    EXPECT_TRUE(project.doorplateTemplates.empty());
    EXPECT_FALSE(projectToJson(project).contains("doorplate_templates"));
    // The demo file is written byte for byte as before.
    EXPECT_EQ(projectToJson(project, test::demoProjectPath()), test::readFile(test::demoProjectPath()));
}

TEST(DoorplateTemplateJson, OnlyIdAndNameAreRequired) {
    QJsonObject root = QJsonDocument::fromJson(projectToJson(test::demoProject())).object();
    root.insert(QStringLiteral("doorplate_templates"),
                QJsonArray{QJsonObject{{QStringLiteral("id"), QStringLiteral("t")},
                                       {QStringLiteral("name"), QStringLiteral("T")},
                                       {QStringLiteral("code_width_mm"), 35}}});
    const auto read = projectFromJson(QJsonDocument(root).toJson(), QStringLiteral("p.waymark"));
    ASSERT_TRUE(read.ok());
    DoorplateTemplate expected = defaultDoorplateTemplate();
    expected.id = QStringLiteral("t");
    expected.name = QStringLiteral("T");
    expected.codeWidthMm = 35;
    EXPECT_EQ(read.value().doorplateTemplates.at(0), expected);
}

TEST(DoorplateTemplateJson, AnEmptyFieldListShowsNoText) {
    Project project = test::demoProject();
    DoorplateTemplate bare = defaultDoorplateTemplate();
    bare.fields.clear();
    project.doorplateTemplates = {bare};
    const auto read = projectFromJson(projectToJson(project), QStringLiteral("p.waymark"));
    ASSERT_TRUE(read.ok());
    EXPECT_TRUE(read.value().doorplateTemplates.at(0).fields.empty());
}

TEST(DoorplateTemplateJson, BadFieldsAreNamed) {
    const QJsonObject ok{{QStringLiteral("id"), QStringLiteral("a")},
                         {QStringLiteral("name"), QStringLiteral("A")}};
    auto with = [&](const char* key, const QJsonValue& value) {
        QJsonObject o = ok;
        o.insert(QLatin1String(key), value);
        return o;
    };
    struct Case {
        QJsonArray templates;
        const char* expect;
    };
    const Case cases[] = {
        {{with("symbology", QStringLiteral("pdf417"))},
         "field doorplate_templates[0]: symbology: unknown “pdf417”"},
        {{with("datamatrix_size", QStringLiteral("11x11"))},
         "field doorplate_templates[0]: datamatrix_size: “11x11” is not square"},
        {{with("qr_error_correction", QStringLiteral("X"))}, "qr_error_correction: “X” is not L, M, Q or H"},
        {{with("aruco_dictionary", QStringLiteral("9x9"))}, "aruco_dictionary: unknown “9x9”"},
        {{with("fields", QJsonArray{QStringLiteral("name"), QStringLiteral("fax")})},
         "field doorplate_templates[0]: fields[1]: expected one of organization, room"},
        {{with("margins_mm", QJsonArray{1, 2, 3})}, "margins_mm: expected [left, top, right, bottom]"},
        {{with("code_width_mm", QStringLiteral("wide"))},
         "field doorplate_templates[0].code_width_mm: expected a number"},
        {{with("quiet_zone_modules", 2.5)}, "quiet_zone_modules: expected a whole number"},
        {{with("code_payload", QStringLiteral("tiny"))},
         "code_payload: unknown “tiny” (expected full or compact)"},
        {{ok, ok}, "field doorplate_templates[1]: id: “a” is used by another template"},
        {{QJsonObject{{QStringLiteral("name"), QStringLiteral("no id")}}},
         "doorplate_templates[0].id: missing"},
        {{QStringLiteral("not an object")}, "doorplate_templates[0]: expected an object"},
    };
    for (const Case& c : cases) {
        const QString error = firstError(c.templates);
        EXPECT_TRUE(error.contains(QString::fromUtf8(c.expect))) << c.expect << " <- " << error.toStdString();
    }
}
