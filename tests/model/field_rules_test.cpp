// What the editor refuses at a field. The e-mail cases are the WHATWG HTML standard's own examples and
// the ones browsers reject; the phone numbers are written as ITU-T E.123 shows them.
#include "model/field_rules.h"

#include <gtest/gtest.h>

using namespace waymark;

TEST(FieldRules, EmailAddressesAsTheHtmlStandardDefinesThem) {
    for (const char* good :
         {"ward.7@hospital.example", "a@b", "first.last+tag@sub.domain-1.dk", "x@localhost"})
        EXPECT_TRUE(isValidEmail(QString::fromUtf8(good))) << good;
    for (const char* bad :
         {"not an email", "@hospital.dk", "ward7@", "a@@b.dk", "a@-b.dk", "a b@c.dk", "a@b.dk."})
        EXPECT_FALSE(isValidEmail(QString::fromUtf8(bad))) << bad;
}

TEST(FieldRules, PhoneNumbersAsPeopleWriteThem) {
    for (const char* good :
         {"+45 3531 2000", "(0)35 31 20 00", "35-31-20-00", "+1 212 650.5000 ext. 12", "112"})
        EXPECT_TRUE(isValidPhone(QString::fromUtf8(good))) << good;
    for (const char* bad : {"call me maybe", "12", "+45 35+31", "3531 2000 or 3531 2001", "ward 7"})
        EXPECT_FALSE(isValidPhone(QString::fromUtf8(bad))) << bad;
}

TEST(FieldRules, NamesAndPoses) {
    Project project;
    LocalMap map;
    map.id = QStringLiteral("m");
    map.name = QStringLiteral("Ward");
    map.grid = std::make_shared<OccupancyGrid>(420, 100, 0.1, Pose2D{0, 0, 0}, std::int8_t(0)); // 42 m × 10 m
    project.maps.push_back(map);
    Poi a;
    a.id = QStringLiteral("a");
    a.name = QStringLiteral("Pharmacy");
    a.mapId = QStringLiteral("m");
    Poi b = a;
    b.id = QStringLiteral("b");
    b.name = QStringLiteral("Lab");
    project.pois = {a, b};
    EXPECT_TRUE(
        fieldProblem(project, ObjectKind::Poi, QStringLiteral("a"), Property::Name, QStringLiteral("  ")));
    EXPECT_TRUE(
        fieldProblem(project, ObjectKind::Poi, QStringLiteral("a"), Property::Name, QStringLiteral("Lab")));
    EXPECT_FALSE(fieldProblem(project, ObjectKind::Poi, QStringLiteral("a"), Property::Name,
                              QStringLiteral("Pharmacy")));
    const auto pose = [](double x, double y) { return QVariant::fromValue(Pose2D{x, y, 0}); };
    EXPECT_FALSE(
        fieldProblem(project, ObjectKind::Poi, QStringLiteral("a"), Property::Pose, pose(41.9, 9.9)));
    const auto outside =
        fieldProblem(project, ObjectKind::Poi, QStringLiteral("a"), Property::Pose, pose(500, 5));
    ASSERT_TRUE(outside);
    EXPECT_TRUE(outside->contains(QStringLiteral("outside map “Ward”"))) << outside->toStdString();
    EXPECT_TRUE(placementProblem(project, QStringLiteral("m"), Pose2D{-0.5, 1, 0}));
    EXPECT_FALSE(placementProblem(project, QStringLiteral("m"), Pose2D{0.5, 1, 0}));
}
