#pragma once

#include "model/result.h"

#include <QString>

namespace waymark::demo {

/// Writes the demo project `bispebjerg.waymark` and its maps (`maps/<id>.yaml` + `.pgm`) into `dir`.
/// Deterministic: the same files, byte for byte, on every run.
Status writeDemoHospital(const QString& dir);

} // namespace waymark::demo
