#pragma once

#include "run_writer.h"
#include "sim_camera.h"
#include "sim_renderer.h"
#include "sim_route.h"
#include "sim_scene.h"
#include "sim_sensor.h"

#include "model/project.h"
#include "model/result.h"

#include <QJsonObject>
#include <QString>

#include <array>
#include <functional>
#include <vector>

namespace waymark::explore {

struct ExploreOptions {
    int width = 640;
    int height = 480;
    double fps = 10.0;
    double speed = 0.5;
    SceneOptions scene;
    SensorOptions sensor;
    double jitterS = 0.0; ///< image stamps = capture time + uniform(-S, S)
    bool drift = false;   ///< the written trajectory carries a SLAM-like error
    bool png = false;
    int jpegQuality = 90;
    bool openCvCalibration = false; ///< camera.yaml as OpenCV FileStorage instead of ROS camera_info
    std::uint64_t seed = 1;
    int maxFrames = -1; ///< the first N frames only (the trajectory still covers them); -1 all
    int threads = 2;
    double startTime = 1765000000.0; ///< the run's first trajectory stamp (s, Unix time)
};

/// One code seen in one frame: the true projections of its outer corners (TL, TR, BR, BL as printed,
/// distorted pixel coordinates) and how it was seen.
struct Sighting {
    int code = -1; ///< index into Scene::codes
    std::array<Eigen::Vector2d, 4> corners;
    double distanceM = 0.0;    ///< camera centre to code centre
    double viewAngleDeg = 0.0; ///< between the code's normal and the direction to the camera
};

struct FramePlan {
    QString image;       ///< relative to the run's folder
    double tTrue = 0.0;  ///< relative to the run's start
    double tStamp = 0.0; ///< what images.txt says (relative)
    Pose2D base;         ///< the true base pose at tTrue
    std::vector<Sighting> sightings;
};

/// Everything a run is, before a pixel is rendered.
struct PlannedRun {
    SimCamera camera;
    CameraRig rig;
    Scene scene;
    Route route;
    std::vector<StampedPose> writtenTrajectory; ///< relative times; with drift the error added
    std::vector<FramePlan> frames;
    QStringList warnings;
};

/// The codes fully inside the image and in plain view (facing the camera, no wall between) from a
/// camera pose, with their true corner projections.
std::vector<Sighting> visibleCodes(const Scene& scene, const SimCamera& camera,
                                   const Eigen::Isometry3d& cameraInMap);

/// Builds the scene of one map, drives the route, samples the trajectory at 20 Hz and the frames at
/// the frame rate, and computes the ground truth. Errors (unknown map, bad options) before anything is
/// written.
Result<PlannedRun> planRun(const Project& project, const QString& projectPath, const QString& mapId,
                           const ExploreOptions& options);

/// Renders frame `index` of a run (8-bit grey): the scene from the true pose, the sensor's effects.
cv::Mat renderFrame(const PlannedRun& run, FrameRenderer& renderer, std::size_t index,
                    const ExploreOptions& options);

/// The ground truth as truth.json holds it.
QJsonObject truthJson(const PlannedRun& run, const ExploreOptions& options);

/// Writes the run's folder: camera.yaml, rig.yaml, trajectory.txt, images.txt, truth.json and images/.
/// `progress(done, total)` is called from the rendering threads. Returns the CPU seconds spent rendering
/// (the sensor's effects included, image encoding not), summed over the threads.
Result<double> writeRun(const PlannedRun& run, const QString& dir, const ExploreOptions& options,
                        const std::function<void(int, int)>& progress = {});

/// A still of one code (its pose T_map←code in `code`) from a camera pose T_map←camera on a plain
/// background, with the true corner projections: what the tests measure corner accuracy against.
struct CodeView {
    cv::Mat radiance; ///< before the sensor (CV_32F)
    cv::Mat image;    ///< after it (CV_8U)
    std::array<Eigen::Vector2d, 4> corners;
    bool complete = false; ///< every corner projects into the image
};
CodeView renderCodeView(FrameRenderer& renderer, const SimCode& code, const Eigen::Isometry3d& cameraInMap,
                        const SensorOptions& sensor, std::uint64_t seed, float background = 0.3f);
/// The same with a renderer made for the call (undistorting the camera's pixels takes ~50 ms at VGA).
CodeView renderCodeView(const SimCamera& camera, const SimCode& code, const Eigen::Isometry3d& cameraInMap,
                        const SensorOptions& sensor, std::uint64_t seed, float background = 0.3f);

} // namespace waymark::explore
