#include "sim_camera.h"

#include <cmath>
#include <numbers>

namespace waymark::explore {

std::optional<SimCamera> SimCamera::forResolution(int width, int height) {
    SimCamera c;
    c.width = width;
    c.height = height;
    if (width == 640 && height == 480) {
        c.fx = c.fy = 525.0;
    } else if (width == 1280 && height == 800) {
        c.fx = c.fy = 900.0;
    } else {
        return std::nullopt;
    }
    c.cx = (width - 1) / 2.0;
    c.cy = (height - 1) / 2.0;
    // A mild barrel distortion with a little decentring, as a calibrated board camera shows.
    c.k1 = -0.12;
    c.k2 = 0.03;
    c.p1 = 0.0006;
    c.p2 = -0.0004;
    c.k3 = 0.0;
    return c;
}

Eigen::Vector2d SimCamera::distort(const Eigen::Vector2d& n) const {
    const double x = n.x(), y = n.y();
    const double r2 = x * x + y * y;
    const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
    const double xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
    const double yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
    return {fx * xd + cx, fy * yd + cy};
}

Eigen::Vector2d SimCamera::undistort(const Eigen::Vector2d& pixel) const {
    const Eigen::Vector2d target((pixel.x() - cx) / fx, (pixel.y() - cy) / fy);
    Eigen::Vector2d n = target;
    for (int i = 0; i < 30; ++i) {
        const double x = n.x(), y = n.y();
        const double r2 = x * x + y * y;
        const double radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
        const double dRadial = k1 + r2 * (2.0 * k2 + 3.0 * k3 * r2); // d radial / d r2
        const Eigen::Vector2d d(x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x),
                                y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y);
        Eigen::Matrix2d j;
        j(0, 0) = radial + 2.0 * x * x * dRadial + 2.0 * p1 * y + 6.0 * p2 * x;
        j(0, 1) = 2.0 * x * y * dRadial + 2.0 * p1 * x + 2.0 * p2 * y;
        j(1, 0) = 2.0 * x * y * dRadial + 2.0 * p1 * x + 2.0 * p2 * y;
        j(1, 1) = radial + 2.0 * y * y * dRadial + 6.0 * p1 * y + 2.0 * p2 * x;
        const Eigen::Vector2d step = j.inverse() * (d - target);
        n -= step;
        if (step.squaredNorm() < 1e-26)
            break;
    }
    return n;
}

double SimCamera::maxNormalizedX() const {
    return 1.25 * std::max(std::abs(undistort({-0.5, cy}).x()), std::abs(undistort({width - 0.5, cy}).x()));
}

double SimCamera::maxNormalizedY() const {
    return 1.25 * std::max(std::abs(undistort({cx, -0.5}).y()), std::abs(undistort({cx, height - 0.5}).y()));
}

std::optional<Eigen::Vector2d> SimCamera::project(const Eigen::Vector3d& p) const {
    if (p.z() <= 1e-6)
        return std::nullopt;
    const Eigen::Vector2d n(p.x() / p.z(), p.y() / p.z());
    // Beyond the image (with a margin) the distortion polynomial folds back: such points are not seen.
    if (std::abs(n.x()) > maxNormalizedX() || std::abs(n.y()) > maxNormalizedY())
        return std::nullopt;
    return distort(n);
}

CameraRig CameraRig::forwardLooking(double pitchUpDeg) {
    const double a = pitchUpDeg * std::numbers::pi / 180.0;
    Eigen::Matrix3d r;
    // Columns: the optical axes in the base frame. x right = -y_base; z forward tilted up; y = z × x.
    const Eigen::Vector3d xAxis(0, -1, 0);
    const Eigen::Vector3d zAxis(std::cos(a), 0, std::sin(a));
    r.col(0) = xAxis;
    r.col(2) = zAxis;
    r.col(1) = zAxis.cross(xAxis);
    CameraRig rig;
    rig.cameraInBase = Eigen::Isometry3d::Identity();
    rig.cameraInBase.linear() = r;
    rig.cameraInBase.translation() = Eigen::Vector3d(0.2, 0.0, 1.0);
    return rig;
}

Eigen::Isometry3d cameraInMap(const CameraRig& rig, double x, double y, double yaw) {
    Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
    base.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    base.translation() = Eigen::Vector3d(x, y, 0.0);
    return base * rig.cameraInBase;
}

} // namespace waymark::explore
