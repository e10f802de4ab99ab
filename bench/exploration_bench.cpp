// Exploration runs (issue 11): finding codes and their poses in decoded frames, with and without a code,
// at VGA and 1280 × 800, beside zxing-cpp called as its ZXingReader tool calls it on the same frames;
// image file decoding timed apart; and a whole run annotated end to end.
//
// The frames come from simulated runs (waymark-explore-sim): set WAYMARK_BENCH_RUN_VGA and
// WAYMARK_BENCH_RUN_HD to their folders (scripts/bench-exploration makes them and runs this).
#include "io/code_detector.h"
#include "io/exploration_run.h"
#include "io/run_annotation.h"
#include "io/run_scanner.h"
#include "io/square_pnp.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <ZXing/ReadBarcode.h>

#include <benchmark/benchmark.h>

#include <opencv2/imgcodecs.hpp>

#include <cstdlib>
#include <map>

using namespace waymark;

namespace {

struct Frames {
    ExplorationRun run;
    std::vector<QByteArray> files; ///< the encoded images, as read from disk
    std::vector<cv::Mat> withCode, withoutCode;
    std::vector<cv::Mat> decoded; ///< of withCode, the frames where a code is read (not just in view)
    bool ok = false;
};

/// The run in the folder an environment variable names: every frame decoded, split by the truth file
/// into frames that show a code and frames that show none.
const Frames& frames(const char* variable) {
    static std::map<std::string, Frames> cache;
    auto [it, fresh] = cache.try_emplace(variable);
    Frames& f = it->second;
    if (!fresh)
        return f;
    const char* folder = std::getenv(variable);
    if (!folder)
        return f;
    auto run = readExplorationRun(QString::fromLocal8Bit(folder));
    if (!run)
        return f;
    f.run = std::move(run).value();
    QFile truthFile(f.run.folder + QStringLiteral("/truth.json"));
    truthFile.open(QIODevice::ReadOnly);
    const QJsonArray truth =
        QJsonDocument::fromJson(truthFile.readAll()).object()[QStringLiteral("frames")].toArray();
    for (std::size_t i = 0; i < f.run.frames.size(); ++i) {
        QFile image(f.run.frames[i].path);
        image.open(QIODevice::ReadOnly);
        f.files.push_back(image.readAll());
        const cv::Mat grey = cv::imdecode(
            cv::Mat(1, int(f.files.back().size()), CV_8UC1, f.files.back().data()), cv::IMREAD_GRAYSCALE);
        const bool shows =
            int(i) < truth.size() && !truth[int(i)][QStringLiteral("codes")].toArray().isEmpty();
        (shows ? f.withCode : f.withoutCode).push_back(grey);
    }
    const CodeDetector detector;
    for (const cv::Mat& frame : f.withCode)
        if (!detector.detect(frame).empty())
            f.decoded.push_back(frame);
    f.ok = !f.withCode.empty() && !f.withoutCode.empty() && !f.decoded.empty();
    return f;
}

const char* runVariable(int resolution) {
    return resolution == 0 ? "WAYMARK_BENCH_RUN_VGA" : "WAYMARK_BENCH_RUN_HD";
}

void BM_FindCodesAndPoses(benchmark::State& state) {
    const Frames& f = frames(runVariable(int(state.range(0))));
    if (!f.ok) {
        state.SkipWithError("set WAYMARK_BENCH_RUN_VGA / _HD to simulated runs (scripts/bench-exploration)");
        return;
    }
    const int kind = int(state.range(1)); // 0 no code in view, 1 a code in view, 2 a code read
    const std::vector<cv::Mat>& set = kind == 0 ? f.withoutCode : kind == 1 ? f.withCode : f.decoded;
    const CodeDetector detector;
    std::size_t i = std::size_t(state.thread_index()) * 7;
    std::int64_t found = 0;
    for (auto _ : state) {
        const cv::Mat& frame = set[i++ % set.size()];
        for (const DetectedCode& code : detector.detect(frame)) {
            const CornerQuad ideal = idealCorners(code, f.run.camera);
            benchmark::DoNotOptimize(solveSquarePose(ideal, f.run.camera, 0.15));
            ++found;
        }
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["codes_per_frame"] = benchmark::Counter(double(found) / double(state.iterations()));
    state.SetLabel(kind == 0 ? "no code in view" : kind == 1 ? "a code in view" : "a code read");
}
BENCHMARK(BM_FindCodesAndPoses)
    ->ArgsProduct({{0, 1}, {0, 1, 2}})
    ->ArgNames({"hd", "code"})
    ->Threads(1)
    ->Threads(2)
    ->UseRealTime();

/// zxing-cpp as ZXingReader (zxing-cpp-tools 1.4) reads an image: the whole frame, try harder, try
/// rotated, the format asked for.
void BM_ZxingReaderLike(benchmark::State& state) {
    const Frames& f = frames(runVariable(int(state.range(0))));
    if (!f.ok) {
        state.SkipWithError("set WAYMARK_BENCH_RUN_VGA / _HD");
        return;
    }
    const int kind = int(state.range(1));
    const std::vector<cv::Mat>& set = kind == 0 ? f.withoutCode : kind == 1 ? f.withCode : f.decoded;
    ZXing::DecodeHints hints;
    hints.setFormats(ZXing::BarcodeFormat::DataMatrix);
    hints.setTryHarder(true);
    hints.setTryRotate(true);
    std::size_t i = std::size_t(state.thread_index()) * 7;
    std::int64_t found = 0;
    for (auto _ : state) {
        const cv::Mat& frame = set[i++ % set.size()];
        const ZXing::ImageView view(frame.data, frame.cols, frame.rows, ZXing::ImageFormat::Lum,
                                    int(frame.step[0]));
        found += std::int64_t(ZXing::ReadBarcodes(view, hints).size());
    }
    state.SetItemsProcessed(state.iterations());
    state.counters["codes_per_frame"] = benchmark::Counter(double(found) / double(state.iterations()));
}
BENCHMARK(BM_ZxingReaderLike)
    ->ArgsProduct({{0, 1}, {0, 1, 2}})
    ->ArgNames({"hd", "code"})
    ->Threads(1)
    ->Threads(2)
    ->UseRealTime();

/// Reading an image file into grey pixels, what the annotation pays on top of finding the codes.
void BM_DecodeImageFile(benchmark::State& state) {
    const Frames& f = frames(runVariable(int(state.range(0))));
    if (!f.ok) {
        state.SkipWithError("set WAYMARK_BENCH_RUN_VGA / _HD");
        return;
    }
    std::size_t i = std::size_t(state.thread_index()) * 7;
    for (auto _ : state) {
        const QByteArray& file = f.files[i++ % f.files.size()];
        benchmark::DoNotOptimize(cv::imdecode(
            cv::Mat(1, int(file.size()), CV_8UC1, const_cast<char*>(file.data())), cv::IMREAD_GRAYSCALE));
    }
    state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_DecodeImageFile)->Arg(0)->Arg(1)->ArgName("hd")->Threads(1)->Threads(2)->UseRealTime();

/// A whole run, as `waymark annotate` does it: files read and decoded, codes found and fused, the
/// plan made (both cores).
void BM_AnnotateRun(benchmark::State& state) {
    const char* folder = std::getenv(runVariable(int(state.range(0))));
    if (!folder) {
        state.SkipWithError("set WAYMARK_BENCH_RUN_VGA / _HD");
        return;
    }
    std::int64_t frames = 0, codes = 0;
    for (auto _ : state) {
        auto run = readExplorationRun(QString::fromLocal8Bit(folder));
        if (!run) {
            state.SkipWithError(qPrintable(run.error().toString()));
            return;
        }
        auto scan = scanExplorationRun(run.value(), ScanOptions{});
        const RunFindings findings = fuseRunScan(scan.value(), run.value().camera);
        benchmark::DoNotOptimize(planAnnotation(Project{}, QStringLiteral("icu"), findings.findings));
        frames += scan.value().totalFrames;
        codes += std::int64_t(findings.findings.size());
    }
    state.counters["frames"] = benchmark::Counter(double(frames) / double(state.iterations()));
    state.counters["codes"] = benchmark::Counter(double(codes) / double(state.iterations()));
}
BENCHMARK(BM_AnnotateRun)
    ->Arg(0)
    ->Arg(1)
    ->ArgName("hd")
    ->Unit(benchmark::kMillisecond)
    ->Iterations(3)
    ->UseRealTime();

} // namespace

BENCHMARK_MAIN();
