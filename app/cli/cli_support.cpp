#include "cli_support.h"

#include "cli.h"

#include "io/pressure_log.h"
#include "io/project_file.h"

#include <QFileInfo>

namespace waymark::cli {

std::optional<int> parseArguments(QCommandLineParser& parser, const char* command, const QString& description,
                                  const QStringList& args, int positionalCount) {
    parser.setApplicationDescription(description);
    const QCommandLineOption help({QStringLiteral("h"), QStringLiteral("help")},
                                  QStringLiteral("Show this help."));
    parser.addOption(help);
    if (!parser.parse(QStringList{QStringLiteral("waymark %1").arg(QLatin1String(command))} + args)) {
        err() << "waymark " << command << ": " << parser.errorText() << "\n(see waymark " << command
              << " --help)\n";
        return UsageOrIo;
    }
    if (parser.isSet(help)) {
        out() << parser.helpText();
        out() << "\nExit codes: 0 success, 1 the input is bad or the check failed, 2 usage or I/O error.\n";
        return Success;
    }
    if (positionalCount >= 0 && parser.positionalArguments().size() != positionalCount) {
        err() << "waymark " << command << ": expected " << positionalCount << " argument(s), got "
              << parser.positionalArguments().size() << "\n(see waymark " << command << " --help)\n";
        return UsageOrIo;
    }
    return std::nullopt;
}

void printError(const char* command, const Error& error) {
    err() << "waymark " << command << ": " << error.toString() << '\n';
}

int exitCodeFor(const Error& error) {
    return error.ioFailure ? UsageOrIo : Failed;
}

std::optional<LoadedProject> loadProject(const char* command, const QString& path, int& exitCode) {
    if (!QFileInfo(path).isFile()) {
        err() << "waymark " << command << ": " << path << ": no such file\n";
        exitCode = UsageOrIo;
        return std::nullopt;
    }
    auto project = readProjectFile(path);
    if (!project) {
        printError(command, project.error());
        exitCode = exitCodeFor(project.error());
        return std::nullopt;
    }
    LoadedProject loaded{std::move(project).value(), {}};
    loaded.mapErrors = loadProjectMaps(loaded.project, path);
    return loaded;
}

std::optional<PressureLog> readPressureLogFor(const char* command, const QString& path, int& exitCode) {
    if (!QFileInfo(path).isFile()) {
        err() << "waymark " << command << ": " << path << ": no such file\n";
        exitCode = UsageOrIo;
        return std::nullopt;
    }
    auto log = readPressureLog(path);
    if (!log) {
        printError(command, log.error());
        exitCode = exitCodeFor(log.error());
        return std::nullopt;
    }
    for (const QString& note : log.value().notes)
        err() << "waymark " << command << ": " << path << ": " << note << '\n';
    return std::move(log).value();
}

} // namespace waymark::cli
