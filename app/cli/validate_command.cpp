#include "cli.h"
#include "cli_support.h"
#include "commands.h"

#include "topology_options.h"

#include "model/project_validator.h"
#include "model/topology_builder.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSet>

namespace waymark::cli {

int runValidate(const QStringList& args) {
    QCommandLineParser parser;
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print the problems as JSON."));
    parser.addOption(json);
    const QCommandLineOption strict(
        QStringLiteral("strict"), QStringLiteral("Warnings fail too (exit 1): for CI checks of a project."));
    parser.addOption(strict);
    const TopologyOptions topologyOptions;
    topologyOptions.addTo(parser);
    parser.addPositionalArgument(QStringLiteral("project"),
                                 QStringLiteral("A Waymark project file (.waymark)."));
    if (auto code = parseArguments(
            parser, "validate",
            QStringLiteral("Checks a project: map files present and readable, ids unique, POI "
                           "names unique, every annotation inside its map, every switching node "
                           "placed, connectors joining floors; and the topology's problems (POIs "
                           "that no grid path joins, nodes a robot cannot stand on, maps nothing "
                           "joins), as the editor lists them. Exit 0 when valid (warnings allowed), 1 "
                           "when not."),
            args, 1))
        return *code;

    const auto rules = topologyOptions.read(parser, "validate");
    if (!rules)
        return UsageOrIo;
    int exitCode = Success;
    auto loaded = loadProject("validate", parser.positionalArguments().first(), exitCode);
    if (!loaded)
        return exitCode;

    std::vector<Problem> problems = validateProject(loaded->project);
    // Which nodes a grid path joins, not the paths themselves: the problems are those of the full
    // topology, in time linear in the POIs of a map rather than quadratic.
    const auto key = [](const Problem& p) {
        return QStringLiteral("%1|%2|%3|%4").arg(int(p.severity)).arg(int(p.kind)).arg(p.id, p.message);
    };
    QSet<QString> seen;
    for (const Problem& p : problems)
        seen.insert(key(p));
    for (const Problem& p : TopologyBuilder(rules->first, TopologyBuilder::LocalPaths::ReachabilityOnly)
                                .build(loaded->project)
                                .problems)
        if (!seen.contains(key(p))) {
            seen.insert(key(p));
            problems.push_back(p);
        }
    const std::size_t errors =
        loaded->mapErrors.size() +
        std::size_t(std::count_if(problems.begin(), problems.end(),
                                  [](const Problem& p) { return p.severity == Problem::Severity::Error; }));
    const std::size_t warnings = problems.size() + loaded->mapErrors.size() - errors;

    if (parser.isSet(json)) {
        QJsonArray list;
        for (const Error& e : loaded->mapErrors)
            list.append(QJsonObject{{QStringLiteral("severity"), QStringLiteral("error")},
                                    {QStringLiteral("kind"), QStringLiteral("file")},
                                    {QStringLiteral("message"), e.toString()}});
        for (const Problem& p : problems)
            list.append(QJsonObject{{QStringLiteral("severity"), p.severity == Problem::Severity::Error
                                                                     ? QStringLiteral("error")
                                                                     : QStringLiteral("warning")},
                                    {QStringLiteral("kind"), toString(p.kind)},
                                    {QStringLiteral("id"), p.id},
                                    {QStringLiteral("message"), p.toString(loaded->project)}});
        out() << QJsonDocument(QJsonObject{{QStringLiteral("valid"), errors == 0},
                                           {QStringLiteral("errors"), qint64(errors)},
                                           {QStringLiteral("warnings"), qint64(warnings)},
                                           {QStringLiteral("problems"), list}})
                     .toJson(QJsonDocument::Indented);
    } else {
        for (const Error& e : loaded->mapErrors)
            out() << "error: " << e.toString() << '\n';
        for (const Problem& p : problems)
            out() << p.toString(loaded->project) << '\n';
        const Project& project = loaded->project;
        out() << (errors == 0 ? "valid" : "not valid") << ": " << project.floors.size() << " floor(s), "
              << project.maps.size() << " map(s), " << project.pois.size() << " POI(s), "
              << project.switchingNodes.size() << " switching node(s), " << project.connectors.size()
              << " connector(s); " << errors << " error(s), " << warnings << " warning(s)\n";
    }
    return errors == 0 && (warnings == 0 || !parser.isSet(strict)) ? Success : Failed;
}

} // namespace waymark::cli
