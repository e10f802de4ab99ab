// Doorplates (issue 5): 500 plates laid out, verified and written to one PDF (goal < 10 s), and the time to
// decode one plate's verification image with libdmtx against zxing-cpp, on the same images in the same run.
// Also: how few pixels per module the decoders still read, which ReferenceCamera::minPixelsPerModule rests
// on.
#include "io/code_reader.h"
#include "io/doorplate.h"
#include "io/doorplate_renderer.h"
#include "io/doorplate_sheet.h"
#include "io/doorplate_verifier.h"

#include <QFileInfo>
#include <QGuiApplication>
#include <QTemporaryDir>

#include <benchmark/benchmark.h>

#include <cmath>

using namespace waymark;

namespace {

/// A hospital of 500 places on 10 maps of 2 floors, with the details a doorplate shows.
const Project& bigHospital() {
    static const Project project = [] {
        Project p;
        p.name = QStringLiteral("Bispebjerg Hospital, building 60");
        p.floors = {Floor{QStringLiteral("f0"), QStringLiteral("Ground floor"), 0, 0.0, std::nullopt},
                    Floor{QStringLiteral("f1"), QStringLiteral("1st floor"), 1, 4.2, std::nullopt}};
        for (int m = 0; m < 10; ++m)
            p.maps.push_back(LocalMap{QStringLiteral("map-%1").arg(m), QStringLiteral("Wing %1").arg(m),
                                      m < 5 ? QStringLiteral("f0") : QStringLiteral("f1"),
                                      QStringLiteral("maps/wing%1.yaml").arg(m), nullptr, std::nullopt});
        const QStringList kinds{QStringLiteral("Ward"),       QStringLiteral("Røntgen"),
                                QStringLiteral("Laboratory"), QStringLiteral("Office"),
                                QStringLiteral("Storage"),    QStringLiteral("Clinic")};
        const QStringList departments{QStringLiteral("Intensive Care Unit"),
                                      QStringLiteral("Radiology; imaging"),
                                      QStringLiteral("Clinical Biochemistry"),
                                      QStringLiteral("Administration"),
                                      QStringLiteral("Logistics"),
                                      QStringLiteral("Outpatients")};
        for (int i = 0; i < 500; ++i) {
            Poi poi;
            poi.id = QStringLiteral("poi-%1").arg(i + 1);
            poi.name = QStringLiteral("%1 %2").arg(kinds[i % kinds.size()]).arg(i + 1);
            poi.mapId = QStringLiteral("map-%1").arg(i % 10);
            poi.department = departments[i % departments.size()];
            poi.room =
                QStringLiteral("60.%1.%2").arg(i % 10 < 5 ? 0 : 1).arg(i % 100, 2, 10, QLatin1Char('0'));
            poi.phone = QStringLiteral("+45 3863 %1").arg(5000 + i);
            poi.email = QStringLiteral("room%1@bispebjerg.example").arg(i + 1);
            poi.hours = i % 3 == 0 ? QStringLiteral("24/7") : QStringLiteral("Mon-Fri 08:00-16:00");
            p.pois.push_back(poi);
        }
        return p;
    }();
    return project;
}

QStringList poiIds(int n) {
    QStringList ids;
    for (int i = 0; i < n; ++i)
        ids << bigHospital().pois[std::size_t(i)].id;
    return ids;
}

void BM_500DoorplatesToPdfWithVerification(benchmark::State& state) {
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("plates.pdf"));
    const QStringList ids = poiIds(500);
    int verified = 0;
    for (auto _ : state) {
        DoorplateBatch batch = layoutDoorplates(bigHospital(), {}, defaultDoorplateTemplate(), ids);
        verifyPlates(batch.plates);
        verified = 0;
        std::vector<const Doorplate*> plates;
        for (const Doorplate& p : batch.plates) {
            verified += p.verification.status == PlateVerification::Status::Passed;
            plates.push_back(&p);
        }
        const SheetLayout layout = sheetLayout(QSizeF(125, 88), Paper::A4).value();
        if (writeDoorplatePdf(pdf, plates, layout, 600, QStringLiteral("bench")))
            state.SkipWithError("cannot write the PDF");
    }
    state.counters["plates"] = 500;
    state.counters["verified"] = verified;
    state.counters["pdf_MB"] = double(QFileInfo(pdf).size()) / 1e6;
}
BENCHMARK(BM_500DoorplatesToPdfWithVerification)->Unit(benchmark::kSecond)->Iterations(3)->UseRealTime();

