#pragma once

#include "traversability_mask.h"

#include <cstdint>
#include <vector>

namespace waymark {

/// The connected regions of a mask's Free cells, labelled as they are asked for (a flood fill per region,
/// each cell visited once however many cells are asked about). Two Free cells have a GridPlanner path
/// between them exactly when they share a region: the planner's diagonal steps need both cells beside
/// them Free, so every diagonal step can be replaced by two straight ones and 4-connectivity decides.
class FreeRegions {
public:
    explicit FreeRegions(const TraversabilityMask& mask);

    /// The region of a Free cell (0, 1, ...: in the order first asked for); -1 for any other cell.
    int regionOf(CellIndex cell);

private:
    const TraversabilityMask& m_mask;
    std::vector<std::int32_t> m_labels; ///< padded like the mask; -1 not labelled yet
    std::vector<std::uint32_t> m_queue;
    int m_regions = 0;
};

} // namespace waymark
