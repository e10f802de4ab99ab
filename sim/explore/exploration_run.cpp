#include "exploration_run.h"

#include <opencv2/imgcodecs.hpp>

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>

#include <atomic>
#include <cmath>
#include <ctime>
#include <mutex>
#include <numbers>
#include <random>
#include <thread>

namespace waymark::explore {

namespace {

constexpr double kTrajectoryRateHz = 20.0;

/// CPU time of the calling thread: what a frame costs, whatever else the machine is doing.
long long threadCpuNs() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return ts.tv_sec * 1000000000LL + ts.tv_nsec;
}

QJsonArray array(std::initializer_list<double> values) {
    QJsonArray a;
    for (double v : values)
        a.append(v);
    return a;
}

/// How far the image centre moves during the exposure around time t (pixels).
cv::Vec2d motionDuringExposure(const PlannedRun& run, double t, double exposure) {
    const Pose2D now = run.route.trajectory.poseAt(t);
    const Eigen::Isometry3d camera = cameraInMap(run.rig, now.x, now.y, now.theta);
    const Eigen::Vector3d point = camera * Eigen::Vector3d(0, 0, 3.0);
    std::optional<Eigen::Vector2d> ends[2];
    for (int k = 0; k < 2; ++k) {
        const Pose2D p = run.route.trajectory.poseAt(t + (k == 0 ? -0.5 : 0.5) * exposure);
        ends[k] = run.camera.project(cameraInMap(run.rig, p.x, p.y, p.theta).inverse() * point);
    }
    if (!ends[0] || !ends[1])
        return {0, 0};
    const Eigen::Vector2d d = *ends[1] - *ends[0];
    return {d.x(), d.y()};
}

} // namespace

std::vector<Sighting> visibleCodes(const Scene& scene, const SimCamera& camera,
                                   const Eigen::Isometry3d& cameraInMap) {
    std::vector<Sighting> result;
    const Eigen::Isometry3d mapToCamera = cameraInMap.inverse();
    const Eigen::Vector3d c = cameraInMap.translation();
    for (int i = 0; i < int(scene.codes.size()); ++i) {
        const SimCode& code = scene.codes[std::size_t(i)];
        const Eigen::Vector3d toCamera = c - code.pose.translation();
        if (toCamera.dot(code.normal()) <= 1e-6)
            continue;
        Sighting s;
        s.code = i;
        bool ok = true;
        const auto corners = code.corners();
        for (int k = 0; k < 4 && ok; ++k) {
            const auto p = camera.project(mapToCamera * corners[std::size_t(k)]);
            ok = p && camera.insideImage(*p);
            if (ok)
                s.corners[std::size_t(k)] = *p;
        }
        if (!ok)
            continue;
        // No wall between: the walls are full height, so the floor plan decides (the end pulled 5 mm
        // towards the camera, off the wall the code is on).
        const Point2D from{c.x(), c.y()};
        auto inView = [&](const Eigen::Vector3d& p) {
            const Eigen::Vector2d d = Eigen::Vector2d(c.x() - p.x(), c.y() - p.y());
            const double n = d.norm();
            const Eigen::Vector2d end =
                Eigen::Vector2d(p.x(), p.y()) + (n > 1e-9 ? d / n * 0.005 : Eigen::Vector2d(0, 0));
            return scene.walls->lineOfSight(from, {end.x(), end.y()});
        };
        ok = inView(code.pose.translation());
        for (int k = 0; k < 4 && ok; ++k)
            ok = inView(corners[std::size_t(k)]);
        if (!ok)
            continue;
        s.distanceM = toCamera.norm();
        s.viewAngleDeg = std::acos(std::clamp(toCamera.normalized().dot(code.normal()), -1.0, 1.0)) * 180.0 /
                         std::numbers::pi;
        result.push_back(s);
    }
    return result;
}

