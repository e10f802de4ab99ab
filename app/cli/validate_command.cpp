#include "cli.h"
#include "cli_support.h"
#include "commands.h"

#include "model/project_validator.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace waymark::cli {

int runValidate(const QStringList& args) {
    QCommandLineParser parser;
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print the problems as JSON."));
    parser.addOption(json);
    parser.addPositionalArgument(QStringLiteral("project"),
                                 QStringLiteral("A Waymark project file (.waymark)."));
    if (auto code = parseArguments(
            parser, "validate",
            QStringLiteral("Checks a project: map files present and readable, ids unique, POI "
                           "names unique, every annotation inside its map, every switching node "
                           "placed, connectors joining floors. Exit 0 when valid (warnings "
                           "allowed), 1 when not."),
            args, 1))
        return *code;

    int exitCode = Success;
    auto loaded = loadProject("validate", parser.positionalArguments().first(), exitCode);
    if (!loaded)
        return exitCode;

    const std::vector<Problem> problems = validateProject(loaded->project);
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
    return errors == 0 ? Success : Failed;
}

} // namespace waymark::cli
