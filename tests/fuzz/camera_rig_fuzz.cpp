// An exploration run's rig.yaml (io/camera_calibration: the camera's pose on the robot, time offset).
#include "fuzz_input.h"

#include "io/camera_calibration.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    (void)waymark::readCameraRig(waymark::fuzz::writeInput(QStringLiteral("rig.yaml"), data, size));
    return 0;
}
