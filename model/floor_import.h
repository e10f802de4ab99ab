#pragma once

#include "floor_segmentation.h"
#include "pressure_reference.h"
#include "project.h"

#include <QString>

#include <optional>
#include <vector>

namespace waymark {

class Document;

/// What accepting a segmented pressure log does to a project: one entry per detected floor.
struct FloorImportEntry {
    QString existingFloorId; ///< the floor to update; empty to create a new one
    QString name;
    int order = 0;
    double meanHpa = 0;
    double elevationM = 0;
};

struct FloorImport {
    std::vector<FloorImportEntry> floors;
    /// Set when the log was corrected with a reference barometer: stored in the project.
    std::optional<PressureReference> reference;
};

/// Detected and project floors this close in elevation are the same floor (half a low storey).
constexpr double kSameElevationM = 1.5;

/// The default plan: a detected floor at the elevation of a project floor (within kSameElevationM,
/// nearest first) updates it and keeps its name; when the project's floors have no elevations (all
/// equal) and there are as many as were detected, they are updated in order. Every other detected floor
/// becomes a new floor named "Level <order>", numbered on from the floors the project already has.
FloorImport planFloorImport(const Project& project, const Segmentation& segmentation,
                            std::optional<PressureReference> reference = std::nullopt);

/// Applies a plan as one undoable step: new floors added, existing ones renamed, reordered and given
/// their mean pressure and elevation, the pressure reference set. Returns false (and changes nothing)
/// when an entry names a floor the project does not have or two entries name the same floor.
bool applyFloorImport(Document& document, const FloorImport& plan);

} // namespace waymark
