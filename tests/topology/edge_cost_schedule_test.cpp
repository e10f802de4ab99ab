// Edge-cost schedules: the multiplier in force, travel times across window boundaries, the project file.
#include "io/project_file.h"
#include "model/edge_cost_schedule.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <gtest/gtest.h>

#include <random>

using namespace waymark;

namespace {

constexpr std::uint8_t kWeekdays = 0x1f;

EdgeCostSchedule rushHour() {
    return EdgeCostSchedule{QStringLiteral("rush"),
                            QStringLiteral("Rush"),
                            {ScheduleWindow{kWeekdays, 9 * 60, 10 * 60, 3.0},
                             ScheduleWindow{0x7f, 9 * 60 + 30, 11 * 60, 2.0},
                             ScheduleWindow{0x60, 0, 6 * 60, 0.5}}};
}

} // namespace

TEST(EdgeCostSchedule, WeekTimesAreSecondsSinceMondayMidnight) {
    EXPECT_DOUBLE_EQ(weekTime(1, 0, 0), 0.0);
    EXPECT_DOUBLE_EQ(weekTime(2, 9, 30), 86400.0 + 9.5 * 3600);
    EXPECT_DOUBLE_EQ(wrapWeekTime(kSecondsPerWeek + 5), 5.0);
    EXPECT_DOUBLE_EQ(wrapWeekTime(-60), kSecondsPerWeek - 60);
    EXPECT_EQ(formatWeekTime(weekTime(3, 14, 5)), QStringLiteral("Wed 14:05"));
    EXPECT_EQ(formatWeekTime(weekTime(7, 23, 59, 30)), QStringLiteral("Sun 23:59:30"));
    EXPECT_EQ(dayFromString(QStringLiteral("Friday")), 5);
    EXPECT_EQ(dayFromString(QStringLiteral("sun")), 7);
    EXPECT_FALSE(dayFromString(QStringLiteral("someday")));
}

TEST(EdgeCostSchedule, TheLargestMultiplierOfTheWindowsInForceApplies) {
    const ScheduleProfile p(rushHour());
    EXPECT_DOUBLE_EQ(p.multiplierAt(weekTime(1, 8, 59)), 1.0);
    EXPECT_DOUBLE_EQ(p.multiplierAt(weekTime(1, 9, 0)), 3.0);
    EXPECT_DOUBLE_EQ(p.multiplierAt(weekTime(1, 9, 45)), 3.0); // both windows: the larger
    EXPECT_DOUBLE_EQ(p.multiplierAt(weekTime(1, 10, 0)), 2.0); // ends are exclusive
    EXPECT_DOUBLE_EQ(p.multiplierAt(weekTime(6, 9, 15)), 1.0); // Saturday: no rush
    EXPECT_DOUBLE_EQ(p.multiplierAt(weekTime(6, 9, 45)), 2.0);
    EXPECT_DOUBLE_EQ(p.multiplierAt(weekTime(7, 3, 0)), 0.5);
    EXPECT_DOUBLE_EQ(p.minMultiplier(), 0.5);
    EXPECT_DOUBLE_EQ(ScheduleProfile().multiplierAt(123.0), 1.0);
}

TEST(EdgeCostSchedule, TravelTimeFollowsTheScheduleAcrossWindowBoundaries) {
    const ScheduleProfile p(rushHour());
    EXPECT_DOUBLE_EQ(p.travelTime(60, weekTime(1, 14, 0)), 60.0);
    EXPECT_DOUBLE_EQ(p.travelTime(60, weekTime(1, 9, 10)), 180.0);
    // Entered 30 s before the rush: 30 nominal seconds at 1, the other 30 at 3.
    EXPECT_DOUBLE_EQ(p.travelTime(60, weekTime(1, 8, 59, 30)), 30.0 + 90.0);
    // Entered 60 s before the rush ends at 3: 20 nominal seconds at 3, then 2 until 11:00.
    EXPECT_DOUBLE_EQ(p.travelTime(60, weekTime(1, 9, 59)), 60.0 + 40.0 * 2);
}

TEST(EdgeCostSchedule, TravelTimeCarriesOverTheEndOfTheWeekIntoMonday) {
    // Sunday's last hour costs 4 times, Monday's first 2 times: the week wraps between them.
    const ScheduleProfile p(
        EdgeCostSchedule{QStringLiteral("night"),
                         QStringLiteral("Night"),
                         {ScheduleWindow{0x40, 23 * 60, 24 * 60, 4.0}, ScheduleWindow{0x01, 0, 60, 2.0}}});
    // Entered at Sun 23:59 for 120 nominal seconds: the 60 s to midnight at 4 cover 15 of them, the other
    // 105 take 210 s at Monday's 2.
    EXPECT_NEAR(p.travelTime(120, weekTime(7, 23, 59)), 60.0 + 105.0 * 2, 1e-9);
    // Entered at Sun 23:58 for 60: 120 s at 4 cover 30, the other 30 take 60 s at 2.
    EXPECT_NEAR(p.travelTime(60, weekTime(7, 23, 58)), 120.0 + 30.0 * 2, 1e-9);
    // Long enough to leave Monday's window too: 15 at 4 (60 s), 1800 at 2 (3600 s), then 185 at 1.
    EXPECT_NEAR(p.travelTime(2000, weekTime(7, 23, 59)), 60.0 + 3600.0 + 185.0, 1e-9);
    // A week time past the end is the same instant of the next week.
    EXPECT_NEAR(p.travelTime(120, weekTime(7, 23, 59) + kSecondsPerWeek), 270.0, 1e-9);
}

