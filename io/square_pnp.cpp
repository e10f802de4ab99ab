#include "square_pnp.h"

#include <opencv2/calib3d.hpp>
#include <opencv2/core/eigen.hpp>

#include <algorithm>

namespace waymark {

std::vector<SquarePoseCandidate> solveSquarePose(const CornerQuad& idealCorners, const CameraModel& camera,
                                                 double widthM) {
    // SOLVEPNP_IPPE_SQUARE's documented corner order is the CornerQuad order: (-w/2, w/2), (w/2, w/2),
    // (w/2, -w/2), (-w/2, -w/2).
    std::vector<cv::Point3d> object;
    for (const Eigen::Vector3d& p : codeCornerPoints(widthM))
        object.emplace_back(p.x(), p.y(), p.z());
    std::vector<cv::Point2d> image;
    for (const Eigen::Vector2d& p : idealCorners)
        image.emplace_back(p.x(), p.y());
    const cv::Matx33d k(camera.fx, 0, camera.cx, 0, camera.fy, camera.cy, 0, 0, 1);
    std::vector<cv::Mat> rvecs, tvecs;
    cv::Mat errors;
    std::vector<SquarePoseCandidate> result;
    try {
        cv::solvePnPGeneric(object, image, k, cv::noArray(), rvecs, tvecs, false, cv::SOLVEPNP_IPPE_SQUARE,
                            cv::noArray(), cv::noArray(), errors);
    } catch (const cv::Exception&) {
        return result; // degenerate corners (collinear, coincident)
    }
    for (std::size_t i = 0; i < rvecs.size(); ++i) {
        cv::Matx33d r;
        cv::Rodrigues(rvecs[i], r);
        Eigen::Matrix3d rotation;
        cv::cv2eigen(r, rotation);
        SquarePoseCandidate c;
        c.cameraFromCode.linear() = rotation;
        c.cameraFromCode.translation() =
            Eigen::Vector3d(tvecs[i].at<double>(0), tvecs[i].at<double>(1), tvecs[i].at<double>(2));
        c.reprojectionPx = errors.empty() ? 0.0 : errors.at<double>(int(i));
        if (c.cameraFromCode.translation().z() > 0)
            result.push_back(c);
    }
    std::sort(result.begin(), result.end(), [](const SquarePoseCandidate& a, const SquarePoseCandidate& b) {
        return a.reprojectionPx < b.reprojectionPx;
    });
    return result;
}

} // namespace waymark
