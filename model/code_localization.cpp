#include "code_localization.h"

#include <cmath>

namespace waymark {

namespace {

constexpr double kMaxTiltRad = 10.0 * std::numbers::pi / 180.0;
constexpr double kMaxHeightM = 0.25;

} // namespace

std::optional<CodeFix> localizeFromCode(const std::vector<SquarePoseCandidate>& candidates,
                                        const Eigen::Isometry3d& codeInMap,
                                        const Eigen::Isometry3d& cameraInBase, bool codeHeightKnown) {
    struct Option {
        CodeFix fix;
        double score;
    };
    std::vector<Option> plausible;
    for (const SquarePoseCandidate& c : candidates) {
        const Eigen::Isometry3d base = codeInMap * c.cameraFromCode.inverse() * cameraInBase.inverse();
        CodeFix fix;
        const Eigen::Vector3d up = base.linear().col(2);
        fix.tiltRad = std::acos(std::clamp(up.z(), -1.0, 1.0));
        fix.heightM = base.translation().z();
        fix.reprojectionPx = c.reprojectionPx;
        // The heading of the base's x axis projected onto the floor.
        const Eigen::Vector3d forward = base.linear().col(0);
        fix.pose =
            Pose2D{base.translation().x(), base.translation().y(), std::atan2(forward.y(), forward.x())};
        const bool onFloor = !codeHeightKnown || std::abs(fix.heightM) <= kMaxHeightM;
        if (fix.tiltRad <= kMaxTiltRad && onFloor)
            plausible.push_back({fix, fix.tiltRad / kMaxTiltRad +
                                          (codeHeightKnown ? std::abs(fix.heightM) / kMaxHeightM : 0.0)});
    }
    if (plausible.empty())
        return std::nullopt;
    std::sort(plausible.begin(), plausible.end(),
              [](const Option& a, const Option& b) { return a.score < b.score; });
    CodeFix best = plausible.front().fix;
    if (plausible.size() > 1) {
        const CodeFix& other = plausible[1].fix;
        // Two upright solutions: ambiguous unless they agree (a near head-on view).
        best.ambiguous = std::hypot(best.pose.x - other.pose.x, best.pose.y - other.pose.y) > 0.05 ||
                         std::abs(normalizeAngle(best.pose.theta - other.pose.theta)) > 0.05;
    }
    return best;
}

} // namespace waymark
