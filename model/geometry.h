#pragma once

#include <QMetaType>

#include <cmath>
#include <numbers>

namespace waymark {

/// A planar pose: position in metres, heading in radians (counter-clockwise from +x).
struct Pose2D {
    double x = 0.0;
    double y = 0.0;
    double theta = 0.0;

    friend bool operator==(const Pose2D&, const Pose2D&) = default;
};

struct Point2D {
    double x = 0.0;
    double y = 0.0;

    friend bool operator==(const Point2D&, const Point2D&) = default;
};

/// Wraps an angle into (-pi, pi].
double normalizeAngle(double radians);

/// a ∘ b: the pose b, given in the frame of a, expressed in a's parent frame.
Pose2D compose(const Pose2D& a, const Pose2D& b);
Pose2D inverse(const Pose2D& p);
/// The point p (in the frame of pose) expressed in pose's parent frame.
Point2D transformPoint(const Pose2D& pose, const Point2D& p);

inline double distance(const Point2D& a, const Point2D& b) {
    return std::hypot(a.x - b.x, a.y - b.y);
}

} // namespace waymark

Q_DECLARE_METATYPE(waymark::Pose2D)