Result<PlannedRun> planRun(const Project& project, const QString& projectPath, const QString& mapId,
                           const ExploreOptions& options) {
    const auto camera = SimCamera::forResolution(options.width, options.height);
    if (!camera)
        return Error{{},
                     QStringLiteral("--resolution"),
                     QStringLiteral("%1x%2 is not a simulated camera (640x480 or 1280x800)")
                         .arg(options.width)
                         .arg(options.height),
                     {}};
    if (!(options.fps > 0 && options.fps <= 100))
        return Error{{},
                     QStringLiteral("--fps"),
                     QStringLiteral("the frame rate must be above 0 and at most 100"),
                     {}};
    if (!(options.speed > 0.01 && options.speed <= 2))
        return Error{{}, QStringLiteral("--speed"), QStringLiteral("the speed must be 0.01 to 2 m/s"), {}};
    if (!(options.jitterS >= 0 && options.jitterS <= 1))
        return Error{{}, QStringLiteral("--jitter"), QStringLiteral("the jitter must be 0 to 1 s"), {}};
    if (options.jpegQuality < 1 || options.jpegQuality > 100)
        return Error{
            {}, QStringLiteral("--jpeg-quality"), QStringLiteral("the JPEG quality must be 1 to 100"), {}};

    PlannedRun run;
    run.camera = *camera;
    run.rig = CameraRig::forwardLooking(15.0);
    auto scene = buildScene(project, projectPath, mapId, options.scene);
    if (!scene)
        return scene.error();
    run.scene = std::move(scene).value();
    run.warnings = run.scene.warnings;

    RouteOptions route;
    route.speed = options.speed;
    route.seed = options.seed;
    route.cameraForwardM = run.rig.cameraInBase.translation().x();
    if (options.width >= 1280) {
        route.viewMinM = 0.9;
        route.viewMaxM = 2.0;
    }
    auto planned = planRoute(run.scene, route);
    if (!planned)
        return planned.error();
    run.route = std::move(planned).value();
    run.warnings += run.route.warnings;
    const Trajectory& trajectory = run.route.trajectory;
    const double duration = trajectory.duration();

    // The frames, then the trajectory samples (which must cover every frame's stamp).
    std::mt19937_64 rng(options.seed ^ 0xa0761d6478bd642fULL);
    std::uniform_real_distribution<double> jitter(-options.jitterS, options.jitterS);
    const double margin = options.jitterS + 0.1;
    const QString extension = options.png ? QStringLiteral("png") : QStringLiteral("jpg");
    for (int k = 0;; ++k) {
        const double t = margin + k / options.fps;
        if (t > duration - margin || (options.maxFrames >= 0 && k >= options.maxFrames))
            break;
        FramePlan f;
        f.image = QStringLiteral("images/%1.%2").arg(k, 6, 10, QLatin1Char('0')).arg(extension);
        f.tTrue = t;
        f.tStamp = options.jitterS > 0 ? t + jitter(rng) : t;
        f.base = trajectory.poseAt(t);
        f.sightings =
            visibleCodes(run.scene, run.camera, cameraInMap(run.rig, f.base.x, f.base.y, f.base.theta));
        run.frames.push_back(std::move(f));
    }
    DriftModel drift(options.seed);
    const int samples = int(std::ceil(duration * kTrajectoryRateHz));
    for (int i = 0; i <= samples; ++i) {
        const double t = std::min(duration, i / kTrajectoryRateHz);
        Pose2D p = trajectory.poseAt(t);
        if (options.drift) {
            const Pose2D e = drift.errorAt(trajectory.travelAt(t));
            p = {p.x + e.x, p.y + e.y, p.theta + e.theta};
        }
        run.writtenTrajectory.push_back({t, p});
    }
    return run;
}

cv::Mat renderFrame(const PlannedRun& run, FrameRenderer& renderer, std::size_t index,
                    const ExploreOptions& options) {
    const FramePlan& f = run.frames[index];
    cv::Mat radiance;
    renderer.render(run.scene, f.base, radiance);
    const cv::Vec2d motion = options.sensor.motionBlur
                                 ? motionDuringExposure(run, f.tTrue, options.sensor.exposureS)
                                 : cv::Vec2d(0, 0);
    return applySensor(radiance, options.sensor, FrameLight::at(f.tTrue, options.seed), motion,
                       options.seed * 1000003ULL + index);
}

