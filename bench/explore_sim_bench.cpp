// Issue 11: the exploration-run simulator's cost per frame on the demo ICU run — rendering (walls,
// floor, ceiling, codes), the sensor's effects, and JPEG encoding, timed apart, at 640 × 480 and 1280 × 800.
#include "sim/explore/exploration_run.h"

#include "io/project_file.h"

#include <benchmark/benchmark.h>
#include <opencv2/imgcodecs.hpp>

#include <QGuiApplication>

#include <memory>

using namespace waymark;
using namespace waymark::explore;

namespace {

struct Fixture {
    ExploreOptions options;
    PlannedRun run;
    std::vector<std::size_t> withPlate, without; // frame indices
};

const Fixture& fixture(int width) {
    static std::map<int, std::unique_ptr<Fixture>> fixtures;
    auto& f = fixtures[width];
    if (!f) {
        f = std::make_unique<Fixture>();
        f->options.width = width;
        f->options.height = width == 640 ? 480 : 800;
        const QString path = QStringLiteral(WAYMARK_SOURCE_DIR "/resources/demo/bispebjerg.waymark");
        Project project = readProjectFile(path).value();
        loadProjectMaps(project, path);
        f->run = planRun(project, path, QStringLiteral("icu"), f->options).value();
        for (std::size_t i = 0; i < f->run.frames.size(); ++i) {
            const auto& s = f->run.frames[i].sightings;
            const bool plate = std::any_of(s.begin(), s.end(), [&](const Sighting& x) {
                return f->run.scene.codes[std::size_t(x.code)].kind == CodeKind::Doorplate &&
                       x.distanceM < 2.0;
            });
            (plate ? f->withPlate : f->without).push_back(i);
        }
    }
    return *f;
}

void renderFrames(benchmark::State& state, bool plate) {
    const Fixture& f = fixture(int(state.range(0)));
    const auto& frames = plate ? f.withPlate : f.without;
    FrameRenderer renderer(f.run.camera, f.run.rig);
    cv::Mat radiance;
    std::size_t k = 0;
    for (auto _ : state) {
        renderer.render(f.run.scene, f.run.frames[frames[k++ % frames.size()]].base, radiance);
        benchmark::DoNotOptimize(radiance.data);
    }
}

void BM_RenderFrameWithDoorplate(benchmark::State& state) {
    renderFrames(state, true);
}
void BM_RenderFrameWithoutCode(benchmark::State& state) {
    renderFrames(state, false);
}

void BM_SensorEffects(benchmark::State& state) {
    const Fixture& f = fixture(int(state.range(0)));
    FrameRenderer renderer(f.run.camera, f.run.rig);
    cv::Mat radiance;
    renderer.render(f.run.scene, f.run.frames[f.withPlate.front()].base, radiance);
    std::uint64_t seed = 0;
    for (auto _ : state) {
        const cv::Mat image =
            applySensor(radiance, f.options.sensor, FrameLight::at(1.0, 1), {2.0, 0.3}, ++seed);
        benchmark::DoNotOptimize(image.data);
    }
}

void BM_EncodeJpeg(benchmark::State& state) {
    const Fixture& f = fixture(int(state.range(0)));
    FrameRenderer renderer(f.run.camera, f.run.rig);
    const cv::Mat image = renderFrame(f.run, renderer, f.withPlate.front(), f.options);
    std::vector<uchar> bytes;
    for (auto _ : state) {
        cv::imencode(".jpg", image, bytes, {cv::IMWRITE_JPEG_QUALITY, 90});
        benchmark::DoNotOptimize(bytes.data());
    }
}

BENCHMARK(BM_RenderFrameWithDoorplate)->Arg(640)->Arg(1280)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RenderFrameWithoutCode)->Arg(640)->Arg(1280)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SensorEffects)->Arg(640)->Arg(1280)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EncodeJpeg)->Arg(640)->Arg(1280)->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen"); // plates are painted with fonts
    QGuiApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    return 0;
}
