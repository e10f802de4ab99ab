// Segmentation of pressure logs into floors (DESIGN.md §4), checked against the simulated Steinman Hall
// run and against hand-built logs where the thesis's rule and the robust default part ways.
#include "model/barometry.h"
#include "model/floor_segmentation.h"
#include "model/pressure_drift.h"
#include "sim/pressure_simulator.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace waymark;

namespace {

/// The detected floor (order) each true visit's midpoint falls in, or -1.
std::vector<int> floorsOfVisits(const Segmentation& s, const sim::SimulatedRun& run) {
    std::vector<int> out;
    for (const auto& [start, end] : run.stays) {
        const double mid = (start + end) / 2;
        int found = -1;
        for (const DetectedFloor& f : s.floors)
            for (const auto& [a, b] : f.spans)
                if (mid >= a && mid <= b)
                    found = f.order;
        out.push_back(found);
    }
    return out;
}

/// Ramps of `rise` metres taking `rampS` between plateaus of `plateauS`, at 1 Hz with 1.5 Pa noise.
PressureSeries stairsLog(int storeys, double plateauS, double rampS, double rise, unsigned seed) {
    std::mt19937 rng(seed);
    std::normal_distribution<double> noise(0.0, 0.015);
    PressureSeries s;
    double t = 0;
    double z = 0;
    auto sample = [&] {
        s.timeS.push_back(t);
        s.pressureHpa.push_back(barometry::pressureAbove(1000.0, z) + noise(rng));
        t += 1.0;
    };
    for (int i = 0; i <= storeys; ++i) {
        for (double u = 0; u < plateauS; u += 1.0)
            sample();
        if (i == storeys)
            break;
        const double from = z;
        for (double u = 0; u < rampS; u += 1.0) {
            z = from + rise * (u + 1) / rampS;
            sample();
        }
    }
    return s;
}

} // namespace

TEST(Barometry, HypsometricEquationWithTheSpecificGasConstant) {
    // DESIGN.md ⚠: near sea level 1 hPa ≈ 8.4 m, a 3.5 m storey ≈ 0.42 hPa.
    EXPECT_NEAR(barometry::heightAboveM(1013.25, 1012.25), 8.4, 0.1);
    EXPECT_NEAR(1013.25 - barometry::pressureAbove(1013.25, 3.5), 0.42, 0.005);
    EXPECT_NEAR(barometry::heightAboveM(1000, barometry::pressureAbove(1000, 21.7, 295), 295), 21.7, 1e-9);
    // R_d·T/g at 288.15 K.
    EXPECT_NEAR(barometry::heightAboveM(std::exp(1.0), 1.0), 287.05 * 288.15 / 9.80665, 1e-9);
}

TEST(FloorSegmentation, DoubleExponentialSmoothingStartsAsTheThesisSays) {
    const std::vector<double> y{10, 12, 13, 13};
    const double a = 0.5, g = 0.25;
    const auto s = doubleExponentialSmoothing(y, a, g);
    // S_1 = y_1, b_1 = y_2 - y_1.
    EXPECT_DOUBLE_EQ(s[0], 10);
    double b = 2;
    double expected = a * 12 + (1 - a) * (10 + b);
    EXPECT_DOUBLE_EQ(s[1], expected);
    b = g * (s[1] - s[0]) + (1 - g) * b;
    EXPECT_DOUBLE_EQ(s[2], a * 13 + (1 - a) * (s[1] + b));
}

