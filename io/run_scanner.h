#pragma once

#include "code_detector.h"
#include "exploration_run.h"

#include "model/code_sighting.h"
#include "model/result.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <functional>
#include <vector>

namespace waymark {

/// What a doorplate's code says about itself (its vCard), as far as it says it.
struct DoorplateIdentity {
    QString poiId; ///< X-WAYMARK-POI; empty for a vCard printed by someone else
    QString mapId; ///< X-WAYMARK-MAP
    QString name;  ///< FN
    QString department;
    QString room;
    double widthMm = 0.0; ///< X-WAYMARK-WIDTH-MM; 0 when it has none
};

/// Reads a decoded code's text as a doorplate; nullopt when it is no vCard with a name.
std::optional<DoorplateIdentity> doorplateIdentity(const QByteArray& text);

/// One code seen during a run, with all its sightings.
struct ScannedCode {
    CodeSymbology symbology = CodeSymbology::DataMatrix;
    QByteArray text;   ///< Data Matrix, QR
    int markerId = -1; ///< ArUco
    std::optional<DoorplateIdentity> doorplate;
    CodeMounting mounting = CodeMounting::Wall;
    double widthM = 0.0;
    std::vector<CodeSighting> sightings;
    std::vector<CodeCorners> imageCorners; ///< per sighting, refined, in the raw image

    /// "doorplate Intensive Care Station", "marker 3".
    QString label() const;
};

struct ScanOptions {
    DetectorOptions detector;
    /// The width of codes that do not carry one (--code-width-mm, else the template's); 0 = skip them.
    double fallbackCodeWidthMm = 0.0;
    double markerWidthMm = 200.0; ///< ceiling markers' printed width (their code says nothing)
    double maxTimeGapS = 0.2;     ///< frames further from a path sample are not used
    int threads = 0;              ///< 0: one per core
};

struct RunScan {
    int totalFrames = 0;
    int unreadableFrames = 0;
    int framesWithCode = 0;
    int framesUsed = 0; ///< with a code, on the path: their sightings go into the fusion
    std::vector<ScannedCode> codes;
    QStringList warnings;
    double decodeSeconds = 0.0; ///< spent reading and decoding the image files (all threads)
    double detectSeconds = 0.0; ///< spent finding the codes and their poses (all threads)
};

/// Reads every frame of the run (in parallel), finds its codes, refines their corners, undistorts them,
/// solves each one's pose, and ties it to the robot's pose at the frame's time. `progress` is called
/// from the calling thread with (frames done, total) and stops the scan when it returns false; a
/// stopped scan returns an Error whose message is "cancelled".
Result<RunScan> scanExplorationRun(const ExplorationRun& run, const ScanOptions& options,
                                   const std::function<bool(int, int)>& progress = {});

} // namespace waymark
