// A project file (io/project_file), older versions migrated; what is accepted must survive a round trip.
#include "fuzz_input.h"

#include "io/project_file.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    waymark::fuzz::ensureApplication();
    const QString path = QStringLiteral("/fuzz/project.waymark");
    auto project = waymark::projectFromJson(waymark::fuzz::bytesOf(data, size), path);
    if (project && !waymark::projectFromJson(waymark::projectToJson(project.value(), path), path))
        std::abort();
    return 0;
}