TEST(FloorSegmentation, SteinmanHallAcrossSeeds) {
    // The thesis's run: floors 5, 6, 4, 3, 2, 1 in that order; six floors, ordered, within 0.5 m.
    const sim::Building building = sim::steinmanHall();
    const std::vector<int> expectedOrders{4, 5, 3, 2, 1, 0}; // of floors 5, 6, 4, 3, 2, 1
    double worst = 0;
    double worstBoundary = 0;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        sim::PressureSimOptions o;
        o.seed = seed;
        o.sensorNoisePa = 1.0 + double(seed % 3) * 0.5; // 1, 1.5, 2 Pa
        o.temperatureC = 18.0 + double(seed % 7);
        const sim::SimulatedRun run = sim::simulateSteinmanHall(o);
        {
            auto r = segmentPressure(run.log);
            ASSERT_TRUE(r) << r.error().toString().toStdString();
            const Segmentation& s = r.value();
            ASSERT_EQ(s.floors.size(), 6u) << "seed " << seed;
            EXPECT_EQ(s.transitions.size(), 5u) << "seed " << seed;
            EXPECT_EQ(floorsOfVisits(s, run), expectedOrders) << "seed " << seed;
            for (std::size_t i = 0; i < run.visits.size(); ++i) {
                const double truth = building.floors[std::size_t(run.visits[i])].elevationM;
                const double got = s.floors[std::size_t(expectedOrders[i])].elevationM;
                EXPECT_NEAR(got, truth, 0.5) << "seed " << seed << " floor " << i;
                worst = std::max(worst, std::abs(got - truth));
            }
            // Each true ride is a detected transition that overlaps it. Its ends are only within 12 s here:
            // this cabin's HVAC spikes reach ±0.25 hPa (two metres' worth) and pile up while the doors
            // are closed, so the rest of the ride is hidden in them (the phone-like logs of the
            // segmentation matrix, with spikes of a few Pa, are held to 2 s).
            ASSERT_EQ(s.transitions.size(), run.rides.size());
            for (std::size_t i = 0; i < run.rides.size(); ++i) {
                EXPECT_LT(s.transitions[i].startS, run.rides[i].second) << "seed " << seed;
                EXPECT_GT(s.transitions[i].endS, run.rides[i].first) << "seed " << seed;
                EXPECT_NEAR(s.transitions[i].startS, run.rides[i].first, 12.0) << "seed " << seed;
                EXPECT_NEAR(s.transitions[i].endS, run.rides[i].second, 12.0) << "seed " << seed;
                worstBoundary =
                    std::max({worstBoundary, std::abs(s.transitions[i].startS - run.rides[i].first),
                              std::abs(s.transitions[i].endS - run.rides[i].second)});
            }
        }
    }
    RecordProperty("worst_elevation_error_m", std::to_string(worst));
    RecordProperty("worst_boundary_error_s", std::to_string(worstBoundary));
}

TEST(FloorSegmentation, TheThesisRuleMostlyWorksOnTheLongElevatorLog) {
    // The thesis's rule on the run it was made for: right most of the time, but with no minimum plateau
    // a pause inside the cabin between HVAC spikes now and then becomes a floor of its own.
    int right = 0;
    int extraFloors = 0;
    for (std::uint64_t seed = 1; seed <= 40; ++seed) {
        sim::PressureSimOptions o;
        o.seed = seed;
        const sim::SimulatedRun run = sim::simulateSteinmanHall(o);
        SegmentationParameters p;
        p.method = ThresholdMethod::Thesis;
        auto r = segmentPressure(run.log, p);
        ASSERT_TRUE(r);
        right += r.value().floors.size() == 6 &&
                 floorsOfVisits(r.value(), run) == std::vector<int>{4, 5, 3, 2, 1, 0};
        extraFloors += r.value().floors.size() > 6;
    }
    EXPECT_GE(right, 30);
    EXPECT_GT(extraFloors, 0);
    RecordProperty("thesis_rule_right_of_40", std::to_string(right));
}

TEST(FloorSegmentation, DefaultsWorkAt10Hz) {
    sim::PressureSimOptions o;
    o.seed = 7;
    o.rateHz = 10;
    const sim::SimulatedRun run = sim::simulateSteinmanHall(o);
    auto r = segmentPressure(run.log);
    ASSERT_TRUE(r);
    EXPECT_EQ(r.value().floors.size(), 6u);
    EXPECT_EQ(floorsOfVisits(r.value(), run), (std::vector<int>{4, 5, 3, 2, 1, 0}));
}

TEST(FloorSegmentation, ARevisitedFloorIsOneFloorWithTwoSpans) {
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        sim::PressureSimOptions o;
        o.seed = seed;
        const auto run = sim::simulateRun(
            sim::steinmanHall(),
            {sim::steinmanFloorIndex(5), sim::steinmanFloorIndex(6), sim::steinmanFloorIndex(5)},
            {300, 240, 300}, o);
        auto r = segmentPressure(run.log);
        ASSERT_TRUE(r);
        const Segmentation& s = r.value();
        ASSERT_EQ(s.floors.size(), 2u) << "seed " << seed;
        EXPECT_EQ(s.transitions.size(), 2u);
        EXPECT_EQ(s.floors[0].spans.size(), 2u); // the 5th floor, visited twice
        EXPECT_EQ(s.floors[1].spans.size(), 1u);
        EXPECT_NEAR(s.floors[1].elevationM, 21.7 - 18.0, 0.3);
        EXPECT_EQ(floorsOfVisits(s, run), (std::vector<int>{0, 1, 0}));
    }
}

