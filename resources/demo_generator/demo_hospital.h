#pragma once

#include "model/geometry.h"
#include "model/result.h"

#include <QString>

#include <utility>
#include <vector>

namespace waymark::demo {

/// Writes the demo project `bispebjerg.waymark` and its maps (`maps/<id>.yaml` + `.pgm`) into `dir`.
/// Deterministic: the same files, byte for byte, on every run.
Status writeDemoHospital(const QString& dir);

/// The true pose of each local map's frame in the building frame (shared by both storeys), which the
/// maps themselves do not record: what alignment from shared tags should recover.
std::vector<std::pair<QString, Pose2D>> demoMapFrames();

} // namespace waymark::demo