QJsonObject truthJson(const PlannedRun& run, const ExploreOptions& options) {
    const SimCamera& c = run.camera;
    const Eigen::Vector3d t = run.rig.cameraInBase.translation();
    const Eigen::Quaterniond q(run.rig.cameraInBase.linear());
    QJsonObject camera{{QStringLiteral("width"), c.width},
                       {QStringLiteral("height"), c.height},
                       {QStringLiteral("fx"), c.fx},
                       {QStringLiteral("fy"), c.fy},
                       {QStringLiteral("cx"), c.cx},
                       {QStringLiteral("cy"), c.cy},
                       {QStringLiteral("distortion_model"), QStringLiteral("plumb_bob")},
                       {QStringLiteral("distortion"), array({c.k1, c.k2, c.p1, c.p2, c.k3})},
                       {QStringLiteral("camera_in_base"),
                        QJsonObject{{QStringLiteral("translation"), array({t.x(), t.y(), t.z()})},
                                    {QStringLiteral("quaternion"), array({q.x(), q.y(), q.z(), q.w()})}}},
                       {QStringLiteral("time_offset_s"), run.rig.timeOffsetS}};
    QJsonArray codes;
    for (const SimCode& code : run.scene.codes) {
        const Eigen::Vector3d p = code.pose.translation();
        QJsonObject o{{QStringLiteral("kind"), code.kind == CodeKind::Doorplate ? QStringLiteral("doorplate")
                                                                                : QStringLiteral("marker")},
                      {QStringLiteral("x"), p.x()},
                      {QStringLiteral("y"), p.y()},
                      {QStringLiteral("z"), p.z()},
                      {QStringLiteral("theta"), code.theta},
                      {QStringLiteral("width_mm"), code.widthM * 1000.0}};
        if (code.kind == CodeKind::Doorplate) {
            o.insert(QStringLiteral("text"), code.text);
            o.insert(QStringLiteral("poi"), code.poiId);
            o.insert(QStringLiteral("name"), code.poiName);
            o.insert(QStringLiteral("poi_pose"), array({code.poiPose.x, code.poiPose.y, code.poiPose.theta}));
        } else {
            o.insert(QStringLiteral("tag"), code.tagId);
            o.insert(QStringLiteral("dictionary"), code.dictionary);
        }
        codes.append(o);
    }
    QJsonArray frames;
    for (const FramePlan& f : run.frames) {
        QJsonArray seen;
        for (const Sighting& s : f.sightings) {
            const SimCode& code = run.scene.codes[std::size_t(s.code)];
            QJsonArray corners;
            for (const Eigen::Vector2d& p : s.corners)
                corners.append(array({p.x(), p.y()}));
            QJsonObject o{{QStringLiteral("corners"), corners},
                          {QStringLiteral("distance_m"), s.distanceM},
                          {QStringLiteral("view_angle_deg"), s.viewAngleDeg}};
            if (code.kind == CodeKind::Doorplate)
                o.insert(QStringLiteral("text"), code.text);
            else
                o.insert(QStringLiteral("tag"), code.tagId);
            seen.append(o);
        }
        frames.append(QJsonObject{
            {QStringLiteral("image"), f.image},
            {QStringLiteral("t_true"), options.startTime + f.tTrue},
            {QStringLiteral("t_stamp"), options.startTime + f.tStamp},
            {QStringLiteral("base_pose"), array({f.base.x, f.base.y, normalizeAngle(f.base.theta)})},
            {QStringLiteral("codes"), seen}});
    }
    return QJsonObject{
        {QStringLiteral("map"), run.scene.mapId}, {QStringLiteral("camera"), camera},
        {QStringLiteral("drift"), options.drift}, {QStringLiteral("jitter_s"), options.jitterS},
        {QStringLiteral("codes"), codes},         {QStringLiteral("frames"), frames}};
}

