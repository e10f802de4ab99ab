#pragma once

#include "code_fusion.h"
#include "document.h"
#include "geometry.h"
#include "poi.h"
#include "project.h"

#include <QString>

#include <vector>

namespace waymark {

/// A code found and placed by an exploration run, with what it says about itself.
struct CodeFinding {
    enum class Kind { Doorplate, Marker };
    Kind kind = Kind::Doorplate;
    QString text;       ///< the doorplate's payload
    QString poiId;      ///< its X-WAYMARK-POI, when it has one
    QString name;       ///< its FN
    QString department; ///< ORG's second component
    QString room;       ///< ADR's extended address
    int tagId = -1;     ///< a marker's ArUco id
    FusedCode fused;
};

enum class AnnotationAction { Created, Moved, Unchanged, Skipped };
QString toString(AnnotationAction action);

/// What applying a finding does to the project.
struct PlannedAnnotation {
    CodeFinding finding;
    AnnotationAction action = AnnotationAction::Skipped;
    ObjectKind objectKind = ObjectKind::Poi; ///< Poi, or SwitchingNode for a marker
    QString objectId;                        ///< the POI or switching node (new ones get ids here)
    QString name;
    Pose2D pose;          ///< the POI's pose, or the switching node's placement on the map
    QString note;         ///< why it is skipped, or what was adjusted ("0.3 m further out: free space")
    bool accepted = true; ///< the user may leave it out
};

struct AnnotationOptions {
    double standoffM = 0.6;  ///< a POI stands this far in front of its plate
    double clearanceM = 0.2; ///< free space around the POI's position
    double samePositionM = 0.01;
    double sameAngleRad = 0.01;
};

/// Decides, for each finding on map `mapId`: a doorplate whose X-WAYMARK-POI (or name) is a POI of this
/// map moves that POI (or leaves it, when it is already there); an unknown doorplate creates a POI named
/// from its FN (keeping the plate's POI id when it is free); a marker places its tag's switching node on
/// this map (a new node when no node has that tag). A POI stands `standoffM` in front of its plate,
/// facing it, moved further out or aside onto free space when the grid has an obstacle there.
std::vector<PlannedAnnotation> planAnnotation(const Project& project, const QString& mapId,
                                              const std::vector<CodeFinding>& findings,
                                              const AnnotationOptions& options = {});

/// Applies the accepted, not skipped, not unchanged plans as one undo step; returns how many changed.
int applyAnnotation(Document& document, const QString& mapId, const std::vector<PlannedAnnotation>& plans);

/// The pose in front of a wall code: `standoff` along its face's direction, facing the code.
Pose2D poseInFrontOf(const FusedCode& code, double standoff);

} // namespace waymark
