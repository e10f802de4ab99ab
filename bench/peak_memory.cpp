#include "peak_memory.h"

#include <fstream>
#include <string>

namespace waymark::bench {

namespace {
std::int64_t statusField(const char* name) {
    std::ifstream status("/proc/self/status");
    std::string key;
    while (status >> key) {
        if (key == name) {
            std::int64_t kb = 0;
            status >> kb;
            return kb * 1024;
        }
        status.ignore(1 << 16, '\n');
    }
    return -1;
}
} // namespace

void resetPeakResidentSet() {
    std::ofstream("/proc/self/clear_refs") << "5";
}

std::int64_t peakResidentBytes() {
    return statusField("VmHWM:");
}

std::int64_t residentBytes() {
    return statusField("VmRSS:");
}

} // namespace waymark::bench
