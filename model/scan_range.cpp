#include "scan_range.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace waymark {

double ReferenceCamera::focalLengthPx() const {
    return widthPx / 2.0 / std::tan(horizontalFovDeg / 2.0 * std::numbers::pi / 180.0);
}

ScanRange scanRange(double moduleMm, double codeWithQuietZoneMm, const ReferenceCamera& camera) {
    const double f = camera.focalLengthPx();
    const int shorterSide = std::min(camera.widthPx, camera.heightPx);
    return ScanRange{codeWithQuietZoneMm / 1000.0 * f / shorterSide,
                     moduleMm / 1000.0 * f / camera.minPixelsPerModule};
}

} // namespace waymark
