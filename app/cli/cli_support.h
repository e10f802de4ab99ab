#pragma once

#include "io/pressure_log.h"
#include "model/project.h"
#include "model/result.h"

#include <QCommandLineParser>
#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace waymark::cli {

/// Parses a command's arguments. Prints help for --help, and the problem for bad usage. Returns the exit
/// code to stop with, or nullopt to go on. A negative `positionalCount` accepts any number.
std::optional<int> parseArguments(QCommandLineParser& parser, const char* command, const QString& description,
                                  const QStringList& args, int positionalCount);

/// Prints an error on stderr as "waymark <command>: <error>".
void printError(const char* command, const Error& error);

/// The exit code for an error reading a file: 2 when it could not be opened at all, 1 when its content is
/// bad.
int exitCodeFor(const Error& error);

/// A project read from disk with its maps loaded; map load failures are kept, not fatal.
struct LoadedProject {
    Project project;
    std::vector<Error> mapErrors;
};
/// Reads a project file for a command; prints the error and sets `exitCode` when it cannot be read.
std::optional<LoadedProject> loadProject(const char* command, const QString& path, int& exitCode);

/// Reads a pressure log for a command, printing its notes (repairs, the clock used) as warnings; prints the
/// error and sets `exitCode` when it cannot be read.
std::optional<PressureLog> readPressureLogFor(const char* command, const QString& path, int& exitCode);

} // namespace waymark::cli
