// An exploration run's trajectory.txt (io/tum_trajectory: TUM "t x y z qx qy qz qw" lines).
#include "fuzz_input.h"

#include "io/tum_trajectory.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto path = waymark::parseTumTrajectory(waymark::fuzz::bytesOf(data, size),
                                                  QStringLiteral("/fuzz/trajectory.txt"));
    if (path && !path.value().empty())
        (void)path.value().poseAt((path.value().startTime() + path.value().endTime()) / 2);
    return 0;
}
