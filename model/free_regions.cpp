#include "free_regions.h"

namespace waymark {

FreeRegions::FreeRegions(const TraversabilityMask& mask)
    : m_mask(mask)
    , m_labels(mask.paddedSize(), -1) {}

int FreeRegions::regionOf(CellIndex cell) {
    if (!m_mask.contains(cell.col, cell.row) || m_mask.at(cell.col, cell.row) != TraversabilityMask::Free)
        return -1;
    const std::size_t start = m_mask.index(cell.col, cell.row);
    if (m_labels[start] >= 0)
        return m_labels[start];
    const int label = m_regions++;
    // The mask's blocked border keeps every neighbour index inside the padded array.
    const std::ptrdiff_t stride = m_mask.stride();
    const std::ptrdiff_t steps[4] = {1, -1, stride, -stride};
    m_queue.assign(1, std::uint32_t(start));
    m_labels[start] = label;
    for (std::size_t q = 0; q < m_queue.size(); ++q) {
        const std::ptrdiff_t at = m_queue[q];
        for (const std::ptrdiff_t step : steps) {
            const std::size_t next = std::size_t(at + step);
            if (m_labels[next] < 0 && m_mask.atIndex(next) == TraversabilityMask::Free) {
                m_labels[next] = label;
                m_queue.push_back(std::uint32_t(next));
            }
        }
    }
    return label;
}

} // namespace waymark
