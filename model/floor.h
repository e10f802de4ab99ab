#pragma once

#include <QString>

#include <optional>

namespace waymark {

/// A storey. `order` sorts floors bottom-up (0 = lowest); the elevation is metres above the lowest floor,
/// derived from the mean pressure when a pressure log was segmented, or entered by hand.
struct Floor {
    QString id;
    QString name;
    int order = 0;
    double elevationM = 0.0;
    std::optional<double> meanPressureHpa;

    friend bool operator==(const Floor&, const Floor&) = default;
};

} // namespace waymark
