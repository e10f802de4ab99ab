#include "cli.h"
#include "cli_support.h"
#include "commands.h"

#include "io/project_file.h"
#include "model/document.h"
#include "model/map_alignment.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <numbers>

namespace waymark::cli {

namespace {

QJsonObject alignmentToJson(const AlignmentResult& result, const Project& project) {
    QJsonArray floors;
    for (const FloorAlignment& f : result.floors) {
        QJsonArray maps;
        for (const AlignedMap& m : f.maps)
            maps.append(QJsonObject{
                {QStringLiteral("id"), m.mapId},
                {QStringLiteral("placement"), QJsonArray{m.placement.x, m.placement.y, m.placement.theta}},
                {QStringLiteral("shared_tags"), m.sharedTags},
                {QStringLiteral("flagged"), m.flagged},
                {QStringLiteral("max_residual_m"), m.maxResidualM},
                {QStringLiteral("max_residual_rad"), m.maxResidualRad}});
        floors.append(QJsonObject{{QStringLiteral("floor"), f.floorId},
                                  {QStringLiteral("observations"), f.observations},
                                  {QStringLiteral("rms_residual_m"), f.rmsResidualM},
                                  {QStringLiteral("max_residual_m"), f.maxResidualM},
                                  {QStringLiteral("max_residual_rad"), f.maxResidualRad},
                                  {QStringLiteral("maps"), maps}});
    }
    QJsonArray problems;
    for (const Problem& p : result.problems)
        problems.append(p.toString(project));
    return {{QStringLiteral("floors"), floors}, {QStringLiteral("problems"), problems}};
}

} // namespace

int runAlign(const QStringList& args) {
    QCommandLineParser parser;
    const QCommandLineOption save(QStringLiteral("save"),
                                  QStringLiteral("Store the placements in the project file (as the maps' "
                                                 "placement on their floor)."));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print the result as JSON."));
    parser.addOptions({save, json});
    parser.addPositionalArgument(QStringLiteral("project"),
                                 QStringLiteral("A Waymark project file (.waymark)."));
    if (auto code = parseArguments(
            parser, "align",
            QStringLiteral(
                "Places every local map of each floor in one frame from the switching nodes the maps "
                "share (least squares over all shared tags) and prints each map's pose on its floor "
                "with the residuals. Maps that share no tag are laid out side by side and flagged."),
            args, 1))
        return *code;

    const QString path = parser.positionalArguments().first();
    int exitCode = Success;
    auto loaded = loadProject("align", path, exitCode);
    if (!loaded)
        return exitCode;
    const AlignmentResult result = alignMaps(loaded->project);
    if (parser.isSet(json)) {
        out() << QJsonDocument(alignmentToJson(result, loaded->project)).toJson(QJsonDocument::Indented);
    } else {
        for (const FloorAlignment& f : result.floors) {
            const Floor* floor = loaded->project.find<Floor>(f.floorId);
            out() << QStringLiteral(
                         "floor “%1”: %2 map(s), %3 shared-tag observation(s), residual RMS %4 m, max "
                         "%5 m / %6°\n")
                         .arg(floor ? floor->name : f.floorId)
                         .arg(f.maps.size())
                         .arg(f.observations)
                         .arg(f.rmsResidualM, 0, 'f', 3)
                         .arg(f.maxResidualM, 0, 'f', 3)
                         .arg(f.maxResidualRad * 180 / std::numbers::pi, 0, 'f', 2);
            for (const AlignedMap& m : f.maps)
                out() << QStringLiteral("  %1 x %2 m, y %3 m, θ %4°, %5 shared tag(s)%6\n")
                             .arg(m.mapId, -14)
                             .arg(m.placement.x, 8, 'f', 3)
                             .arg(m.placement.y, 8, 'f', 3)
                             .arg(m.placement.theta * 180 / std::numbers::pi, 7, 'f', 2)
                             .arg(m.sharedTags)
                             .arg(m.flagged ? QStringLiteral(" — not linked, laid out beside the others")
                                            : QString());
        }
        for (const Problem& p : result.problems)
            out() << p.toString(loaded->project) << '\n';
    }
    if (!parser.isSet(save))
        return Success;

    Document document(std::move(loaded->project), path);
    const int changed = applyAlignment(document, result);
    if (changed == 0) {
        (parser.isSet(json) ? err() : out()) << "placements unchanged; nothing saved\n";
        return Success;
    }
    if (Status s = writeProjectFile(path, document.project())) {
        printError("align", *s);
        return exitCodeFor(*s);
    }
    (parser.isSet(json) ? err() : out()) << "saved " << changed << " placement(s) to " << path << '\n';
    return Success;
}

} // namespace waymark::cli
