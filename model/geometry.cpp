#include "geometry.h"

namespace waymark {

double normalizeAngle(double radians) {
    if (!std::isfinite(radians))
        return radians;
    double a = std::remainder(radians, 2.0 * std::numbers::pi);
    if (a <= -std::numbers::pi)
        a += 2.0 * std::numbers::pi;
    return a;
}

Pose2D compose(const Pose2D& a, const Pose2D& b) {
    const double c = std::cos(a.theta), s = std::sin(a.theta);
    return {a.x + c * b.x - s * b.y, a.y + s * b.x + c * b.y, normalizeAngle(a.theta + b.theta)};
}

Pose2D inverse(const Pose2D& p) {
    const double c = std::cos(p.theta), s = std::sin(p.theta);
    return {-c * p.x - s * p.y, s * p.x - c * p.y, normalizeAngle(-p.theta)};
}

Point2D transformPoint(const Pose2D& pose, const Point2D& p) {
    const double c = std::cos(pose.theta), s = std::sin(pose.theta);
    return {pose.x + c * p.x - s * p.y, pose.y + s * p.x + c * p.y};
}

} // namespace waymark
