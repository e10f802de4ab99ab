// Segmentation of one week of 10 Hz barometer samples (6,048,000 rows) from CSV, parsing included.
// Issue #6 goal: < 2 s; issue #12 (change points, boundaries refined): < 1 s.
#include "io/pressure_log.h"
#include "model/floor_segmentation.h"
#include "model/pressure_drift.h"
#include "sim/pressure_simulator.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>

#include <cstdio>
#include <memory>

using namespace waymark;

namespace {

struct WeekLogs {
    QString log;
    QString reference;
};

/// A simulated week at 10 Hz (Steinman Hall, stays of 10–60 min) and its reference barometer, written once.
const WeekLogs& week() {
    static std::unique_ptr<QTemporaryDir> dir;
    static WeekLogs files;
    if (!dir) {
        dir = std::make_unique<QTemporaryDir>();
        sim::PressureSimOptions o;
        o.rateHz = 10;
        o.seed = 42;
        const sim::SimulatedRun run = sim::simulateLongRun(7 * 86400.0, o);
        files = {dir->filePath(QStringLiteral("week.csv")), dir->filePath(QStringLiteral("week-ref.csv"))};
        if (auto e = writePressureLog(files.log, run.log, PressureLogFormat::SensorLogger))
            std::fprintf(stderr, "%s\n", qPrintable(e->toString()));
        if (auto e = writePressureLog(files.reference, run.reference, PressureLogFormat::SensorLogger))
            std::fprintf(stderr, "%s\n", qPrintable(e->toString()));
    }
    return files;
}

void BM_ParseAndSegment_Week10Hz(benchmark::State& state) {
    const WeekLogs& f = week();
    std::size_t rows = 0, floors = 0;
    for (auto _ : state) {
        auto log = readPressureLog(f.log);
        if (!log) {
            state.SkipWithError(qPrintable(log.error().toString()));
            return;
        }
        auto s = segmentPressure(log.value().series);
        if (!s) {
            state.SkipWithError(qPrintable(s.error().toString()));
            return;
        }
        rows = log.value().series.size();
        floors = s.value().floors.size();
        benchmark::DoNotOptimize(s.value().floors.data());
    }
    state.counters["rows"] = double(rows);
    state.counters["floors"] = double(floors);
    state.counters["file_MB"] = double(QFileInfo(f.log).size()) / 1e6;
}

void BM_ParseAndSegmentWithReference_Week10Hz(benchmark::State& state) {
    const WeekLogs& f = week();
    std::size_t floors = 0;
    for (auto _ : state) {
        auto log = readPressureLog(f.log);
        auto ref = readPressureLog(f.reference);
        if (!log || !ref) {
            state.SkipWithError("cannot read the logs");
            return;
        }
        auto corrected = correctDrift(log.value().series, ref.value().series);
        auto s = segmentPressure(corrected.value().corrected);
        floors = s ? s.value().floors.size() : 0;
        benchmark::DoNotOptimize(floors);
    }
    state.counters["floors"] = double(floors);
}

void BM_ParseOnly_Week10Hz(benchmark::State& state) {
    const WeekLogs& f = week();
    for (auto _ : state) {
        auto log = readPressureLog(f.log);
        benchmark::DoNotOptimize(log.value().series.pressureHpa.data());
    }
}

void BM_SegmentOnly_Week10Hz(benchmark::State& state) {
    auto log = readPressureLog(week().log);
    for (auto _ : state) {
        auto s = segmentPressure(log.value().series);
        benchmark::DoNotOptimize(s.value().floors.data());
    }
}

} // namespace

BENCHMARK(BM_ParseAndSegment_Week10Hz)->Unit(benchmark::kMillisecond)->MinTime(5);
BENCHMARK(BM_ParseAndSegmentWithReference_Week10Hz)->Unit(benchmark::kMillisecond)->MinTime(5);
BENCHMARK(BM_ParseOnly_Week10Hz)->Unit(benchmark::kMillisecond)->MinTime(3);
BENCHMARK(BM_SegmentOnly_Week10Hz)->Unit(benchmark::kMillisecond)->MinTime(3);

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
