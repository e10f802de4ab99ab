#pragma once

namespace waymark {

/// The camera reading distances are quoted for: the thesis's robot camera (VGA, 8-bit grey; Özkil 2011,
/// paper IV) with a 60° horizontal field of view.
struct ReferenceCamera {
    int widthPx = 640;
    int heightPx = 480;
    double horizontalFovDeg = 60.0;
    /// The fewest image pixels per module a decoder reads reliably (from the measurement in
    /// bench/doorplate_bench.cpp: zxing-cpp reads a clean, sharp code down to about 2 px per module).
    double minPixelsPerModule = 3.0;

    double focalLengthPx() const;
};

/// How near and how far a camera can read a printed code, by the rule:
///  - nearest: the code with its quiet zone just fills the image's shorter side (any nearer and the
///    camera no longer sees all of it): d = size · f / shorter side;
///  - farthest: one module still covers `minPixelsPerModule` pixels: d = module · f / minPixelsPerModule.
/// f is the focal length in pixels, (width / 2) / tan(fov / 2). Distances are along the optical axis,
/// with the code facing the camera.
struct ScanRange {
    double nearestM = 0.0;
    double farthestM = 0.0;
};

ScanRange scanRange(double moduleMm, double codeWithQuietZoneMm, const ReferenceCamera& camera = {});

} // namespace waymark
