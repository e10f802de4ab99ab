#pragma once

#include <cstdint>

namespace waymark::bench {

/// Resets the kernel's peak-resident-set mark of this process (Linux /proc/self/clear_refs).
void resetPeakResidentSet();
/// VmHWM and VmRSS of this process in bytes.
std::int64_t peakResidentBytes();
std::int64_t residentBytes();

} // namespace waymark::bench
