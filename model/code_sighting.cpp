#include "code_sighting.h"

#include <algorithm>
#include <cmath>

namespace waymark {

Eigen::Matrix3d mountedCodeRotation(CodeMounting mounting, double yaw) {
    const Eigen::Vector3d heading(std::cos(yaw), std::sin(yaw), 0.0);
    Eigen::Matrix3d r;
    if (mounting == CodeMounting::Wall) {
        const Eigen::Vector3d z = heading, y = Eigen::Vector3d::UnitZ();
        r << y.cross(z), y, z;
    } else {
        const Eigen::Vector3d z = -Eigen::Vector3d::UnitZ(), y = heading;
        r << y.cross(z), y, z;
    }
    return r;
}

double mountedYaw(CodeMounting mounting, const Eigen::Matrix3d& codeInMap) {
    const Eigen::Vector3d axis = mounting == CodeMounting::Wall ? codeInMap.col(2) : codeInMap.col(1);
    return std::atan2(axis.y(), axis.x());
}

double mountingError(CodeMounting mounting, const Eigen::Matrix3d& codeInMap) {
    const Eigen::Matrix3d ideal = mountedCodeRotation(mounting, mountedYaw(mounting, codeInMap));
    const Eigen::AngleAxisd difference(ideal.transpose() * codeInMap);
    return std::abs(difference.angle());
}

std::array<Eigen::Vector3d, 4> codeCornerPoints(double width) {
    const double h = width / 2.0;
    return {Eigen::Vector3d(-h, h, 0), Eigen::Vector3d(h, h, 0), Eigen::Vector3d(h, -h, 0),
            Eigen::Vector3d(-h, -h, 0)};
}

} // namespace waymark
