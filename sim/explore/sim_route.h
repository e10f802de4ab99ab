#pragma once

#include "sim_scene.h"

#include "model/geometry.h"
#include "model/result.h"

#include <cstdint>
#include <random>
#include <vector>

namespace waymark::explore {

/// A differential-drive robot's motion as a chain of primitives: turn in place at a limited rate, drive
/// straight at constant speed, stand still. Times are seconds from the start of the run.
class Trajectory {
public:
    explicit Trajectory(const Pose2D& start = {}, double speed = 0.5, double turnRate = 0.8);

    void turnTo(double heading);
    /// Turns towards `p`, then drives there.
    void driveTo(const Point2D& p);
    void dwell(double seconds);

    double duration() const {
        return m_segments.empty() ? 0.0 : m_segments.back().t0 + m_segments.back().duration;
    }
    Pose2D end() const { return m_end; }
    /// The pose at time t (clamped to the run). Headings are continuous (not wrapped).
    Pose2D poseAt(double t) const;
    /// Metres driven (plus metres-equivalent of turning) by time t: what SLAM error grows with.
    double travelAt(double t) const;

private:
    struct Segment {
        double t0 = 0.0;
        double duration = 0.0;
        Pose2D from;
        Pose2D to;
        double travel0 = 0.0; ///< travel before this segment
        double travel = 0.0;  ///< travel along it
    };
    void add(const Pose2D& to, double duration, double travel);
    const Segment* segmentAt(double t) const;

    double m_speed;
    double m_turnRate;
    Pose2D m_end;
    std::vector<Segment> m_segments;
};

struct RouteOptions {
    double speed = 0.5;    ///< m/s
    double turnRate = 0.8; ///< rad/s
    double viewMinM = 0.7; ///< camera–plate distances at the plates
    double viewMaxM = 1.5;
    double maxViewAngleDeg = 40.0;
    double dwellS = 0.8; ///< standing at each viewpoint
    double robotRadiusM = 0.3;
    double cameraForwardM = 0.2; ///< the camera ahead of the base (the rig's x)
    std::uint64_t seed = 1;
};

/// The robot's guided tour of a scene: from a random start on free space, the nearest code not yet
/// visited next (by grid path length): in front of each doorplate it stops at several viewpoints
/// (angles within ±40°, distances spread over the range) and turns to face the plate; each ceiling
/// marker it drives to and under. Codes it cannot reach are left out with a warning.
struct Route {
    Trajectory trajectory;
    std::vector<int> visitedCodes; ///< indices into Scene::codes, in visiting order
    QStringList warnings;
};

Result<Route> planRoute(const Scene& scene, const RouteOptions& options);

/// The SLAM error the written trajectory carries with --drift: a random walk in x, y and yaw growing
/// with the distance travelled (σ ≈ 1 cm and 0.2° per 10 m), pulled back towards zero over 60 m and
/// bounded (±6 cm, ±0.6°), as a SLAM with loop closures keeps it.
class DriftModel {
public:
    explicit DriftModel(std::uint64_t seed);
    /// The error at travel `travelM` (metres, non-decreasing between calls).
    Pose2D errorAt(double travelM);

private:
    std::mt19937_64 m_rng;
    double m_travel = 0.0;
    Pose2D m_error;
};

} // namespace waymark::explore
