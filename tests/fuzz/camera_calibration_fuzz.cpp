// An exploration run's camera.yaml (io/camera_calibration: ROS camera_info or OpenCV FileStorage form).
#include "fuzz_input.h"

#include "io/camera_calibration.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    (void)waymark::readCameraCalibration(
        waymark::fuzz::writeInput(QStringLiteral("camera.yaml"), data, size));
    return 0;
}
