#pragma once

#include <cstddef>
#include <vector>

namespace waymark {

/// Asks the kernel to back a large buffer with transparent huge pages (Linux with THP in "madvise" mode,
/// Debian's default): its first touch then faults once per 2 MiB instead of once per 4 KiB. On a virtual
/// machine those faults are most of the cost of filling the few hundred MB a week of 10 Hz samples takes
/// (parsing one: 0.81 s CPU → 0.50 s). Buffers under 4 MiB and other systems are left alone.
void adviseHugePages(const void* data, std::size_t bytes);

/// v.reserve(n), the reserved storage advised as above.
template <class T> void reserveHugePages(std::vector<T>& v, std::size_t n) {
    v.reserve(n);
    adviseHugePages(v.data(), v.capacity() * sizeof(T));
}

} // namespace waymark
