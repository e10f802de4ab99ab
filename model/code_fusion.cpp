#include "code_fusion.h"

#include "geometry.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace waymark {

namespace {

struct Hypothesis {
    Eigen::Vector3d position;
    double yaw;
};

/// The sighting's solutions that fit the mounting, as map poses.
std::vector<Hypothesis> mountedHypotheses(const CodeSighting& s, CodeMounting mounting, double tolerance) {
    std::vector<Hypothesis> result;
    for (const SquarePoseCandidate& c : s.candidates) {
        const Eigen::Isometry3d codeInMap = s.mapFromCamera * c.cameraFromCode;
        if (mountingError(mounting, codeInMap.linear()) <= tolerance)
            result.push_back({codeInMap.translation(), mountedYaw(mounting, codeInMap.linear())});
    }
    return result;
}

double median(std::vector<double> v) {
    if (v.empty())
        return 0.0;
    const std::size_t mid = v.size() / 2;
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(mid), v.end());
    double m = v[mid];
    if (v.size() % 2 == 0)
        m = 0.5 * (m + *std::max_element(v.begin(), v.begin() + std::ptrdiff_t(mid)));
    return m;
}

/// The yaw most hypotheses agree on: each hypothesis counts the others within 4° (one vote per
/// sighting), the best supported one wins, and the circular mean of its supporters is the answer.
double consensusYaw(const std::vector<std::vector<Hypothesis>>& perSighting) {
    constexpr double kAgree = 4.0 * std::numbers::pi / 180.0;
    double bestYaw = 0.0;
    int bestVotes = -1;
    for (const auto& hs : perSighting)
        for (const Hypothesis& h : hs) {
            int votes = 0;
            for (const auto& other : perSighting)
                for (const Hypothesis& o : other)
                    if (std::abs(normalizeAngle(o.yaw - h.yaw)) <= kAgree) {
                        ++votes;
                        break;
                    }
            if (votes > bestVotes)
                bestVotes = votes, bestYaw = h.yaw;
        }
    double s = 0.0, c = 0.0;
    for (const auto& hs : perSighting)
        for (const Hypothesis& h : hs)
            if (std::abs(normalizeAngle(h.yaw - bestYaw)) <= kAgree) {
                s += std::sin(h.yaw), c += std::cos(h.yaw);
                break;
            }
    return std::atan2(s, c);
}

using Params = Eigen::Vector4d; // x, y, z, yaw

Eigen::Isometry3d poseOf(const Params& p, CodeMounting mounting) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = mountedCodeRotation(mounting, p[3]);
    pose.translation() = p.head<3>();
    return pose;
}

/// The whitening of one sighting's 8 residuals: corner noise σc on each, plus a timing error σt along
/// the corners' joint image velocity m, Σ = σc² I + σt² m mᵀ; returns Σ^(-1/2), scaled so that pure
/// corner noise keeps unit weight per pixel.
Eigen::Matrix<double, 8, 8> whitening(const CodeSighting& s, const FusionOptions& options) {
    Eigen::Matrix<double, 8, 8> w = Eigen::Matrix<double, 8, 8>::Identity();
    const double speed = s.cornerVelocity.norm();
    if (speed <= 0.0)
        return w;
    const Eigen::Matrix<double, 8, 1> u = s.cornerVelocity / speed;
    const double ratio = options.timeUncertaintyS * speed / options.cornerNoisePx;
    w -= (1.0 - 1.0 / std::sqrt(1.0 + ratio * ratio)) * (u * u.transpose());
    return w;
}

/// The reprojection residuals (2 per corner) of the sightings `used` for the code pose p, each sighting's
/// whitened for its timing error.
Eigen::VectorXd residuals(const Params& p, CodeMounting mounting, double width, const CameraModel& camera,
                          const std::vector<CodeSighting>& sightings, const std::vector<int>& used,
                          const std::vector<Eigen::Matrix<double, 8, 8>>& whiten) {
    const Eigen::Isometry3d codeInMap = poseOf(p, mounting);
    const auto corners = codeCornerPoints(width);
    Eigen::VectorXd r(Eigen::Index(used.size() * 8));
    Eigen::Index k = 0;
    for (int i : used) {
        const CodeSighting& s = sightings[std::size_t(i)];
        const Eigen::Isometry3d cameraFromCode = s.mapFromCamera.inverse() * codeInMap;
        Eigen::Matrix<double, 8, 1> e;
        for (int c = 0; c < 4; ++c) {
            const Eigen::Vector3d q = cameraFromCode * corners[std::size_t(c)];
            // Behind the camera: a large residual, not a projection through the centre.
            const Eigen::Vector2d px = q.z() > 1e-3 ? camera.project(q) : Eigen::Vector2d(1e4, 1e4);
            e.segment<2>(2 * c) = px - s.corners[std::size_t(c)];
        }
        r.segment<8>(k) = whiten[std::size_t(i)] * e;
        k += 8;
    }
    return r;
}