/// The images verification decodes: each plate's code region rendered at 300 dpi.
const std::vector<QImage>& verificationImages() {
    static const std::vector<QImage> images = [] {
        DoorplateBatch batch = layoutDoorplates(bigHospital(), {}, defaultDoorplateTemplate(), poiIds(100));
        std::vector<QImage> out;
        for (const Doorplate& p : batch.plates)
            out.push_back(renderPlateRegion(p, verificationRegion(p), 300));
        return out;
    }();
    return images;
}

const std::vector<QByteArray>& verificationPayloads() {
    static const std::vector<QByteArray> payloads = [] {
        DoorplateBatch batch = layoutDoorplates(bigHospital(), {}, defaultDoorplateTemplate(), poiIds(100));
        std::vector<QByteArray> out;
        for (const Doorplate& p : batch.plates)
            out.push_back(p.payload);
        return out;
    }();
    return payloads;
}

void decodeAll(benchmark::State& state, CodeReader reader) {
    const auto& images = verificationImages();
    const auto& payloads = verificationPayloads();
    int correct = 0;
    for (auto _ : state) {
        correct = 0;
        for (std::size_t i = 0; i < images.size(); ++i)
            correct +=
                readCode(images[i], Symbology::DataMatrix, reader) == std::optional<QByteArray>(payloads[i]);
    }
    // Seconds per plate (shown with an SI prefix: 2.3m = 2.3 ms).
    state.counters["s_per_plate"] = benchmark::Counter(
        double(images.size()), benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
    state.counters["read_correctly"] = double(correct) / double(images.size());
    state.counters["image_px"] = images.front().width();
}

void BM_DecodePlateZxing(benchmark::State& state) {
    decodeAll(state, CodeReader::Zxing);
}
void BM_DecodePlateLibdmtx(benchmark::State& state) {
    decodeAll(state, CodeReader::Libdmtx);
}
BENCHMARK(BM_DecodePlateZxing)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_DecodePlateLibdmtx)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The code regions as a camera sees them at `pixelsPerModule`: rendered at 8 px per module, then
/// reduced with area averaging (what a lens and sensor do) and slightly blurred.
void readAtResolution(benchmark::State& state, CodeReader reader) {
    const double pixelsPerModule = double(state.range(0)) / 4.0;
    DoorplateBatch batch = layoutDoorplates(bigHospital(), {}, defaultDoorplateTemplate(), poiIds(40));
    std::vector<QImage> images;
    for (const Doorplate& p : batch.plates) {
        const double dpi = 8.0 * 25.4 / p.moduleMm();
        const QImage sharp = renderPlateRegion(p, verificationRegion(p), dpi);
        const QSize small = (QSizeF(sharp.size()) * (pixelsPerModule / 8.0)).toSize();
        images.push_back(sharp.scaled(small, Qt::IgnoreAspectRatio, Qt::SmoothTransformation));
    }
    int correct = 0;
    for (auto _ : state) {
        correct = 0;
        for (std::size_t i = 0; i < images.size(); ++i)
            correct += readCode(images[i], Symbology::DataMatrix, reader) ==
                       std::optional<QByteArray>(batch.plates[i].payload);
    }
    state.counters["px_per_module"] = pixelsPerModule;
    state.counters["read_correctly"] = double(correct) / double(images.size());
}

void BM_ZxingAtPixelsPerModule(benchmark::State& state) {
    readAtResolution(state, CodeReader::Zxing);
}
void BM_LibdmtxAtPixelsPerModule(benchmark::State& state) {
    readAtResolution(state, CodeReader::Libdmtx);
}
// Quarter pixels: 1.5, 2, 2.5, 3, 4 px per module.
BENCHMARK(BM_ZxingAtPixelsPerModule)
    ->Arg(6)
    ->Arg(8)
    ->Arg(10)
    ->Arg(12)
    ->Arg(16)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_LibdmtxAtPixelsPerModule)
    ->Arg(6)
    ->Arg(8)
    ->Arg(10)
    ->Arg(12)
    ->Arg(16)
    ->Iterations(1)
    ->Unit(benchmark::kMillisecond);

} // namespace

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen"); // fonts and painting, no display
    QGuiApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
