// The editor's responsiveness (issue #3): opening the demo project up to the first painted map, and the
// frame time of panning and zooming a 10000 x 10000 map carrying 5000 annotations. Run under Xvfb:
//   xvfb-run -a build/bench/waymark_editor_bench
#include "app/gui/live_session.h"
#include "app/gui/main_window.h"
#include "widgets/map_editor/map_scene.h"
#include "widgets/map_editor/map_view.h"
#include "widgets/map_editor/robot_layer_item.h"

#include <QApplication>
#include <QDateTime>
#include <QElapsedTimer>
#include <QRandomGenerator>
#include <QScrollBar>
#include <QStandardPaths>
#include <QTest>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

using namespace waymark;

namespace {

void reportPercentiles(benchmark::State& state, std::vector<double> ms) {
    if (ms.empty())
        return;
    std::sort(ms.begin(), ms.end());
    state.counters["median_ms"] = ms[ms.size() / 2];
    state.counters["p95_ms"] = ms[std::min(ms.size() - 1, ms.size() * 95 / 100)];
    state.counters["max_ms"] = ms.back();
}

void BM_OpenDemoAndShowFirstMap(benchmark::State& state) {
    std::vector<double> ms;
    for (auto _ : state) {
        QElapsedTimer timer;
        timer.start();
        MainWindow window;
        window.openProject(QStringLiteral(WAYMARK_SOURCE_DIR "/resources/demo/bispebjerg.waymark"));
        window.show();
        if (!QTest::qWaitForWindowExposed(&window))
            state.SkipWithError("the window was never shown");
        window.mapView()->viewport()->repaint();
        ms.push_back(timer.nsecsElapsed() / 1e6);
        state.SetIterationTime(ms.back() / 1e3);
    }
    reportPercentiles(state, ms);
}

/// The big map, its scene and a 1400 x 900 view, built once.
struct BigMapFixture {
    Document document;
    SelectionModel selection;
    std::unique_ptr<MapScene> scene;
    MapView view;

    BigMapFixture()
        : document(makeProject(), QString()) {
        selection.setDocument(&document);
        scene = std::make_unique<MapScene>(&document, &selection, QStringLiteral("campus"));
        view.resize(1400, 900);
        view.setMapScene(scene.get());
        view.show();
        if (!QTest::qWaitForWindowExposed(&view))
            std::fputs("the view was never shown\n", stderr);
    }

