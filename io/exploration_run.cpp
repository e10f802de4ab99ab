#include "exploration_run.h"

#include "bounded_file.h"
#include "text_fields.h"
#include "tum_trajectory.h"

#include <QDir>
#include <QFileInfo>

#include <charconv>
#include <cmath>

namespace waymark {

namespace {

constexpr qint64 kMaxImageListBytes = qint64(256) << 20;
constexpr double kMaxGapS = 0.2;

} // namespace

Result<std::vector<RunFrame>> readImageList(const QString& path, const QString& folder) {
    auto text = readBoundedFile(path, kMaxImageListBytes, QStringLiteral("an image list"));
    if (!text)
        return text.error();
    const QDir dir(folder);
    std::vector<RunFrame> frames;
    for (const TextLine& line : splitTextLines(text.value())) {
        if (line.isBlankOrComment())
            continue;
        const QString where = QStringLiteral("line %1").arg(line.number);
        const auto fields = splitFields(line.text);
        if (fields.size() != 2)
            return Error{path,
                         where,
                         QStringLiteral("expected 'timestamp filename' (found %1 fields)").arg(fields.size()),
                         {}};
        double stamp = 0.0;
        const auto [ptr, ec] = std::from_chars(fields[0].data(), fields[0].data() + fields[0].size(), stamp);
        if (ec != std::errc() || ptr != fields[0].data() + fields[0].size() || !std::isfinite(stamp))
            return Error{path,
                         where,
                         QStringLiteral("“%1” is not a time stamp in seconds")
                             .arg(QString::fromUtf8(fields[0].data(), qsizetype(fields[0].size()))),
                         {}};
        const QString name = QString::fromUtf8(fields[1].data(), qsizetype(fields[1].size()));
        const QString file = QDir::cleanPath(dir.absoluteFilePath(name));
        if (!QFileInfo(file).isFile())
            return Error{path, where, QStringLiteral("the image %1 does not exist").arg(name), {}};
        frames.push_back(RunFrame{stamp, file, line.number});
    }
    if (frames.empty())
        return Error{path, {}, QStringLiteral("lists no images"), {}};
    return frames;
}

Result<ExplorationRun> readExplorationRun(const QString& folder) {
    const QDir dir(folder);
    if (!dir.exists())
        return Error::io(folder,
                         QStringLiteral("is not a folder; an exploration run is a folder with camera.yaml, "
                                        "rig.yaml, trajectory.txt and images.txt"));
    ExplorationRun run;
    run.folder = dir.absolutePath();
    for (const char* name : {"camera.yaml", "rig.yaml", "trajectory.txt", "images.txt"})
        if (!QFileInfo(dir.filePath(QLatin1String(name))).exists())
            return Error::io(dir.filePath(QLatin1String(name)),
                             QStringLiteral("is missing: an exploration run needs camera.yaml, rig.yaml, "
                                            "trajectory.txt and images.txt"));
    auto camera = readCameraCalibration(dir.filePath(QStringLiteral("camera.yaml")));
    if (!camera)
        return camera.error();
    run.camera = camera.value();
    auto rig = readCameraRig(dir.filePath(QStringLiteral("rig.yaml")));
    if (!rig)
        return rig.error();
    run.rig = rig.value();
    auto trajectory = readTumTrajectory(dir.filePath(QStringLiteral("trajectory.txt")));
    if (!trajectory)
        return trajectory.error();
    run.trajectory = std::move(trajectory).value();
    const QString listPath = dir.filePath(QStringLiteral("images.txt"));
    auto frames = readImageList(listPath, run.folder);
    if (!frames)
        return frames.error();
    run.frames = std::move(frames).value();

    int outside = 0;
    int firstOutsideLine = 0;
    for (const RunFrame& f : run.frames)
        if (!run.trajectory.poseAt(f.stamp + run.rig.timeOffsetS, kMaxGapS)) {
            if (!outside)
                firstOutsideLine = f.line;
            ++outside;
        }
    if (outside == int(run.frames.size()))
        return Error{
            listPath,
            {},
            QStringLiteral("no image time lies on the path: images %1 to %2 s (with the rig's time offset "
                           "%3 s), trajectory.txt %4 to %5 s; check the clocks and time_offset_s")
                .arg(run.frames.front().stamp + run.rig.timeOffsetS, 0, 'f', 3)
                .arg(run.frames.back().stamp + run.rig.timeOffsetS, 0, 'f', 3)
                .arg(run.rig.timeOffsetS)
                .arg(run.trajectory.startTime(), 0, 'f', 3)
                .arg(run.trajectory.endTime(), 0, 'f', 3),
            {}};
    if (outside)
        run.warnings << QStringLiteral(
                            "%1: %2 of %3 images (the first on line %4) are outside the path or more "
                            "than %5 s from a path sample; they are not used")
                            .arg(listPath)
                            .arg(outside)
                            .arg(run.frames.size())
                            .arg(firstOutsideLine)
                            .arg(kMaxGapS);
    return run;
}

} // namespace waymark
