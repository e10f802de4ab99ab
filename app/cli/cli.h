#pragma once

#include <QString>
#include <QStringList>
#include <QTextStream>

#include <vector>

namespace waymark::cli {

/// Exit codes of every command.
enum ExitCode : int {
    Success = 0,
    Failed = 1,    ///< the input is bad or the check failed
    UsageOrIo = 2, ///< wrong arguments, or a file could not be read or written
};

/// One `waymark <name> ...` command. `run` gets the arguments after the command name.
struct Command {
    const char* name;
    const char* summary;
    int (*run)(const QStringList& args);
};

/// Every command, in the order `waymark --help` lists them.
const std::vector<Command>& commands();
const Command* findCommand(const QString& name);

/// True when the arguments ask for the command line rather than the window.
bool wantsCommandLine(const QStringList& arguments);
/// Runs `waymark <arguments...>` (arguments[0] is the program).
int run(const QStringList& arguments);

QTextStream& out();
QTextStream& err();

} // namespace waymark::cli
