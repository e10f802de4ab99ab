#include "run_scanner.h"

#include "square_pnp.h"

#include "model/vcard.h"

#include <QElapsedTimer>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <thread>

namespace waymark {

namespace {

struct FrameResult {
    bool opened = false;
    QString problem;
    std::vector<DetectedCode> codes;
    double decodeS = 0.0;
    double detectS = 0.0;
};

FrameResult processFrame(const RunFrame& frame, const CameraModel& camera, const CodeDetector& detector) {
    FrameResult result;
    QElapsedTimer timer;
    timer.start();
    const cv::Mat grey = readGreyImage(frame.path, result.problem);
    result.decodeS = timer.nsecsElapsed() * 1e-9;
    if (grey.empty())
        return result;
    if ((camera.width && grey.cols != camera.width) || (camera.height && grey.rows != camera.height)) {
        result.problem = QStringLiteral("is %1 × %2 pixels; the calibration is for %3 × %4")
                             .arg(grey.cols)
                             .arg(grey.rows)
                             .arg(camera.width)
                             .arg(camera.height);
        return result;
    }
    result.opened = true;
    timer.restart();
    result.codes = detector.detect(grey);
    result.detectS = timer.nsecsElapsed() * 1e-9;
    return result;
}

/// How fast the code's corners move in the (ideal) image around time t, as the robot moves along its
/// path (±50 ms), for the code where this sighting's best solution puts it.
Eigen::Matrix<double, 8, 1> cornerVelocity(const ExplorationRun& run, const CodeSighting& s, double width,
                                           double t) {
    Eigen::Matrix<double, 8, 1> velocity = Eigen::Matrix<double, 8, 1>::Zero();
    constexpr double h = 0.05;
    const double t0 = std::max(run.trajectory.startTime(), t - h),
                 t1 = std::min(run.trajectory.endTime(), t + h);
    const auto a = run.trajectory.poseAt(t0, 1e9), b = run.trajectory.poseAt(t1, 1e9);
    if (s.candidates.empty() || !a || !b || t1 <= t0)
        return velocity;
    const Eigen::Isometry3d codeInMap = s.mapFromCamera * s.candidates.front().cameraFromCode;
    const Eigen::Isometry3d cameraA = (*a * run.rig.cameraInBase).inverse() * codeInMap;
    const Eigen::Isometry3d cameraB = (*b * run.rig.cameraInBase).inverse() * codeInMap;
    const auto corners = codeCornerPoints(width);
    for (int c = 0; c < 4; ++c) {
        const Eigen::Vector3d qa = cameraA * corners[std::size_t(c)], qb = cameraB * corners[std::size_t(c)];
        if (qa.z() <= 1e-3 || qb.z() <= 1e-3)
            return Eigen::Matrix<double, 8, 1>::Zero();
        velocity.segment<2>(2 * c) = (run.camera.project(qb) - run.camera.project(qa)) / (t1 - t0);
    }
    return velocity;
}

QString keyOf(const DetectedCode& code) {
    if (code.symbology == CodeSymbology::Aruco)
        return QStringLiteral("aruco:%1").arg(code.markerId);
    return toString(code.symbology) + QLatin1Char(':') + QString::fromUtf8(code.text);
}

} // namespace

std::optional<DoorplateIdentity> doorplateIdentity(const QByteArray& text) {
    const QString s = QString::fromUtf8(text);
    if (!s.trimmed().startsWith(QLatin1String("BEGIN:VCARD"), Qt::CaseInsensitive))
        return std::nullopt;
    auto card = parseVCard(s);
    if (!card)
        return std::nullopt;
    auto value = [&](const char* name, int component = 0) {
        const VCardProperty* p = card.value().find(QLatin1String(name));
        return p ? p->values.value(component).trimmed() : QString();
    };
    DoorplateIdentity id;
    id.name = value("FN");
    if (id.name.isEmpty())
        return std::nullopt;
    id.poiId = value("X-WAYMARK-POI");
    id.mapId = value("X-WAYMARK-MAP");
    id.department = value("ORG", 1);
    id.room = value("ADR", 1);
    bool ok = false;
    const double width = value("X-WAYMARK-WIDTH-MM").toDouble(&ok);
    id.widthMm = ok && std::isfinite(width) && width > 0 ? width : 0.0;
    return id;
}

QString ScannedCode::label() const {
    if (symbology == CodeSymbology::Aruco)
        return QStringLiteral("marker %1").arg(markerId);
    if (doorplate)
        return QStringLiteral("doorplate “%1”").arg(doorplate->name);
    return QStringLiteral("%1 code “%2”").arg(toString(symbology), QString::fromUtf8(text.left(40)));
}

Result<RunScan> scanExplorationRun(const ExplorationRun& run, const ScanOptions& options,
                                   const std::function<bool(int, int)>& progress) {
    const CodeDetector detector(options.detector);
    const int total = int(run.frames.size());
    std::vector<FrameResult> results(static_cast<std::size_t>(total));
    std::atomic<int> next{0}, done{0};
    std::atomic<bool> cancelled{false};
    const int threads =
        options.threads > 0 ? options.threads : std::max(1, int(std::thread::hardware_concurrency()));
    auto work = [&] {
        for (int i = next++; i < total && !cancelled; i = next++) {
            results[std::size_t(i)] = processFrame(run.frames[std::size_t(i)], run.camera, detector);
            ++done;
        }
    };
    // With a progress callback the calling thread only reports (a GUI's progress bar lives there).
    std::vector<std::thread> pool;
    for (int t = progress ? 0 : 1; t < threads; ++t)
        pool.emplace_back(work);
    if (progress) {
        while (done < total && !cancelled) {
            if (!progress(done, total))
                cancelled = true;
            else
                std::this_thread::sleep_for(std::chrono::milliseconds(30));
        }
    } else {
        work();
    }
    for (std::thread& t : pool)
        t.join();
    if (cancelled)
        return Error{run.folder, {}, QStringLiteral("cancelled"), {}};
    if (progress)
        progress(total, total);

    RunScan scan;
    scan.totalFrames = total;
    std::map<QString, std::size_t> index;
    QStringList noWidth;
    for (int i = 0; i < total; ++i) {
        const RunFrame& frame = run.frames[std::size_t(i)];
        FrameResult& r = results[std::size_t(i)];
        scan.decodeSeconds += r.decodeS;
        scan.detectSeconds += r.detectS;
        if (!r.opened) {
            ++scan.unreadableFrames;
            scan.warnings << QStringLiteral("%1/images.txt: line %2: %3 %4; the frame is skipped")
                                 .arg(run.folder)
                                 .arg(frame.line)
                                 .arg(frame.path, r.problem);
            continue;
        }
        if (r.codes.empty())
            continue;
        ++scan.framesWithCode;
        const double t = frame.stamp + run.rig.timeOffsetS;
        const auto base = run.trajectory.poseAt(t, options.maxTimeGapS);
        if (!base)
            continue;
        bool used = false;
        for (const DetectedCode& code : r.codes) {
            const QString key = keyOf(code);
            auto it = index.find(key);
            if (it == index.end()) {
                ScannedCode sc;
                sc.symbology = code.symbology;
                sc.text = code.text;
                sc.markerId = code.markerId;
                if (code.symbology == CodeSymbology::Aruco) {
                    sc.mounting = CodeMounting::Ceiling;
                    sc.widthM = options.markerWidthMm / 1000.0;
                } else {
                    sc.mounting = CodeMounting::Wall;
                    sc.doorplate = doorplateIdentity(code.text);
                    const double w = sc.doorplate && sc.doorplate->widthMm > 0 ? sc.doorplate->widthMm
                                                                               : options.fallbackCodeWidthMm;
                    sc.widthM = w / 1000.0;
                }
                it = index.emplace(key, scan.codes.size()).first;
                scan.codes.push_back(std::move(sc));
            }
            ScannedCode& sc = scan.codes[it->second];
            if (sc.widthM <= 0.0)
                continue;
            CodeSighting s;
            s.frame = i;
            s.time = t;
            s.corners = idealCorners(code, run.camera);
            s.sidePx = code.sidePixels();
            s.candidates = solveSquarePose(s.corners, run.camera, sc.widthM);
            s.mapFromCamera = *base * run.rig.cameraInBase;
            s.cornerVelocity = cornerVelocity(run, s, sc.widthM, t);
            sc.sightings.push_back(std::move(s));
            sc.imageCorners.push_back(code.corners);
            used = true;
        }
        if (used)
            ++scan.framesUsed;
    }
    for (const ScannedCode& sc : scan.codes) {
        if (sc.widthM <= 0.0)
            scan.warnings << QStringLiteral(
                                 "%1 carries no X-WAYMARK-WIDTH-MM and no --code-width-mm or template "
                                 "width was given: skipped")
                                 .arg(sc.label());
    }
    return scan;
}

} // namespace waymark
