// The fleet model and the ingest path, with a fake clock.
#include "io/live/message_ingest.h"

#include <QSignalSpy>

#include <gtest/gtest.h>

using namespace waymark;

namespace {

struct FakeClock {
    qint64 now = 1'000'000;
    Clock clock() {
        return [this] { return now; };
    }
};

StateReport state(const char* serial, double x, const char* map = "icu") {
    StateReport s;
    s.header.robot = {QStringLiteral("sim"), QString::fromLatin1(serial)};
    s.header.timestamp = QDateTime::currentDateTimeUtc();
    s.position = AgvPosition{x, 1.0, 0.0, QString::fromLatin1(map), true};
    s.batteryCharge = 50;
    return s;
}

VisualizationReport visualization(const char* serial, double x) {
    VisualizationReport v;
    v.header.robot = {QStringLiteral("sim"), QString::fromLatin1(serial)};
    v.header.timestamp = QDateTime::currentDateTimeUtc();
    v.position = AgvPosition{x, 1.0, 0.0, QStringLiteral("icu"), true};
    return v;
}

} // namespace

TEST(FleetModel, StaleThenLostAgainstTheClock) {
    FakeClock time;
    FleetModel fleet(time.clock());
    fleet.apply(state("r1", 1.0));
    auto robot = *fleet.robot({QStringLiteral("sim"), QStringLiteral("r1")});
    EXPECT_EQ(fleet.liveness(robot), Liveness::Live);
    time.now += 1999;
    EXPECT_EQ(fleet.liveness(robot), Liveness::Live);
    time.now += 1;
    EXPECT_EQ(fleet.liveness(robot), Liveness::Stale);
    time.now += 8000;
    EXPECT_EQ(fleet.liveness(robot), Liveness::Lost);
    fleet.setLostAfterMs(60000);
    EXPECT_EQ(fleet.liveness(robot), Liveness::Stale);
}

TEST(FleetModel, KeepsABoundedTrailAndTheLatestState) {
    FakeClock time;
    FleetModel fleet(time.clock());
    fleet.setTrailLength(10);
    for (int i = 0; i < 50; ++i) {
        time.now += 100;
        fleet.apply(visualization("r1", i * 0.5));
    }
    fleet.apply(state("r1", 30.0));
    const RobotStatus r = *fleet.robot({QStringLiteral("sim"), QStringLiteral("r1")});
    EXPECT_EQ(r.trail.size(), 10u);
    EXPECT_DOUBLE_EQ(r.trail.back().x, 30.0);
    EXPECT_DOUBLE_EQ(r.position->x, 30.0);
    EXPECT_EQ(r.messages, 51);
    EXPECT_EQ(fleet.counts().received, 51);
}

TEST(FleetModel, SnapshotsAreSortedAndCarryTheTailOfEachTrail) {
    FakeClock time;
    FleetModel fleet(time.clock());
    for (int i = 0; i < 40; ++i) {
        fleet.apply(visualization("r2", i * 0.5));
        fleet.apply(visualization("r1", i * 0.5));
    }
    const std::vector<RobotStatus> all = fleet.snapshot();
    ASSERT_EQ(all.size(), 2u);
    EXPECT_EQ(all[0].key.serialNumber, QStringLiteral("r1"));
    EXPECT_EQ(all[1].key.serialNumber, QStringLiteral("r2"));
    EXPECT_EQ(all[0].trail.size(), 40u);
    const std::vector<RobotStatus> tails = fleet.snapshot(5);
    ASSERT_EQ(tails[1].trail.size(), 5u);
    EXPECT_DOUBLE_EQ(tails[1].trail.front().x, 35 * 0.5); // the latest five, oldest first
    EXPECT_DOUBLE_EQ(tails[1].trail.back().x, 39 * 0.5);
    EXPECT_TRUE(fleet.snapshot(0)[0].trail.empty());
    EXPECT_EQ(fleet.robot({QStringLiteral("sim"), QStringLiteral("r1")})->trail.size(), 40u); // all of it
    fleet.clear();
    fleet.apply(visualization("r1", 100));
    EXPECT_EQ(fleet.robot({QStringLiteral("sim"), QStringLiteral("r1")})->trail.size(), 1u); // a new start
}

