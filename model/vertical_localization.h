#pragma once

#include "project.h"

#include <QString>

#include <optional>
#include <vector>

namespace waymark {

/// A floor as vertical localization sees it: its mean pressure from the mapping run.
struct FloorLevel {
    QString floorId;
    double meanHpa = 0;
};

/// A live reading of the stationary reference barometer and its baseline from the mapping run.
struct ReferenceReading {
    double currentHpa = 0;
    double baselineHpa = 0;
};

struct FloorEstimate {
    QString floorId;
    int index = 0;             ///< into the floors given
    double confidence = 0;     ///< posterior probability of this floor, 0..1
    double correctedHpa = 0;   ///< the reading after the reference correction
    double offsetHpa = 0;      ///< corrected reading minus the floor's mean
    bool outsideStack = false; ///< further from every floor than the largest floor spacing (or 1 hPa)
};

struct LocalizationOptions {
    /// Uncertainty of a corrected reading against a floor mean, hPa. Unset: 0.03 with a reference
    /// (sensor offset and noise), 0.10 without (the weather drifts ≈ 0.04 hPa an hour).
    std::optional<double> sigmaHpa;
};

/// The floor a pressure reading was taken on (DESIGN.md §4 "Vertical localization"): the nearest floor
/// mean after subtracting the reference's change since the mapping run, with the posterior probability
/// under Gaussian errors of sigmaHpa and equal priors as its confidence. Nullopt when no floor is given.
std::optional<FloorEstimate> localizeFloor(const std::vector<FloorLevel>& floors, double readingHpa,
                                           const std::optional<ReferenceReading>& reference = std::nullopt,
                                           const LocalizationOptions& options = {});

/// The floors of a project that have a mean pressure.
std::vector<FloorLevel> floorLevels(const Project& project);

} // namespace waymark
