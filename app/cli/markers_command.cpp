#include "commands.h"
#include "plate_report.h"

namespace waymark::cli {

// Ceiling markers share the doorplates command's options, layout, verification and PDF writing.
int runMarkers(const QStringList& args) {
    return runPlateCommand(args, true);
}

} // namespace waymark::cli