TEST(FloorSegmentation, ASingleFloorLogHasOneFloorAndNoTransition) {
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        sim::PressureSimOptions o;
        o.seed = seed;
        const auto run = sim::simulateSingleFloor(900, o);
        for (ThresholdMethod method :
             {ThresholdMethod::ChangePoint, ThresholdMethod::Robust, ThresholdMethod::Thesis}) {
            SegmentationParameters p;
            p.method = method;
            auto r = segmentPressure(run.log, p);
            ASSERT_TRUE(r);
            EXPECT_EQ(r.value().floors.size(), 1u) << "seed " << seed;
            EXPECT_TRUE(r.value().transitions.empty());
            EXPECT_DOUBLE_EQ(r.value().floors[0].elevationM, 0.0);
        }
    }
}

TEST(FloorSegmentation, ALogOfOnlyNoiseIsOneFloor) {
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        sim::PressureSimOptions o;
        o.seed = seed;
        o.sensorNoisePa = 2.0;
        const PressureSeries log = sim::simulateNoiseOnly(1800, o);
        for (ThresholdMethod method :
             {ThresholdMethod::ChangePoint, ThresholdMethod::Robust, ThresholdMethod::Thesis}) {
            SegmentationParameters p;
            p.method = method;
            auto r = segmentPressure(log, p);
            ASSERT_TRUE(r);
            EXPECT_EQ(r.value().floors.size(), 1u);
            EXPECT_TRUE(r.value().transitions.empty());
            EXPECT_NEAR(r.value().floors[0].meanHpa, 1013.25, 0.01);
        }
    }
}

TEST(FloorSegmentation, ANoiseFreeLogDoesNotTurnRoundingIntoTransitions) {
    PressureSeries s;
    for (int i = 0; i < 600; ++i) {
        s.timeS.push_back(i);
        s.pressureHpa.push_back(1000.0);
    }
    auto r = segmentPressure(s);
    ASSERT_TRUE(r);
    EXPECT_EQ(r.value().floors.size(), 1u);
    EXPECT_GT(r.value().threshold, 0.0);
}

TEST(FloorSegmentation, SlowStairsDefeatTheThesisRuleButNotTheRobustDefault) {
    // Transitions are ~40 % of this log: the global σ of ΔP grows with them and μ + 2σ rises above the
    // stairs' ΔP, so the thesis's rule sees one floor; median and MAD still measure only the noise.
    for (unsigned seed = 1; seed <= 10; ++seed) {
        const PressureSeries log = stairsLog(4, 40, 25, 3.5, seed);
        SegmentationParameters thesis;
        thesis.method = ThresholdMethod::Thesis;
        auto t = segmentPressure(log, thesis);
        ASSERT_TRUE(t);
        SegmentationParameters robustParameters;
        robustParameters.method = ThresholdMethod::Robust;
        auto robust = segmentPressure(log, robustParameters);
        ASSERT_TRUE(robust);
        EXPECT_EQ(robust.value().floors.size(), 5u) << "seed " << seed;
        auto byDefault = segmentPressure(log);
        ASSERT_TRUE(byDefault);
        EXPECT_EQ(byDefault.value().floors.size(), 5u) << "seed " << seed;
        for (const DetectedFloor& f : byDefault.value().floors)
            EXPECT_NEAR(f.elevationM, 3.5 * f.order, 0.3) << "seed " << seed;
        EXPECT_EQ(robust.value().transitions.size(), 4u) << "seed " << seed;
        for (const DetectedFloor& f : robust.value().floors)
            EXPECT_NEAR(f.elevationM, 3.5 * f.order, 0.3) << "seed " << seed;
        bool thesisRight = t.value().floors.size() == 5;
        for (const DetectedFloor& f : t.value().floors)
            thesisRight = thesisRight && std::abs(f.elevationM - 3.5 * f.order) < 0.3;
        EXPECT_FALSE(thesisRight) << "seed " << seed;
        EXPECT_GT(t.value().threshold, robust.value().threshold);
    }
}

