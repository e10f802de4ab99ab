#pragma once

#include <QString>

namespace waymark {

/// A stationary reference barometer: its reading during the mapping run is the baseline that makes the
/// floors' mean pressures comparable with readings taken later, whatever the weather did since
/// (DESIGN.md §4 "Elevation"): a live pressure p is compared as p − (reference now − baselineHpa).
struct PressureReference {
    QString name;           ///< where the reference barometer is ("Basement plant room")
    double baselineHpa = 0; ///< its mean reading over the mapping run
    QString recordedAt;     ///< ISO 8601 UTC start of the mapping run, empty when unknown

    friend bool operator==(const PressureReference&, const PressureReference&) = default;
};

} // namespace waymark
