#pragma once

#include "model/camera_model.h"
#include "model/code_sighting.h"

#include <vector>

namespace waymark {

/// The poses of a square code of side `widthM` whose corners (ideal pixels, CornerQuad order) the
/// pinhole part of `camera` sees: OpenCV's planar-square solver (SOLVEPNP_IPPE_SQUARE through
/// solvePnPGeneric), both of its solutions, best first, each with its RMS reprojection error.
std::vector<SquarePoseCandidate> solveSquarePose(const CornerQuad& idealCorners, const CameraModel& camera,
                                                 double widthM);

} // namespace waymark
