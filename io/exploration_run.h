#pragma once

#include "camera_calibration.h"

#include "model/camera_model.h"
#include "model/result.h"
#include "model/trajectory.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace waymark {

/// One camera frame of a run: its stamp (on the camera's clock, before the rig's time offset) and file.
struct RunFrame {
    double stamp = 0.0;
    QString path; ///< absolute
    int line = 0; ///< its line in images.txt
};

/// An exploration run: a robot guided once through a local map, recording camera frames and its
/// SLAM-corrected path. On disk a folder with camera.yaml, rig.yaml, trajectory.txt and images.txt.
struct ExplorationRun {
    QString folder;
    CameraModel camera;
    CameraRig rig;
    Trajectory trajectory;
    std::vector<RunFrame> frames;
    QStringList warnings; ///< what was read but will not all be used (frames outside the path, ...)
};

/// Reads `images.txt`: `timestamp filename` a line (TUM rgb.txt style), `#` comments; file names are
/// relative to `folder` unless absolute. Every file must exist; stamps need not be ordered.
Result<std::vector<RunFrame>> readImageList(const QString& path, const QString& folder);

/// Reads the whole run folder. Fails (naming file and line) when a file is missing or malformed, or when
/// the path covers none of the images' times; frames the path does not cover are kept and counted in
/// the warnings (the pipeline skips them).
Result<ExplorationRun> readExplorationRun(const QString& folder);

} // namespace waymark
