#include "vertical_localization.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace waymark {

std::optional<FloorEstimate> localizeFloor(const std::vector<FloorLevel>& floors, double readingHpa,
                                           const std::optional<ReferenceReading>& reference,
                                           const LocalizationOptions& options) {
    if (floors.empty() || !std::isfinite(readingHpa))
        return std::nullopt;
    const double sigma = options.sigmaHpa.value_or(reference ? 0.03 : 0.10);
    const double corrected =
        reference ? readingHpa - (reference->currentHpa - reference->baselineHpa) : readingHpa;
    FloorEstimate e;
    e.correctedHpa = corrected;
    double best = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < floors.size(); ++i) {
        const double d = std::abs(corrected - floors[i].meanHpa);
        if (d < best) {
            best = d;
            e.index = int(i);
        }
    }
    // Posterior with equal priors; exponents relative to the best floor's so nothing underflows.
    double total = 0.0;
    for (const FloorLevel& f : floors) {
        const double d = corrected - f.meanHpa;
        total += std::exp(-(d * d - best * best) / (2 * sigma * sigma));
    }
    const FloorLevel& nearest = floors[std::size_t(e.index)];
    e.floorId = nearest.floorId;
    e.offsetHpa = corrected - nearest.meanHpa;
    e.confidence = 1.0 / total;
    double spacing = 1.0;
    if (floors.size() > 1) {
        std::vector<double> means;
        for (const FloorLevel& f : floors)
            means.push_back(f.meanHpa);
        std::sort(means.begin(), means.end());
        spacing = 0.0;
        for (std::size_t i = 1; i < means.size(); ++i)
            spacing = std::max(spacing, means[i] - means[i - 1]);
    }
    e.outsideStack = best > spacing;
    return e;
}

std::vector<FloorLevel> floorLevels(const Project& project) {
    std::vector<FloorLevel> levels;
    for (const Floor* f : project.floorsByOrder())
        if (f->meanPressureHpa)
            levels.push_back({f->id, *f->meanPressureHpa});
    return levels;
}

} // namespace waymark
