#pragma once

#include "geometry.h"
#include "project.h"
#include "project_validator.h"

#include <QString>

#include <optional>
#include <vector>

namespace waymark {

class Document;

/// Where one local map lies on its floor after alignment.
struct AlignedMap {
    QString mapId;
    Pose2D placement;          ///< pose of the map's frame in the floor's frame
    bool flagged = false;      ///< shares no switching node with the floor's main group: laid out beside it
    int sharedTags = 0;        ///< switching nodes it shares with other maps of the floor
    double maxResidualM = 0.0; ///< worst disagreement of a shared tag's position, after the fit
    double maxResidualRad = 0.0;
};

struct FloorAlignment {
    QString floorId;
    std::vector<AlignedMap> maps; ///< the floor's maps in project order
    int observations = 0;         ///< tag placement pairs used
    double rmsResidualM = 0.0;
    double maxResidualM = 0.0;
    double maxResidualRad = 0.0;
};

struct AlignmentResult {
    std::vector<FloorAlignment> floors;
    std::vector<Problem> problems; ///< flagged maps, maps on no floor
};

/// The rigid transform from map b's frame to map a's (the pose of b's frame in a's) given by the switching
/// nodes placed with a full pose on both, least squares over all of them; nullopt when they share none.
std::optional<Pose2D> relativeTransform(const Project& project, const QString& mapA, const QString& mapB);

/// Places every local map of each floor in one frame from the switching nodes the maps share (DESIGN.md
/// §4): rotations, then translations, each a linear least-squares fit over every shared tag, so loops of
/// maps are closed consistently. The floor's largest group of linked maps keeps its first map's current
/// placement (or the identity); groups that share no tag with it are laid out to its right, side by
/// side, and flagged.
AlignmentResult alignMaps(const Project& project);

/// Stores the placements as the maps' floor placements through the document, as one undoable step.
/// Returns how many maps changed (0: nothing was pushed).
int applyAlignment(Document& document, const AlignmentResult& result);

} // namespace waymark
