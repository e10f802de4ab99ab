#pragma once

#include "io/doorplate.h"
#include "io/doorplate_verifier.h"

#include <QCommandLineOption>
#include <QCommandLineParser>

#include <optional>
#include <vector>

namespace waymark::cli {

/// `waymark doorplates` (POIs) and `waymark markers` (switching nodes): one command with two faces.
int runPlateCommand(const QStringList& args, bool markers);

/// Prints the batch's warnings and template problems. Returns false when the template cannot be used.
bool reportBatch(const char* command, const DoorplateBatch& batch, const QString& templateName);

/// Verifies every printable plate and prints one line per plate: what it carries, the module size and
/// reading distances, and whether the code read back. Returns how many plates cannot be printed or failed.
int verifyAndReport(const char* command, std::vector<Doorplate>& plates, const VerifyOptions& options,
                    const QString& itemKind);

/// The resolution option shared by the commands: the printer's dot grid the code is drawn on.
QCommandLineOption dpiOption();
/// Reads --dpi (72 to 4800); prints the problem and returns nullopt when it is not a number in range.
std::optional<double> readDpi(const char* command, const QCommandLineParser& parser,
                              const QCommandLineOption& dpi);

} // namespace waymark::cli