    static Project makeProject() {
        const int n = 10000;
        auto grid = std::make_shared<OccupancyGrid>(n, n, 0.05, Pose2D{}, OccupancyGrid::Free);
        for (int row = 0; row < n; ++row) {
            std::int8_t* cells = grid->row(row);
            for (int col = 0; col < n; ++col)
                if (row % 120 < 3 || col % 90 < 3)
                    cells[col] = OccupancyGrid::Occupied;
                else if ((row / 900 + col / 700) % 5 == 0)
                    cells[col] = OccupancyGrid::Unknown;
        }
        Project project;
        project.maps = {LocalMap{
            QStringLiteral("campus"), QStringLiteral("Campus"), {}, QStringLiteral("c.yaml"), grid, {}}};
        QRandomGenerator rng(7);
        for (int i = 0; i < 5000; ++i) {
            Poi poi;
            poi.id = QStringLiteral("poi-%1").arg(i);
            poi.name = QStringLiteral("Room %1").arg(i);
            poi.mapId = QStringLiteral("campus");
            poi.pose = {rng.bounded(500.0), rng.bounded(500.0), rng.bounded(6.28)};
            project.pois.push_back(poi);
        }
        return project;
    }
};

BigMapFixture& bigMap() {
    static BigMapFixture fixture;
    return fixture;
}

void BM_PanFrame(benchmark::State& state) {
    BigMapFixture& f = bigMap();
    f.view.fitMap();
    // Zoomed in to state.range(0) / 10 pixels per cell.
    f.view.zoomBy(state.range(0) / 10.0 / f.view.pixelsPerCell(), f.view.viewport()->rect().center());
    std::vector<double> ms;
    int step = 0;
    for (auto _ : state) {
        QScrollBar* h = f.view.horizontalScrollBar();
        QScrollBar* v = f.view.verticalScrollBar();
        h->setValue(h->value() + ((step / 40) % 2 ? -37 : 37));
        v->setValue(v->value() + ((step / 25) % 2 ? -23 : 23));
        ++step;
        QElapsedTimer timer;
        timer.start();
        f.view.viewport()->repaint();
        ms.push_back(timer.nsecsElapsed() / 1e6);
        state.SetIterationTime(ms.back() / 1e3);
    }
    reportPercentiles(state, ms);
}

void BM_ZoomFrame(benchmark::State& state) {
    BigMapFixture& f = bigMap();
    f.view.fitMap();
    std::vector<double> ms;
    int step = 0;
    for (auto _ : state) {
        // Sweep from the whole map down to single cells and back, at the cursor.
        const bool in = (step / 60) % 2 == 0;
        ++step;
        f.view.zoomBy(in ? 1.12 : 1 / 1.12, QPoint(500, 400));
        QElapsedTimer timer;
        timer.start();
        f.view.viewport()->repaint();
        ms.push_back(timer.nsecsElapsed() / 1e6);
        state.SetIterationTime(ms.back() / 1e3);
    }
    reportPercentiles(state, ms);
}

/// A frame of a live fleet: 1000 robots on one 10000 x 10000 map, all moving, markers and trails
/// updated (as MainWindow::updateRobots does for each coalesced snapshot) and the view repainted.
void BM_RobotsFrame(benchmark::State& state) {
    BigMapFixture& f = bigMap();
    f.view.fitMap();
    f.view.zoomBy(2.0 / f.view.pixelsPerCell(), f.view.viewport()->rect().center()); // 2 px per cell
    const int robots = int(state.range(0));
    std::vector<RobotMarker> markers(static_cast<std::size_t>(robots));
    QRandomGenerator rng(3);
    const QPointF centre = f.view.mapToScene(f.view.viewport()->rect().center());
    const Point2D c = f.scene->toMap(centre);
    for (int i = 0; i < robots; ++i) {
        RobotMarker& m = markers[std::size_t(i)];
        m.id = QStringLiteral("sim/robot-%1").arg(i);
        m.label = QStringLiteral("robot-%1").arg(i);
        m.pose = {c.x + rng.bounded(60.0) - 30, c.y + rng.bounded(40.0) - 20, rng.bounded(6.28)};
    }
    std::vector<double> ms;
    for (auto _ : state) {
        QElapsedTimer timer;
        timer.start();
        for (RobotMarker& m : markers) {
            m.pose.x += 0.05 * std::cos(m.pose.theta);
            m.pose.y += 0.05 * std::sin(m.pose.theta);
            m.trail.push_back({m.pose.x, m.pose.y});
            if (m.trail.size() > 100)
                m.trail.erase(m.trail.begin());
        }
        f.scene->setRobots(markers);
        f.view.viewport()->repaint();
        ms.push_back(timer.nsecsElapsed() / 1e6);
        state.SetIterationTime(ms.back() / 1e3);
    }
    f.scene->setRobots({});
    reportPercentiles(state, ms);
}

/// The whole window's frame with a live fleet (issue #7): N robots on the open map of the demo, each
/// with a new visualization since the last frame (as 1000 robots at 10 Hz give every 33 ms), then what
/// one coalesced update costs the GUI thread: the snapshot, the Fleet and Connections docks, the robot
/// layer and the repaint of everything that changed.
void BM_LiveFleetWindowFrame(benchmark::State& state) {
    MainWindow window;
    window.resize(1400, 900);
    window.openProject(QStringLiteral(WAYMARK_SOURCE_DIR "/resources/demo/bispebjerg.waymark"));
    window.openMap(QStringLiteral("entrance"));
    window.show();
    if (!QTest::qWaitForWindowExposed(&window))
        state.SkipWithError("the window was never shown");
    const LocalMap* map = window.document()->project().find<LocalMap>(QStringLiteral("entrance"));
    const double w = map->grid->width() * map->grid->resolution();
    const double h = map->grid->height() * map->grid->resolution();
    FleetModel& fleet = window.liveSession()->fleet();
    const int robots = int(state.range(0));
    struct Sim {
        RobotKey key;
        Pose2D pose;
    };
    std::vector<Sim> sims;
    QRandomGenerator rng(11);
    for (int i = 0; i < robots; ++i) {
        Sim s{{QStringLiteral("bench"), QStringLiteral("robot-%1").arg(i)},
              {map->grid->origin().x + rng.bounded(w), map->grid->origin().y + rng.bounded(h),
               rng.bounded(6.28)}};
        StateReport report;
        report.header = {1, QDateTime::currentDateTimeUtc(), QStringLiteral("2.0.0"), s.key};
        report.position = AgvPosition{s.pose.x, s.pose.y, s.pose.theta, map->id, true};
        report.batteryCharge = 80;
        report.driving = true;
        fleet.apply(report);
        sims.push_back(s);
    }
    // Every robot 6 cm on, with a visualization message (a trail point every 5 cm).
    qint64 sequence = 2;
    const auto drive = [&] {
        for (Sim& s : sims) {
            s.pose.x += 0.06 * std::cos(s.pose.theta);
            s.pose.y += 0.06 * std::sin(s.pose.theta);
            VisualizationReport v;
            v.header = {sequence, QDateTime::currentDateTimeUtc(), QStringLiteral("2.0.0"), s.key};
            v.position = AgvPosition{s.pose.x, s.pose.y, s.pose.theta, map->id, true};
            fleet.apply(v);
        }
        ++sequence;
    };
    for (int step = 0; step < 600; ++step) // they have been driving a while: full 600-point trails
        drive();
    std::vector<double> ms;
    for (auto _ : state) {
        drive();
        QElapsedTimer timer;
        timer.start();
        window.liveSession()->publish();
        QCoreApplication::processEvents(); // the repaints the update asked for
        ms.push_back(timer.nsecsElapsed() / 1e6);
        state.SetIterationTime(ms.back() / 1e3);
    }
    reportPercentiles(state, ms);
}

} // namespace

BENCHMARK(BM_LiveFleetWindowFrame)
    ->Arg(100)
    ->Arg(1000)
    ->UseManualTime()
    ->Iterations(150)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RobotsFrame)
    ->Arg(100)
    ->Arg(1000)
    ->UseManualTime()
    ->Iterations(150)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_OpenDemoAndShowFirstMap)->UseManualTime()->Iterations(10)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PanFrame)
    ->Arg(5)
    ->Arg(20)
    ->Arg(160)
    ->UseManualTime()
    ->Iterations(400)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ZoomFrame)->UseManualTime()->Iterations(480)->Unit(benchmark::kMillisecond);

int main(int argc, char** argv) {
    QStandardPaths::setTestModeEnabled(true);
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