TEST(FleetModel, FloorsComeFromTheMapOrThePressure) {
    FleetModel fleet;
    fleet.setMapFloors({{QStringLiteral("icu"), QStringLiteral("first")},
                        {QStringLiteral("entrance"), QStringLiteral("ground")}});
    fleet.setFloorPressures({{QStringLiteral("first"), 1009.30}, {QStringLiteral("ground"), 1009.80}});
    fleet.apply(state("r1", 1.0));
    StateReport lost = state("r2", 1.0, "warehouse-7");
    lost.pressureHpa = 1009.75;
    fleet.apply(lost);
    StateReport unknown = state("r3", 1.0, "warehouse-7");
    fleet.apply(unknown);
    EXPECT_EQ(fleet.floorOf(*fleet.robot({QStringLiteral("sim"), QStringLiteral("r1")})),
              QStringLiteral("first"));
    EXPECT_EQ(fleet.floorOf(*fleet.robot({QStringLiteral("sim"), QStringLiteral("r2")})),
              QStringLiteral("ground"));
    EXPECT_TRUE(fleet.floorOf(*fleet.robot({QStringLiteral("sim"), QStringLiteral("r3")})).isEmpty());
    EXPECT_TRUE(fleet.isUnknownMap(QStringLiteral("warehouse-7")));
    EXPECT_FALSE(fleet.isUnknownMap(QStringLiteral("icu")));
}

TEST(FleetModel, SignalsOncePerBatchNotPerMessage) {
    FleetModel fleet;
    QSignalSpy spy(&fleet, &FleetModel::dataArrived);
    for (int i = 0; i < 100; ++i)
        fleet.apply(visualization("r1", i));
    EXPECT_EQ(spy.count(), 1);
    fleet.markSeen();
    fleet.apply(visualization("r1", 1));
    EXPECT_EQ(spy.count(), 2);
}

TEST(MessageIngest, AFloodFromOneRobotIsShedWithoutTouchingOthers) {
    FakeClock time;
    FleetModel fleet(time.clock());
    LinkStatus status(QStringLiteral("test"));
    MessageIngest ingest(fleet, status);
    int dropped = 0;
    // One second: the flooding robot sends 1000 visualizations and 50 states, the quiet one 10 + 1.
    for (int ms = 0; ms < 1000; ++ms) {
        time.now += 1;
        dropped += ingest.ingest(QStringLiteral("uagv/v2/sim/flood/visualization"),
                                 QJsonObject(encodeVisualization(visualization("flood", ms)))) ==
                   MessageIngest::Outcome::Dropped;
        if (ms % 20 == 0) {
            ASSERT_EQ(ingest.ingest(QStringLiteral("uagv/v2/sim/flood/state"),
                                    QJsonObject(encodeState(state("flood", ms)))),
                      MessageIngest::Outcome::Applied);
        }
        if (ms % 100 == 0) {
            ASSERT_EQ(ingest.ingest(QStringLiteral("uagv/v2/sim/quiet/visualization"),
                                    QJsonObject(encodeVisualization(visualization("quiet", ms)))),
                      MessageIngest::Outcome::Applied);
        }
    }
    EXPECT_GT(dropped, 900);
    EXPECT_LT(dropped, 980);
    EXPECT_EQ(fleet.counts().dropped, dropped);
    EXPECT_EQ(fleet.robot({QStringLiteral("sim"), QStringLiteral("quiet")})->messages, 10);
}

TEST(MessageIngest, BadMessagesAreCountedAndReportedOncePerKind) {
    FleetModel fleet;
    LinkStatus status(QStringLiteral("test"));
    MessageIngest ingest(fleet, status, IngestOptions{{}, 2048, 25});
    for (int i = 0; i < 3; ++i)
        EXPECT_EQ(ingest.ingest(QStringLiteral("uagv/v2/sim/r1/state"), QByteArray("{not json")),
                  MessageIngest::Outcome::Rejected);
    EXPECT_EQ(ingest.ingest(QStringLiteral("uagv/v2/sim/r1/state"), QByteArray(4096, ' ')),
              MessageIngest::Outcome::Rejected);
    EXPECT_EQ(fleet.counts().rejected, 4);
    const auto problems = status.problems();
    ASSERT_EQ(problems.size(), 2);
    EXPECT_EQ(problems[0].count, 3);
    EXPECT_TRUE(problems[0].message.contains(QStringLiteral("not JSON")));
    EXPECT_FALSE(problems[0].hint.isEmpty());
    EXPECT_TRUE(problems[1].message.contains(QStringLiteral("exceeds the limit")));
    EXPECT_FALSE(fleet.robot({QStringLiteral("sim"), QStringLiteral("r1")}));
}