/// Levenberg-Marquardt with Huber weights (1.5 px) and a numeric Jacobian; returns the fitted pose and
/// the Jacobian at the solution.
Params refine(Params p, CodeMounting mounting, double width, const CameraModel& camera,
              const std::vector<CodeSighting>& sightings, const std::vector<int>& used,
              const std::vector<Eigen::Matrix<double, 8, 8>>& whiten, Eigen::MatrixXd* jacobian) {
    constexpr double kHuber = 1.5;
    double lambda = 1e-3;
    auto weightedCost = [&](const Eigen::VectorXd& r) {
        double cost = 0.0;
        for (Eigen::Index i = 0; i < r.size(); ++i) {
            const double a = std::abs(r[i]);
            cost += a <= kHuber ? 0.5 * a * a : kHuber * (a - 0.5 * kHuber);
        }
        return cost;
    };
    Eigen::VectorXd r = residuals(p, mounting, width, camera, sightings, used, whiten);
    double cost = weightedCost(r);
    Eigen::MatrixXd J(r.size(), 4);
    for (int iteration = 0; iteration < 50; ++iteration) {
        const double steps[4] = {1e-6, 1e-6, 1e-6, 1e-7};
        for (int j = 0; j < 4; ++j) {
            Params a = p, b = p;
            a[j] += steps[j];
            b[j] -= steps[j];
            J.col(j) = (residuals(a, mounting, width, camera, sightings, used, whiten) -
                        residuals(b, mounting, width, camera, sightings, used, whiten)) /
                       (2 * steps[j]);
        }
        Eigen::VectorXd w(r.size());
        for (Eigen::Index i = 0; i < r.size(); ++i)
            w[i] = std::abs(r[i]) <= kHuber ? 1.0 : kHuber / std::abs(r[i]);
        const Eigen::Matrix4d H = J.transpose() * w.asDiagonal() * J;
        const Eigen::Vector4d g = J.transpose() * (w.asDiagonal() * r);
        bool improved = false;
        for (int attempt = 0; attempt < 10 && !improved; ++attempt) {
            Eigen::Matrix4d A = H;
            A.diagonal() *= 1.0 + lambda;
            const Params candidate = p - A.ldlt().solve(g);
            const Eigen::VectorXd rc = residuals(candidate, mounting, width, camera, sightings, used, whiten);
            const double c = weightedCost(rc);
            if (c < cost) {
                const double gain = cost - c;
                p = candidate, r = rc, cost = c, lambda = std::max(lambda / 10, 1e-9), improved = true;
                if (gain < 1e-10 * (1 + cost))
                    iteration = 50;
            } else {
                lambda *= 10;
            }
        }
        if (!improved)
            break;
    }
    if (jacobian)
        *jacobian = J;
    return p;
}

} // namespace

Eigen::Isometry3d FusedCode::pose() const {
    Eigen::Isometry3d p = Eigen::Isometry3d::Identity();
    p.linear() = mountedCodeRotation(mounting, yaw);
    p.translation() = position;
    return p;
}

double viewingAngle(const Eigen::Isometry3d& cameraFromCode) {
    const Eigen::Vector3d normal = cameraFromCode.linear().col(2);
    const Eigen::Vector3d toCamera = -cameraFromCode.translation().normalized();
    return std::acos(std::clamp(normal.dot(toCamera), -1.0, 1.0));
}

