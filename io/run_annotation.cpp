#include "run_annotation.h"

namespace waymark {

RunFindings fuseRunScan(const RunScan& scan, const CameraModel& camera, const FusionOptions& options) {
    RunFindings result;
    for (std::size_t i = 0; i < scan.codes.size(); ++i) {
        const ScannedCode& code = scan.codes[i];
        if (code.widthM <= 0.0) {
            result.unplaced.push_back({code.label(), QStringLiteral("its printed width is not known")});
            continue;
        }
        if (code.symbology != CodeSymbology::Aruco && !code.doorplate) {
            result.unplaced.push_back(
                {code.label(), QStringLiteral("not a doorplate (no vCard with a name)")});
            continue;
        }
        if (code.sightings.empty()) {
            result.unplaced.push_back(
                {code.label(), QStringLiteral("seen only in frames the path does not cover")});
            continue;
        }
        const auto fused = fuseCodeSightings(code.sightings, code.mounting, code.widthM, camera, options);
        if (!fused) {
            int small = 0;
            for (const CodeSighting& s : code.sightings)
                small += s.sidePx < options.minSidePx ? 1 : 0;
            result.unplaced.push_back(
                {code.label(),
                 QStringLiteral("none of its %1 sighting(s) can be trusted (%2 too small, the others too "
                                "oblique or not fitting its mounting)")
                     .arg(code.sightings.size())
                     .arg(small)});
            continue;
        }
        CodeFinding f;
        f.fused = *fused;
        if (code.symbology == CodeSymbology::Aruco) {
            f.kind = CodeFinding::Kind::Marker;
            f.tagId = code.markerId;
        } else {
            f.kind = CodeFinding::Kind::Doorplate;
            f.text = QString::fromUtf8(code.text);
            f.poiId = code.doorplate->poiId;
            f.name = code.doorplate->name;
            f.department = code.doorplate->department;
            f.room = code.doorplate->room;
        }
        result.findings.push_back(std::move(f));
        result.scanIndex.push_back(int(i));
    }
    return result;
}

double projectTemplateCodeWidthMm(const Project& project) {
    return project.doorplateTemplates.empty() ? 0.0 : project.doorplateTemplates.front().codeWidthMm;
}

} // namespace waymark
