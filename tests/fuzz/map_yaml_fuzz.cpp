// A ROS map_server YAML (io/ros_map_yaml) read through a file.
#include "fuzz_input.h"

#include "io/ros_map_yaml.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto meta = waymark::readMapYaml(waymark::fuzz::writeInput(QStringLiteral("map.yaml"), data, size));
    if (meta) {
        // What was accepted must be writable and read back.
        const QString again = waymark::fuzz::scratchDir() + QStringLiteral("/again.yaml");
        if (waymark::writeMapYaml(again, meta.value()) || !waymark::readMapYaml(again))
            std::abort();
    }
    return 0;
}