TEST(FloorSegmentation, ShortStopsAreFloorsUnlessTheMinimumPlateauIsLonger) {
    // A lift that stops 12 s at a floor on its way: by pressure that is a stay like any other (the
    // change points' minimum plateau is 8 s) and the thesis's rule sees it too; a minimum plateau of
    // 15 s (the robust smoothed detector's default) folds it into the transition.
    const PressureSeries log = [] {
        std::mt19937 rng(3);
        std::normal_distribution<double> noise(0.0, 0.01);
        PressureSeries s;
        auto stay = [&](double z, int seconds) {
            for (int i = 0; i < seconds; ++i) {
                s.timeS.push_back(double(s.timeS.size()));
                s.pressureHpa.push_back(barometry::pressureAbove(1000, z) + noise(rng));
            }
        };
        auto ride = [&](double from, double to, int seconds) {
            for (int i = 1; i <= seconds; ++i) {
                s.timeS.push_back(double(s.timeS.size()));
                s.pressureHpa.push_back(barometry::pressureAbove(1000, from + (to - from) * i / seconds) +
                                        noise(rng));
            }
        };
        stay(0, 300);
        ride(0, 7, 8);
        stay(7, 12); // the short stop
        ride(7, 14, 8);
        stay(14, 300);
        return s;
    }();
    SegmentationParameters robustParameters;
    robustParameters.method = ThresholdMethod::Robust;
    auto robust = segmentPressure(log, robustParameters);
    ASSERT_TRUE(robust);
    EXPECT_EQ(robust.value().floors.size(), 2u);
    auto byDefault = segmentPressure(log);
    ASSERT_TRUE(byDefault);
    EXPECT_EQ(byDefault.value().floors.size(), 3u);
    SegmentationParameters longer;
    longer.minPlateauS = 15;
    auto folded = segmentPressure(log, longer);
    ASSERT_TRUE(folded);
    EXPECT_EQ(folded.value().floors.size(), 2u);
    SegmentationParameters thesis;
    thesis.method = ThresholdMethod::Thesis;
    thesis.mergeGapS = 2;
    auto t = segmentPressure(log, thesis);
    ASSERT_TRUE(t);
    EXPECT_EQ(t.value().floors.size(), 3u);
}

TEST(FloorSegmentation, ReferenceBarometerRemovesWeatherDrift) {
    // A storm: 12 hPa a day, ≈ 0.4 hPa over the run — a whole storey.
    int withoutOk = 0;
    for (std::uint64_t seed = 1; seed <= 10; ++seed) {
        sim::PressureSimOptions o;
        o.seed = seed;
        o.driftHpaPerDay = 12.0;
        const sim::SimulatedRun run = sim::simulateSteinmanHall(o);
        auto raw = segmentPressure(run.log);
        ASSERT_TRUE(raw);
        bool rawOk = raw.value().floors.size() == 6;
        auto corrected = correctDrift(run.log, run.reference);
        ASSERT_TRUE(corrected);
        EXPECT_TRUE(corrected.value().alignedByClock);
        auto fixedUp = segmentPressure(corrected.value().corrected);
        ASSERT_TRUE(fixedUp);
        const Segmentation& s = fixedUp.value();
        ASSERT_EQ(s.floors.size(), 6u) << "seed " << seed;
        const std::vector<int> orders{4, 5, 3, 2, 1, 0};
        for (std::size_t i = 0; i < run.visits.size(); ++i) {
            const double truth = run.building.floors[std::size_t(run.visits[i])].elevationM;
            EXPECT_NEAR(s.floors[std::size_t(orders[i])].elevationM, truth, 0.3) << "seed " << seed;
            if (rawOk)
                rawOk = std::abs(raw.value().floors[std::size_t(orders[i])].elevationM - truth) < 0.5;
        }
        withoutOk += rawOk;
        // The baseline is the reference's mean over the run.
        EXPECT_NEAR(corrected.value().baselineHpa, run.reference.pressureHpa[run.reference.size() / 2], 0.05);
    }
    EXPECT_LT(withoutOk, 5); // without the reference most runs go wrong
}

TEST(FloorSegmentation, DriftCorrectionRefusesLogsThatDoNotOverlap) {
    PressureSeries a, b;
    for (int i = 0; i < 10; ++i) {
        a.timeS.push_back(i);
        a.pressureHpa.push_back(1000);
        b.timeS.push_back(i);
        b.pressureHpa.push_back(1001);
    }
    a.startEpochS = 1000.0;
    b.startEpochS = 5000.0;
    auto r = correctDrift(a, b);
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.error().message.contains(QStringLiteral("does not overlap")));
    b.startEpochS.reset();
    auto byStart = correctDrift(a, b);
    ASSERT_TRUE(byStart);
    EXPECT_FALSE(byStart.value().alignedByClock);
    EXPECT_DOUBLE_EQ(byStart.value().corrected.pressureHpa[3], 1000.0);
}

