#pragma once

#include <Eigen/Geometry>

#include <optional>
#include <vector>

namespace waymark {

/// One sample of a path: where a frame (the robot's base) was at time t, in a parent frame (a local map).
struct StampedPose {
    double t = 0.0; ///< seconds
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

/// A time-ordered path, as SLAM writes it (TUM format), with the pose at any time in between.
class Trajectory {
public:
    Trajectory() = default;
    /// The samples must be in increasing time order (io/tum_trajectory checks it).
    explicit Trajectory(std::vector<StampedPose> samples);

    const std::vector<StampedPose>& samples() const { return m_samples; }
    bool empty() const { return m_samples.empty(); }
    double startTime() const { return m_samples.empty() ? 0.0 : m_samples.front().t; }
    double endTime() const { return m_samples.empty() ? 0.0 : m_samples.back().t; }

    /// The pose at time t: position interpolated linearly and orientation by SLERP between the two
    /// samples around t. nullopt when t is outside the path or its nearest sample is more than `maxGap`
    /// seconds away (the path says nothing reliable about that instant).
    std::optional<Eigen::Isometry3d> poseAt(double t, double maxGap = 0.2) const;

    /// The time from t to the nearest sample (infinity when the path is empty).
    double distanceToNearestSample(double t) const;

private:
    std::vector<StampedPose> m_samples;
};

/// A rigid transform from a translation and a quaternion (normalised here).
Eigen::Isometry3d makeIsometry(const Eigen::Vector3d& translation, const Eigen::Quaterniond& rotation);

/// The heading (yaw about +z) of a rotation's x axis.
double yawOf(const Eigen::Matrix3d& rotation);

} // namespace waymark
