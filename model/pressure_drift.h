#pragma once

#include "pressure_series.h"
#include "result.h"

#include <QStringList>

namespace waymark {

struct DriftCorrectionOptions {
    /// The reference is averaged over a centred window this long before it is subtracted: weather
    /// changes over hours, the reference's own sensor noise would otherwise be added to the log.
    double referenceWindowS = 60.0;
};

struct DriftCorrection {
    PressureSeries corrected;
    double baselineHpa = 0;      ///< the reference's mean over the log: what corrected pressures refer to
    bool alignedByClock = false; ///< both logs had absolute times; otherwise both start together
    double uncoveredS = 0;       ///< seconds of the log outside the reference's time range (held at its ends)
    QStringList notes;
};

/// Removes weather drift with a stationary reference barometer logged at the same time (DESIGN.md §4):
/// each sample p(t) becomes p(t) − (r(t) − r̄), r the smoothed reference interpolated at t and r̄ its mean
/// over the log. Logs are aligned by their absolute timestamps when both have them, else by their starts.
/// Fails when the two logs do not overlap in time.
Result<DriftCorrection> correctDrift(const PressureSeries& log, const PressureSeries& reference,
                                     const DriftCorrectionOptions& options = {});

} // namespace waymark
