#include "trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace waymark {

Trajectory::Trajectory(std::vector<StampedPose> samples)
    : m_samples(std::move(samples)) {}

double Trajectory::distanceToNearestSample(double t) const {
    if (m_samples.empty())
        return std::numeric_limits<double>::infinity();
    const auto after = std::lower_bound(m_samples.begin(), m_samples.end(), t,
                                        [](const StampedPose& s, double time) { return s.t < time; });
    double best = std::numeric_limits<double>::infinity();
    if (after != m_samples.end())
        best = after->t - t;
    if (after != m_samples.begin())
        best = std::min(best, t - std::prev(after)->t);
    return best;
}

std::optional<Eigen::Isometry3d> Trajectory::poseAt(double t, double maxGap) const {
    if (m_samples.empty() || !std::isfinite(t) || t < m_samples.front().t || t > m_samples.back().t)
        return std::nullopt;
    if (distanceToNearestSample(t) > maxGap)
        return std::nullopt;
    auto after = std::lower_bound(m_samples.begin(), m_samples.end(), t,
                                  [](const StampedPose& s, double time) { return s.t < time; });
    if (after == m_samples.begin() || after->t == t)
        return makeIsometry(after->position, after->orientation);
    const StampedPose& a = *std::prev(after);
    const StampedPose& b = *after;
    const double u = (t - a.t) / (b.t - a.t);
    return makeIsometry(a.position + u * (b.position - a.position), a.orientation.slerp(u, b.orientation));
}

Eigen::Isometry3d makeIsometry(const Eigen::Vector3d& translation, const Eigen::Quaterniond& rotation) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = rotation.normalized().toRotationMatrix();
    pose.translation() = translation;
    return pose;
}

double yawOf(const Eigen::Matrix3d& rotation) {
    return std::atan2(rotation(1, 0), rotation(0, 0));
}

} // namespace waymark