TEST(FloorSegmentation, GapsInTheLogAreSpanned) {
    sim::PressureSimOptions o;
    o.seed = 11;
    sim::SimulatedRun run = sim::simulateSteinmanHall(o);
    // Drop two minutes in the middle of the third stay and the whole third ride.
    PressureSeries& s = run.log;
    auto drop = [&](double from, double to) {
        PressureSeries kept;
        for (std::size_t i = 0; i < s.size(); ++i)
            if (s.timeS[i] < from || s.timeS[i] > to) {
                kept.timeS.push_back(s.timeS[i]);
                kept.pressureHpa.push_back(s.pressureHpa[i]);
            }
        s = kept;
    };
    const double mid = (run.stays[2].first + run.stays[2].second) / 2;
    drop(mid - 60, mid + 60);
    drop(run.rides[2].first - 2, run.rides[2].second + 2);
    auto r = segmentPressure(s);
    ASSERT_TRUE(r);
    EXPECT_EQ(r.value().floors.size(), 6u);
    EXPECT_EQ(floorsOfVisits(r.value(), run), (std::vector<int>{4, 5, 3, 2, 1, 0}));
}

TEST(FloorSegmentation, ParametersAreOverridableAndChecked) {
    sim::PressureSimOptions o;
    const auto run = sim::simulateSingleFloor(120, o);
    SegmentationParameters p;
    p.method = ThresholdMethod::Robust;
    p.alpha = 0.3;
    p.gamma = 0.1;
    p.k = 7;
    p.minPlateauS = 5;
    p.temperatureK = 300;
    auto r = segmentPressure(run.log, p);
    ASSERT_TRUE(r);
    EXPECT_DOUBLE_EQ(r.value().alpha, 0.3);
    EXPECT_DOUBLE_EQ(r.value().gamma, 0.1);
    EXPECT_DOUBLE_EQ(r.value().k, 7);
    EXPECT_DOUBLE_EQ(r.value().temperatureK, 300);
    EXPECT_NEAR(r.value().threshold, r.value().noiseLocation + 7 * r.value().noiseScale, 1e-12);
    // Defaults filled in: the log's temperature (21 °C), α from the 6 s time constant at 1 Hz.
    auto d = segmentPressure(run.log);
    ASSERT_TRUE(d);
    EXPECT_NEAR(d.value().temperatureK, 294.15, 0.05);
    EXPECT_NEAR(d.value().alpha, 1 - std::exp(-1.0 / 6.0), 1e-12);
    p.alpha = 1.5;
    EXPECT_FALSE(segmentPressure(run.log, p));
    p.alpha.reset();
    p.mergeGapS = -1;
    EXPECT_FALSE(segmentPressure(run.log, p));
    EXPECT_FALSE(segmentPressure(PressureSeries{{0, 1}, {1000, 1000}, {}, {}}));
}

TEST(FloorSegmentation, TheChangePointSignalFollowsTheTruePressureThroughStaysAndRides) {
    // The plot's signal for change points is built from the segments: at the middle of each simulated
    // stay it is the stay's true pressure (no noise, no wander), in the middle of each ride between the
    // two floors' levels.
    sim::PressureSimOptions o;
    o.seed = 11;
    const sim::SimulatedRun run = sim::simulateSteinmanHall(o);
    auto s = segmentPressure(run.log);
    ASSERT_TRUE(s);
    EXPECT_TRUE(s.value().smoothedHpa.empty()); // nothing kept per sample
    const std::vector<double> signal = segmentationSignal(run.log, s.value());
    ASSERT_EQ(signal.size(), run.log.size());
    auto at = [&](double t) {
        const auto i =
            std::lower_bound(run.log.timeS.begin(), run.log.timeS.end(), t) - run.log.timeS.begin();
        return signal[std::size_t(i)];
    };
    for (std::size_t k = 0; k < run.stays.size(); ++k)
        EXPECT_NEAR(at((run.stays[k].first + run.stays[k].second) / 2), run.stayPressureHpa[k], 0.03)
            << "stay " << k;
    for (std::size_t k = 0; k < run.rides.size(); ++k) {
        const double mid = at((run.rides[k].first + run.rides[k].second) / 2);
        EXPECT_GT(mid, std::min(run.stayPressureHpa[k], run.stayPressureHpa[k + 1])) << "ride " << k;
        EXPECT_LT(mid, std::max(run.stayPressureHpa[k], run.stayPressureHpa[k + 1])) << "ride " << k;
    }
    const std::vector<double> changes = signalChanges(signal);
    EXPECT_EQ(changes.front(), 0.0);
    EXPECT_NEAR(changes[100], std::abs(signal[100] - signal[99]), 1e-12);
}
