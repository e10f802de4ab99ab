#pragma once

#include "document.h"
#include "floor_segmentation.h"
#include "pressure_map.h"
#include "project.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace waymark {

/// One switching node of the elevator a candidate becomes: an existing node (re)used, or a new one, with
/// its placement on one map of one floor.
struct ElevatorStop {
    QString floorId;
    QString mapId;
    QString nodeId;      ///< an existing node near the place, or the new node's id
    bool newNode = true; ///< false: the existing node is placed here already (or gets this placement)
    bool newPlacement = true;
    Pose2D placement; ///< in the map's frame
    int tagId = 0;    ///< a new node's tag: one no node has yet
};

/// What turning an elevator candidate into a connector does to the project.
struct ElevatorPlan {
    QString connectorId;      ///< an existing connector the stops are added to, or the new one's id
    bool newConnector = true; ///< false: the candidate's place is already an elevator of the project
    QString name;
    std::vector<ElevatorStop> stops; ///< one per floor the candidate joins, the map's floor first
    QStringList notes;               ///< what could not be placed, and why
    /// Whether applying it changes anything (a candidate at an elevator that already joins every floor
    /// found does not).
    bool changesProject() const;
};

/// An existing switching node this close to the candidate (on the same map) is the elevator's node.
constexpr double kSameElevatorM = 2.5;

/// Plans the connector of `candidate`, found on map `mapId` by a pressure map whose layer floor is
/// `layerFloor` of `segmentation` (the map's floor). The floors the candidate joins are matched to the
/// project's floors by elevation relative to the map's floor (within kSameElevationM), or by order when
/// the project's floors have no elevations; on each, the map whose floor placement puts the candidate's
/// building position inside its grid gets a switching node there (the map's own place on its own floor).
/// A switching node within kSameElevatorM of the candidate is reused, and so is its elevator
/// connector. Errors when the map is unknown, has no floor, or no other floor can be matched.
Result<ElevatorPlan> planElevatorFromCandidate(const Project& project, const QString& mapId,
                                               const ElevatorCandidate& candidate,
                                               const Segmentation& segmentation, int layerFloor);

/// Applies the plan as one undo step ("Elevator from pressure: …"); false (nothing pushed) when it
/// changes nothing.
bool applyElevatorPlan(Document& document, const ElevatorPlan& plan);

} // namespace waymark
