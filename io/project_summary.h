#pragma once

#include "model/project.h"

#include <QJsonObject>

namespace waymark {

/// The machine-readable summary `waymark export` writes: lists `floors`, `maps`, `pois`,
/// `switching_nodes` and `connectors`, poses in metres and radians in each map's frame.
QJsonObject projectSummary(const Project& project);

} // namespace waymark