TEST(EdgeCostSchedule, LeavingLaterNeverArrivesEarlier) {
    const ScheduleProfile p(rushHour());
    std::mt19937 rng(5);
    std::uniform_real_distribution<double> t(0, kSecondsPerWeek), d(1, 5000);
    for (int i = 0; i < 20000; ++i) {
        const double enter = t(rng), nominal = d(rng), later = enter + d(rng) / 10;
        EXPECT_LE(enter + p.travelTime(nominal, enter), later + p.travelTime(nominal, later) + 1e-6);
    }
}

TEST(EdgeCostSchedule, ProblemsAreNamed) {
    EdgeCostSchedule s = rushHour();
    EXPECT_TRUE(s.problem().isEmpty());
    s.windows[1].endMinute = s.windows[1].startMinute;
    EXPECT_TRUE(s.problem().contains(QStringLiteral("windows[1]")));
}

TEST(EdgeCostSchedule, RoundTripsThroughTheProjectFile) {
    Project p;
    p.maps = {
        LocalMap{QStringLiteral("m"), QStringLiteral("Tunnel"), {}, QStringLiteral("m.yaml"), nullptr, {}}};
    p.maps[0].scheduleId = QStringLiteral("rush");
    p.connectors = {Connector{QStringLiteral("c"), QStringLiteral("Lift"), ConnectorKind::Elevator, {}, 30}};
    p.connectors[0].scheduleId = QStringLiteral("rush");
    p.schedules = {rushHour()};
    const QByteArray json = projectToJson(p);
    const auto back = projectFromJson(json, QStringLiteral("p.waymark"));
    ASSERT_TRUE(back) << back.error().toString().toStdString();
    EXPECT_EQ(back.value().schedules, p.schedules);
    EXPECT_EQ(back.value().maps[0].scheduleId, QStringLiteral("rush"));
    EXPECT_EQ(back.value().connectors[0].scheduleId, QStringLiteral("rush"));
    const QJsonObject window = QJsonDocument::fromJson(json)
                                   .object()[QStringLiteral("schedules")][0][QStringLiteral("windows")][0]
                                   .toObject();
    EXPECT_EQ(window[QStringLiteral("from")].toString(), QStringLiteral("09:00"));
    EXPECT_EQ(window[QStringLiteral("days")].toArray().size(), 5);

    // Without schedules the key is left out: older projects are written as before.
    Project plain;
    EXPECT_FALSE(
        QJsonDocument::fromJson(projectToJson(plain)).object().contains(QStringLiteral("schedules")));
}

TEST(EdgeCostSchedule, BadSchedulesAreRefusedWithTheField) {
    const auto read = [](const char* schedules, const char* mapSchedule = "") {
        const QByteArray json = QByteArray(R"({"format": "waymark-project", "version": 1, "maps": [{"id": "m",
            "name": "M", "file": "m.yaml")") +
                                mapSchedule + "}], \"schedules\": " + schedules + "}";
        const auto r = projectFromJson(json, QStringLiteral("p.waymark"));
        return r ? QString() : r.error().toString();
    };
    const char* good = R"([{"id": "s", "windows": [{"from": "09:00", "to": "24:00", "multiplier": 2}]}])";
    EXPECT_EQ(read(good), QString());
    EXPECT_TRUE(read(R"([{"id": "s", "windows": [{"from": "10:00", "to": "09:00", "multiplier": 2}]}])")
                    .contains(QStringLiteral("schedules[0].windows[0]")));
    EXPECT_TRUE(read(R"([{"id": "s", "windows": [{"from": "9h", "to": "10:00", "multiplier": 2}]}])")
                    .contains(QStringLiteral("from")));
    EXPECT_TRUE(read(R"([{"id": "s", "windows": [{"from": "09:00", "to": "10:00", "multiplier": 0}]}])")
                    .contains(QStringLiteral("multiplier")));
    EXPECT_TRUE(read(R"([{"id": "s", "windows": [{"days": ["mon", "funday"], "from": "09:00", "to": "10:00",
                         "multiplier": 2}]}])")
                    .contains(QStringLiteral("days[1]")));
    EXPECT_TRUE(read(R"([{"id": "s", "windows": []}, {"id": "s", "windows": []}])")
                    .contains(QStringLiteral("schedules[1]")));
    EXPECT_TRUE(read(good, R"(, "schedule": "nope")").contains(QStringLiteral("“nope”")));
}
