// The floor stack widget with 6 floors of 4000 x 4000 maps, rotating: frame times under Xvfb's
// llvmpipe. Issue #6 goal: median frame < 33 ms. Run under xvfb-run.
#include "widgets/floor_stack/floor_stack_view.h"
#include "widgets/floor_stack/vtk_gl_widget.h"

#include "model/document.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QSurfaceFormat>
#include <QTest>

#include <benchmark/benchmark.h>
#include <vtkCamera.h>
#include <vtkRenderer.h>

#include <sys/resource.h>

#include <algorithm>
#include <memory>

using namespace waymark;

namespace {

/// CPU seconds of the whole process (RUSAGE_SELF: llvmpipe rasterises on its own threads) or of the
/// calling thread (RUSAGE_THREAD).
double cpuS(int who) {
    rusage u{};
    getrusage(who, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           double(u.ru_utime.tv_usec + u.ru_stime.tv_usec) / 1e6;
}

/// A 4000 x 4000 floor (0.05 m cells, 200 m square): corridors, rooms, unknown closed rooms.
std::shared_ptr<const OccupancyGrid> bigFloor(int seed) {
    const int n = 4000;
    auto grid = std::make_shared<OccupancyGrid>(n, n, 0.05, Pose2D{-100, -100, 0}, OccupancyGrid::Free);
    for (int row = 0; row < n; ++row) {
        std::int8_t* cells = grid->row(row);
        for (int col = 0; col < n; ++col) {
            if (row % 240 < 4 || col % (180 + 20 * seed) < 4)
                cells[col] = (col % 120 < 30) ? OccupancyGrid::Free : OccupancyGrid::Occupied; // doors
            else if ((row / 480 + col / 600 + seed) % 5 == 0)
                cells[col] = OccupancyGrid::Unknown;
        }
    }
    return grid;
}

Project sixFloors() {
    Project p;
    p.name = QStringLiteral("6 floors of 4000 x 4000");
    for (int f = 0; f < 6; ++f) {
        const QString id = QStringLiteral("f%1").arg(f);
        p.floors.push_back(Floor{id, QStringLiteral("Floor %1").arg(f), f, 3.6 * f, std::nullopt});
        LocalMap m;
        m.id = QStringLiteral("m%1").arg(f);
        m.name = QStringLiteral("Map %1").arg(f);
        m.floorId = id;
        m.sourcePath = m.id + QStringLiteral(".yaml");
        m.grid = bigFloor(f);
        p.maps.push_back(m);
        for (int k = 0; k < 8; ++k) {
            Poi poi;
            poi.id = QStringLiteral("poi-%1-%2").arg(f).arg(k);
            poi.name = QStringLiteral("Room %1.%2").arg(f).arg(k);
            poi.mapId = m.id;
            poi.pose = Pose2D{-80.0 + 20 * k, -60.0 + 15 * k, 0};
            p.pois.push_back(poi);
        }
        SwitchingNode node;
        node.id = QStringLiteral("sn-%1").arg(f);
        node.tagId = f + 1;
        node.placements.insert(m.id, Pose2D{0, 0, 0});
        p.switchingNodes.push_back(node);
    }
    Connector lift;
    lift.id = QStringLiteral("lift");
    lift.name = QStringLiteral("Lift");
    for (int f = 0; f < 6; ++f)
        lift.nodeIds << QStringLiteral("sn-%1").arg(f);
    p.connectors.push_back(lift);
    return p;
}

void BM_FloorStack_6x4000x4000_Rotate(benchmark::State& state) {
    Document doc(sixFloors(), QString());
    QElapsedTimer setup;
    setup.start();
    FloorStackView view(&doc);
    view.resize(1280, 800);
    view.show();
    if (!QTest::qWaitForWindowExposed(&view)) {
        state.SkipWithError("no window (run under xvfb-run)");
        return;
    }
    FloorStackOptions o = view.scene().options();
    o.unknownTransparent = state.range(0) == 0;
    o.labels = state.range(1) != 0;
    o.textureLimitPx = int(state.range(2));
    view.scene().setOptions(doc.project(), o);
    // Rotating is what a mouse drag does: the view renders at its interactive resolution meanwhile.
    const bool interactive = state.range(3) != 0;
    view.glWidget()->setInteracting(interactive);
    view.glWidget()->renderNow(); // first frame uploads the textures
    const double setupMs = double(setup.elapsed());
    std::vector<double> frames;
    vtkCamera* camera = view.glWidget()->renderer()->GetActiveCamera();
    const double cpuBefore = cpuS(RUSAGE_SELF);
    const double mainBefore = cpuS(RUSAGE_THREAD);
    for (auto _ : state) {
        QElapsedTimer t;
        t.start();
        camera->Azimuth(3.0);
        if (state.range(4) != 0) {
            // What the event loop does for a frame: from the request to the frame on screen (render,
            // blit, swap).
            QEventLoop presented;
            QObject::connect(view.glWidget()->glWindow(), &QOpenGLWindow::frameSwapped, &presented,
                             &QEventLoop::quit);
            view.glWidget()->requestRender();
            presented.exec(QEventLoop::ExcludeUserInputEvents);
        } else
            view.glWidget()->renderNow();
        frames.push_back(double(t.nsecsElapsed()) / 1e6);
    }
    // CPU time of all threads per frame: what the frames cost whatever else the machine is doing.
    // The main thread's share is VTK's own work; the rest is llvmpipe's rasterising threads.
    state.counters["cpu_ms_per_frame"] = (cpuS(RUSAGE_SELF) - cpuBefore) * 1000.0 / double(frames.size());
    state.counters["main_thread_cpu_ms"] =
        (cpuS(RUSAGE_THREAD) - mainBefore) * 1000.0 / double(frames.size());
    std::sort(frames.begin(), frames.end());
    state.counters["median_frame_ms"] = frames[frames.size() / 2];
    state.counters["p90_frame_ms"] = frames[frames.size() * 9 / 10];
    state.counters["setup_ms"] = setupMs;
    state.counters["textures"] = view.scene().stats().texturesBuilt;
}

} // namespace

// Arguments: unknown cells shown (grey) or left clear; labels; texture side limit; rotating as a drag
// does (interactive resolution) or full-resolution frames; the VTK render alone (renderNow: render, blit,
// glFinish) or the whole repaint with Qt composing the widget into its window.
BENCHMARK(BM_FloorStack_6x4000x4000_Rotate)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(60)
    ->ArgNames({"unknown_shown", "labels", "texture_px", "interactive", "composited"})
    ->Args({0, 1, 2048, 1, 0})
    ->Args({0, 1, 2048, 1, 1})
    ->Args({0, 1, 2048, 0, 0})
    ->Args({0, 1, 2048, 0, 1})
    ->Args({1, 1, 2048, 1, 0})
    ->Args({0, 1, 1024, 1, 0});

int main(int argc, char** argv) {
    QSurfaceFormat::setDefaultFormat(VtkGlWidget::defaultFormat());
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
