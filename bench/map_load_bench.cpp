// Loading a map (YAML + image -> thresholded cells) against cv::imread of the same image alone.
// Issue #2 goal: full load <= 1.3x imread, memory <= 1.5 bytes per cell.
#include "peak_memory.h"

#include "io/pgm_image.h"
#include "io/ros_map.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>

#include <cstdio>
#include <memory>

using namespace waymark;

namespace {

struct MapFile {
    QString yaml;
    QString image;
};

MapFile warehouse() {
    const QString dir = QStringLiteral(WAYMARK_TEST_DATA_DIR "/maps/nav2/");
    return {dir + QStringLiteral("warehouse.yaml"), dir + QStringLiteral("warehouse.pgm")};
}

/// A 10000 x 10000 trinary map (100 MB PGM) of walls, rooms and unknown space, written once.
MapFile bigMap() {
    static std::unique_ptr<QTemporaryDir> dir;
    if (!dir) {
        dir = std::make_unique<QTemporaryDir>();
        const int n = 10000;
        OccupancyGrid grid(n, n, 0.05, {-250, -250, 0}, OccupancyGrid::Free);
        for (int row = 0; row < n; ++row) {
            std::int8_t* cells = grid.row(row);
            for (int col = 0; col < n; ++col) {
                if (row % 200 < 3 || col % 160 < 3)
                    cells[col] = OccupancyGrid::Occupied;
                else if ((row / 1000 + col / 1000) % 7 == 0)
                    cells[col] = OccupancyGrid::Unknown;
            }
        }
        if (auto e = saveRosMap(dir->filePath(QStringLiteral("big.yaml")), grid, MapMode::Trinary,
                                QStringLiteral("big.pgm")))
            std::fprintf(stderr, "cannot write the big map: %s\n", qPrintable(e->toString()));
    }
    return {dir->filePath(QStringLiteral("big.yaml")), dir->filePath(QStringLiteral("big.pgm"))};
}

void reportMemory(benchmark::State& state, const MapFile& map) {
    // Peak resident memory added by one full load, per cell, measured outside the timed loop.
    const std::int64_t before = bench::residentBytes();
    bench::resetPeakResidentSet();
    auto loaded = loadRosMap(map.yaml);
    const std::int64_t peak = bench::peakResidentBytes();
    if (!loaded) {
        state.SkipWithError(qPrintable(loaded.error().toString()));
        return;
    }
    const double cells = double(loaded.value().grid.cellCount());
    state.counters["cells"] = cells;
    // The kernel's resident-set counters are updated in batches: meaningful for large maps only.
    if (cells >= 1e7)
        state.counters["peak_bytes_per_cell"] = double(peak - before) / cells;
}

void loadBenchmark(benchmark::State& state, const MapFile& map) {
    reportMemory(state, map); // first, while no earlier load of this size is cached by malloc
    for (auto _ : state) {
        auto loaded = loadRosMap(map.yaml);
        if (!loaded) {
            state.SkipWithError(qPrintable(loaded.error().toString()));
            return;
        }
        benchmark::DoNotOptimize(loaded.value().grid.data());
    }
}

void imreadBenchmark(benchmark::State& state, const MapFile& map) {
    for (auto _ : state) {
        cv::Mat img = cv::imread(map.image.toStdString(), cv::IMREAD_UNCHANGED);
        benchmark::DoNotOptimize(img.data);
    }
}

void BM_WaymarkLoad_Warehouse(benchmark::State& s) {
    loadBenchmark(s, warehouse());
}
void BM_CvImread_Warehouse(benchmark::State& s) {
    imreadBenchmark(s, warehouse());
}
void BM_WaymarkLoad_10000x10000(benchmark::State& s) {
    loadBenchmark(s, bigMap());
}
void BM_CvImread_10000x10000(benchmark::State& s) {
    imreadBenchmark(s, bigMap());
}

} // namespace

BENCHMARK(BM_WaymarkLoad_Warehouse)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CvImread_Warehouse)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WaymarkLoad_10000x10000)->Unit(benchmark::kMillisecond)->MinTime(3);
BENCHMARK(BM_CvImread_10000x10000)->Unit(benchmark::kMillisecond)->MinTime(3);

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
