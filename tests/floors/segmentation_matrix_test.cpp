// The default segmentation against the simulator's exact ground truth: phone logs as they come out of
// Sensor Logger (through the reader), and the matrix of rates × stays × elevator/stairs × drift.
#include "io/pressure_log.h"
#include "model/floor_segmentation.h"
#include "sim/segmentation_matrix.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>

using namespace waymark;

TEST(SegmentationMatrix, PhoneLogsOfSixFloorsGiveSixFloorsAtTheRightPressuresAndBoundaries) {
    // A phone carried up six floors 0.3 hPa apart: 1 Hz, 1.5 Pa noise, rounded to 0.01 hPa, uneven
    // timestamps, stays of 20–40 s, rides of ~5 s between doors; written as Sensor Logger writes it and
    // read back; the DEFAULT settings.
    QTemporaryDir dir;
    double worstBoundary = 0, worstPressure = 0;
    for (std::uint64_t seed = 1; seed <= 30; ++seed) {
        const sim::SimulatedRun run =
            sim::simulateClimb(sim::evenBuilding(6, 0.3), 20, 40, sim::phoneOptions(seed));
        const QString path = dir.filePath(QStringLiteral("Barometer-%1.csv").arg(seed));
        ASSERT_FALSE(writePressureLog(path, run.log, PressureLogFormat::SensorLogger));
        auto log = readPressureLog(path);
        ASSERT_TRUE(log) << log.error().toString().toStdString();
        auto r = segmentPressure(log.value().series);
        ASSERT_TRUE(r) << r.error().toString().toStdString();
        const Segmentation& s = r.value();
        ASSERT_EQ(s.floors.size(), 6u) << "seed " << seed;
        ASSERT_EQ(s.transitions.size(), 5u) << "seed " << seed;
        for (std::size_t v = 0; v < 6; ++v) {
            const double mid = (run.stays[v].first + run.stays[v].second) / 2;
            bool inside = false;
            for (const auto& [a, b] : s.floors[v].spans)
                inside |= mid >= a && mid <= b;
            EXPECT_TRUE(inside) << "seed " << seed << " visit " << v;
            EXPECT_NEAR(s.floors[v].meanHpa, run.stayPressureHpa[v], 0.05) << "seed " << seed;
            worstPressure = std::max(worstPressure, std::abs(s.floors[v].meanHpa - run.stayPressureHpa[v]));
        }
        for (std::size_t i = 0; i < 5; ++i) {
            EXPECT_NEAR(s.transitions[i].startS, run.rides[i].first, 2.0) << "seed " << seed << " ride " << i;
            EXPECT_NEAR(s.transitions[i].endS, run.rides[i].second, 2.0) << "seed " << seed << " ride " << i;
            worstBoundary = std::max({worstBoundary, std::abs(s.transitions[i].startS - run.rides[i].first),
                                      std::abs(s.transitions[i].endS - run.rides[i].second)});
        }
    }
    RecordProperty("worst_boundary_error_s", std::to_string(worstBoundary));
    RecordProperty("worst_pressure_error_hpa", std::to_string(worstPressure));
}

TEST(SegmentationMatrix, EveryCellPassesWithTheDefaults) {
    // 1, 10, 100 Hz × stays of 10 s, 30 s, 5 min, 1 h × elevator, stairs × no drift, 2 hPa/day.
    const auto cells = sim::evaluateMatrix(sim::MatrixSpec{});
    ASSERT_EQ(cells.size(), 48u);
    for (const sim::MatrixCell& c : cells)
        EXPECT_TRUE(c.passed(2.0)) << c.rateHz << " Hz, " << c.stayS << " s, "
                                   << sim::toString(c.transport).toStdString() << ", " << c.driftHpaPerDay
                                   << " hPa/day: " << c.floorsFound << " floors, visits "
                                   << (c.visitsRight ? "right" : "wrong") << ", boundary "
                                   << c.maxBoundaryErrorS << " s, pressure " << c.maxPressureErrorHpa
                                   << " hPa " << c.error.toStdString();
    RecordProperty("matrix", sim::matrixTable(cells, 2.0).toStdString());
}

TEST(SegmentationMatrix, TheThesisRuleFailsCellsTheDefaultPasses) {
    // The oracle is the truth, not our rule: the thesis's rule on the same short 1 Hz phone climbs.
    SegmentationParameters thesis;
    thesis.method = ThresholdMethod::Thesis;
    sim::MatrixCell cell;
    cell.rateHz = 1;
    cell.stayS = 30;
    int thesisPassed = 0, defaultPassed = 0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        cell.seed = seed;
        thesisPassed += sim::evaluateCell(cell, thesis).passed(2.0);
        defaultPassed += sim::evaluateCell(cell).passed(2.0);
    }
    EXPECT_EQ(defaultPassed, 10);
    EXPECT_LT(thesisPassed, 5);
}