std::optional<FusedCode> fuseCodeSightings(const std::vector<CodeSighting>& sightings, CodeMounting mounting,
                                           double widthM, const CameraModel& camera,
                                           const FusionOptions& options) {
    FusedCode fused;
    fused.mounting = mounting;
    fused.verdicts.assign(sightings.size(), SightingVerdict::Used);
    std::vector<int> used;
    std::vector<std::vector<Hypothesis>> hypotheses;
    for (std::size_t i = 0; i < sightings.size(); ++i) {
        const CodeSighting& s = sightings[i];
        if (s.sidePx < options.minSidePx || s.candidates.empty()) {
            fused.verdicts[i] = SightingVerdict::TooSmall;
            continue;
        }
        if (viewingAngle(s.candidates.front().cameraFromCode) > options.maxViewAngleRad) {
            fused.verdicts[i] = SightingVerdict::TooOblique;
            continue;
        }
        auto hs = mountedHypotheses(s, mounting, options.mountingToleranceRad);
        if (hs.empty()) {
            fused.verdicts[i] = SightingVerdict::WrongMounting;
            continue;
        }
        used.push_back(int(i));
        hypotheses.push_back(std::move(hs));
    }
    if (used.empty())
        return std::nullopt;

    // First estimate: median position, consensus yaw.
    std::vector<double> xs, ys, zs;
    for (const auto& hs : hypotheses) {
        xs.push_back(hs.front().position.x());
        ys.push_back(hs.front().position.y());
        zs.push_back(hs.front().position.z());
    }
    Params p(median(xs), median(ys), median(zs), consensusYaw(hypotheses));

    // Per sighting (indexed as `sightings`): corner noise and the timing error along the image motion.
    std::vector<Eigen::Matrix<double, 8, 8>> whiten;
    for (const CodeSighting& s : sightings)
        whiten.push_back(whitening(s, options));
    Eigen::MatrixXd J;
    for (int round = 0; round < 3; ++round) {
        p = refine(p, mounting, widthM, camera, sightings, used, whiten, &J);
        const Eigen::VectorXd r = residuals(p, mounting, widthM, camera, sightings, used, whiten);
        std::vector<double> rms;
        for (std::size_t k = 0; k < used.size(); ++k)
            rms.push_back(std::sqrt(r.segment(Eigen::Index(k * 8), 8).squaredNorm() / 4.0));
        const double limit = std::max(options.outlierPx, 4.0 * median(rms));
        std::vector<int> kept;
        std::vector<std::vector<Hypothesis>> keptHypotheses;
        for (std::size_t k = 0; k < used.size(); ++k) {
            if (rms[k] <= limit) {
                kept.push_back(used[k]);
                keptHypotheses.push_back(hypotheses[k]);
            } else {
                fused.verdicts[std::size_t(used[k])] = SightingVerdict::Outlier;
            }
        }
        if (kept.size() == used.size() || kept.empty())
            break;
        used = std::move(kept);
        hypotheses = std::move(keptHypotheses);
    }
    const Eigen::VectorXd r = residuals(p, mounting, widthM, camera, sightings, used, whiten);
    fused.position = p.head<3>();
    fused.yaw = normalizeAngle(p[3]);
    fused.used = int(used.size());
    fused.rmsReprojectionPx = std::sqrt(r.squaredNorm() / double(std::max<Eigen::Index>(1, r.size() / 2)));

    // Each used sighting's own estimate: the hypothesis nearest the fused yaw.
    for (const auto& hs : hypotheses) {
        const Hypothesis* best = &hs.front();
        for (const Hypothesis& h : hs)
            if (std::abs(normalizeAngle(h.yaw - fused.yaw)) < std::abs(normalizeAngle(best->yaw - fused.yaw)))
                best = &h;
        fused.singleViews.emplace_back(best->position, best->yaw);
    }

    for (const CodeSighting& s : sightings) {
        FusedCode::SightingEstimate e;
        double bestGap = std::numeric_limits<double>::infinity();
        for (const SquarePoseCandidate& c : s.candidates) {
            const Eigen::Isometry3d codeInMap = s.mapFromCamera * c.cameraFromCode;
            const double yaw = mountedYaw(mounting, codeInMap.linear());
            const double gap =
                std::abs(normalizeAngle(yaw - fused.yaw)) + mountingError(mounting, codeInMap.linear());
            if (gap < bestGap) {
                bestGap = gap;
                e.position = codeInMap.translation();
                e.yaw = yaw;
                e.distanceM = c.cameraFromCode.translation().norm();
                e.viewAngleRad = viewingAngle(c.cameraFromCode);
            }
        }
        fused.estimates.push_back(e);
    }

    // Uncertainty: the larger of what the corners' scatter gives through the fit's covariance and what
    // the single views' scatter gives (which also holds the robot poses' errors: timing, SLAM drift).
    const double dof = std::max<double>(1.0, double(r.size()) - 4.0);
    const double sigma2 = r.squaredNorm() / dof;
    const Eigen::Matrix4d covariance = sigma2 * (J.transpose() * J).inverse();
    double stdXy = std::sqrt(std::max(0.0, covariance(0, 0) + covariance(1, 1)));
    double stdTheta = std::sqrt(std::max(0.0, covariance(3, 3)));
    const int n = int(fused.singleViews.size());
    if (n >= 2) {
        double sxy = 0.0, sth = 0.0;
        for (const auto& [position, yaw] : fused.singleViews) {
            sxy += (position.head<2>() - fused.position.head<2>()).squaredNorm();
            sth += std::pow(normalizeAngle(yaw - fused.yaw), 2);
        }
        stdXy = std::max(stdXy, std::sqrt(sxy / (n - 1) / n));
        stdTheta = std::max(stdTheta, std::sqrt(sth / (n - 1) / n));
    }
    fused.stdXyM = stdXy;
    fused.stdThetaRad = stdTheta;
    return fused;
}

} // namespace waymark
