// Issue #12: the pressure map of a 4000 × 4000-cell map from a one-hour 10 Hz log, < 1 s: the log
// segmented, its samples placed on the path and gridded, the elevator candidates found, and the PNG's
// image drawn (the map, the layer, the path, the candidates and the legend), as `waymark pressure-map` does.
#include "io/pressure_map_image.h"
#include "model/floor_segmentation.h"
#include "model/pressure_map.h"
#include "model/project.h"

#include <QGuiApplication>

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>

using namespace waymark;

namespace {

constexpr int kSide = 4000;      // cells
constexpr double kCellM = 0.05;  // a 200 m square
constexpr double kRateHz = 10.0; // the log's and the path's rate
constexpr double kHourS = 3600.0;

/// A hospital floor: corridors 2 m wide every 10 m both ways, walls between, rooms unknown.
std::shared_ptr<OccupancyGrid> floorGrid() {
    auto grid =
        std::make_shared<OccupancyGrid>(kSide, kSide, kCellM, Pose2D{0, 0, 0}, OccupancyGrid::Unknown);
    for (int row = 0; row < kSide; ++row)
        for (int column = 0; column < kSide; ++column) {
            const double x = std::fmod(column * kCellM, 10.0), y = std::fmod(row * kCellM, 10.0);
            if (x < 2.0 || y < 2.0)
                grid->set(column, row, x < 0.1 || y < 0.1 ? OccupancyGrid::Occupied : OccupancyGrid::Free);
        }
    return grid;
}

struct Scenario {
    Project project;
    PressureSeries log;
    Trajectory path;
};

/// The robot drives the corridors back and forth at 1 m/s for an hour, standing 60 s in an elevator
/// (riding one floor, 0.4 hPa) half-way; the log has pressure (weather, noise, a warm ward) and
/// temperature.
const Scenario& scenario() {
    static std::unique_ptr<Scenario> s;
    if (s)
        return *s;
    s = std::make_unique<Scenario>();
    LocalMap map;
    map.id = QStringLiteral("ward");
    map.name = QStringLiteral("Ward");
    map.grid = floorGrid();
    s->project.maps.push_back(map);
    std::mt19937 rng(5);
    std::normal_distribution<double> noise(0.0, 0.015);
    std::vector<StampedPose> poses;
    const double rideStart = kHourS / 2, rideEnd = rideStart + 60.0;
    double x = 1.0, y = 1.0, heading = 1.0; // along the corridor at y = 1 m, lanes 10 m apart
    for (int i = 0; i < int(kHourS * kRateHz); ++i) {
        const double t = i / kRateHz;
        if (t < rideStart || t > rideEnd) {
            x += heading / kRateHz;
            if (x > 199.0 || x < 1.0) {
                heading = -heading;
                y = std::fmod(y + 10.0, 200.0);
            }
        }
        poses.push_back({t, Eigen::Vector3d(x, y, 0.0), Eigen::Quaterniond::Identity()});
        const double floorHpa = t < rideStart ? 0.0 : t > rideEnd ? -0.4 : -0.4 * (t - rideStart) / 60.0;
        const double ward = 0.5 * std::exp(-((x - 100) * (x - 100) + (y - 101) * (y - 101)) / 800.0);
        s->log.timeS.push_back(t);
        s->log.pressureHpa.push_back(1010.0 + floorHpa + 0.2 * t / kHourS + noise(rng));
        s->log.temperatureC.push_back(21.0 + 2.0 * ward + noise(rng));
    }
    s->path = Trajectory(std::move(poses));
    return *s;
}

void BM_PressureMap_4000Map_Hour10Hz(benchmark::State& state) {
    const Scenario& s = scenario();
    const LocalMap& map = s.project.maps.front();
    std::size_t cells = 0, candidates = 0;
    for (auto _ : state) {
        auto segmentation = segmentPressure(s.log);
        if (!segmentation) {
            state.SkipWithError(qPrintable(segmentation.error().toString()));
            return;
        }
        PressureMapParameters p;
        p.quantity = MapQuantity::Temperature;
        auto layer = buildPressureMap(s.log, s.path, segmentation.value(), p);
        if (!layer) {
            state.SkipWithError(qPrintable(layer.error().toString()));
            return;
        }
        const QImage image = renderPressureMap(s.project, map, layer.value(), s.path, p.quantity);
        benchmark::DoNotOptimize(image.constBits());
        cells = layer.value().grid.cellsWithValue;
        candidates = layer.value().candidates.size();
    }
    state.counters["samples"] = double(s.log.size());
    state.counters["cells"] = double(cells);
    state.counters["candidates"] = double(candidates);
}

} // namespace

BENCHMARK(BM_PressureMap_4000Map_Hour10Hz)->Unit(benchmark::kMillisecond)->MinTime(3);

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen"); // fonts and painting, no display
    QGuiApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
