#pragma once

#include "run_scanner.h"

#include "model/annotation_plan.h"
#include "model/code_fusion.h"

#include <QStringList>

#include <vector>

namespace waymark {

/// A code of the run that could not be placed, and why.
struct UnplacedCode {
    QString label;
    QString reason;
};

/// The codes of a scanned run, each fused from its sightings into a finding for planAnnotation.
struct RunFindings {
    std::vector<CodeFinding> findings;
    std::vector<int> scanIndex; ///< per finding, its code in RunScan::codes
    std::vector<UnplacedCode> unplaced;
};

RunFindings fuseRunScan(const RunScan& scan, const CameraModel& camera, const FusionOptions& options = {});

/// The code width a project's own doorplate template prints (0 when it defines none): the fallback for
/// codes that do not carry their width.
double projectTemplateCodeWidthMm(const Project& project);

} // namespace waymark