Result<double> writeRun(const PlannedRun& run, const QString& dir, const ExploreOptions& options,
                        const std::function<void(int, int)>& progress) {
    if (!QDir().mkpath(dir + QStringLiteral("/images")))
        return Error::io(dir, QStringLiteral("cannot create the folder"));

    // Frames on all threads: each with its own renderer (the per-camera tables copied once).
    const FrameRenderer prototype(run.camera, run.rig);
    std::atomic<std::size_t> next{0};
    std::atomic<int> done{0};
    std::atomic<long long> renderNs{0};
    std::mutex errorLock;
    Status failure;
    auto worker = [&] {
        FrameRenderer renderer = prototype;
        std::vector<int> params = options.png
                                      ? std::vector<int>{cv::IMWRITE_PNG_COMPRESSION, 3}
                                      : std::vector<int>{cv::IMWRITE_JPEG_QUALITY, options.jpegQuality};
        for (std::size_t i = next++; i < run.frames.size(); i = next++) {
            const long long start = threadCpuNs();
            const cv::Mat image = renderFrame(run, renderer, i, options);
            renderNs += threadCpuNs() - start;
            std::vector<uchar> bytes;
            const QString path = dir + QLatin1Char('/') + run.frames[i].image;
            QFile file(path);
            if (!cv::imencode(options.png ? ".png" : ".jpg", image, bytes, params) ||
                !file.open(QIODevice::WriteOnly) ||
                file.write(reinterpret_cast<const char*>(bytes.data()), qint64(bytes.size())) !=
                    qint64(bytes.size())) {
                const std::lock_guard lock(errorLock);
                if (!failure)
                    failure = Error::io(path, QStringLiteral("cannot write the image"));
                next = run.frames.size();
                return;
            }
            const int n = ++done;
            if (progress)
                progress(n, int(run.frames.size()));
        }
    };
    std::vector<std::thread> threads;
    for (int k = 1; k < std::max(1, options.threads); ++k)
        threads.emplace_back(worker);
    worker();
    for (std::thread& t : threads)
        t.join();
    if (failure)
        return *failure;

    std::vector<StampedPose> trajectory = run.writtenTrajectory;
    for (StampedPose& p : trajectory)
        p.t += options.startTime;
    std::vector<StampedImage> images;
    for (const FramePlan& f : run.frames)
        images.push_back({options.startTime + f.tStamp, f.image});
    const QByteArray camera = options.openCvCalibration
                                  ? openCvCalibrationYaml(run.camera)
                                  : cameraInfoYaml(run.camera, QStringLiteral("waymark_sim"));
    const std::pair<const char*, QByteArray> files[] = {
        {"camera.yaml", camera},
        {"rig.yaml", rigYaml(run.rig)},
        {"trajectory.txt", tumTrajectory(trajectory)},
        {"images.txt", imageList(images)},
        {"truth.json", QJsonDocument(truthJson(run, options)).toJson(QJsonDocument::Indented)},
    };
    for (const auto& [name, content] : files)
        if (auto e = writeFileAtomically(dir + QLatin1Char('/') + QLatin1String(name), content))
            return *e;
    return renderNs.load() / 1e9;
}

CodeView renderCodeView(FrameRenderer& renderer, const SimCode& code, const Eigen::Isometry3d& cameraInMap,
                        const SensorOptions& sensor, std::uint64_t seed, float background) {
    const SimCamera& camera = renderer.camera();
    CodeView view;
    renderer.renderCodes({&code}, cameraInMap, view.radiance, true, background);
    view.image = applySensor(view.radiance, sensor, FrameLight{}, {0, 0}, seed);
    const auto corners = code.corners();
    view.complete = true;
    for (int k = 0; k < 4; ++k) {
        const auto p = camera.project(cameraInMap.inverse() * corners[std::size_t(k)]);
        view.complete = view.complete && p && camera.insideImage(*p);
        view.corners[std::size_t(k)] = p.value_or(Eigen::Vector2d(-1, -1));
    }
    return view;
}

CodeView renderCodeView(const SimCamera& camera, const SimCode& code, const Eigen::Isometry3d& cameraInMap,
                        const SensorOptions& sensor, std::uint64_t seed, float background) {
    FrameRenderer renderer(camera, CameraRig::forwardLooking());
    return renderCodeView(renderer, code, cameraInMap, sensor, seed, background);
}

} // namespace waymark::explore
