// A barometer log (io/pressure_log: Waymark's CSV, phyphox, Sensor Logger), parsed in place so that a
// read past the input's end is caught.
#include "io/pressure_log.h"

#include <cstdint>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    (void)waymark::parsePressureLog(std::string_view(reinterpret_cast<const char*>(data), size),
                                    QStringLiteral("/fuzz/pressure.csv"));
    return 0;
}
