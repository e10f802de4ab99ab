// A map's image (PGM by its magic, PNG and the other formats through QImageReader; io/ros_map) decoded
// into cells, under a fixed valid YAML.
#include "fuzz_input.h"

#include "io/ros_map.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace waymark::fuzz;
    static const QString yaml =
        writeInput(QStringLiteral("image-map.yaml"),
                   QByteArray("image: map.img\nresolution: 0.05\norigin: [0, 0, 0]\n"
                              "negate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n"));
    writeInput(QStringLiteral("map.img"), data, size);
    (void)waymark::loadRosMap(yaml);
    return 0;
}
