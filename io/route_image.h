#pragma once

#include "map_image_renderer.h"

#include "model/router.h"

#include <QImage>

namespace waymark {

/// The annotated map of a local leg (as `waymark export` draws it) with the leg's path on it, from a
/// hollow circle at its start to a filled one at its end. An empty image when the map has no grid.
QImage renderRouteLeg(const Project& project, const LocalMap& map, const RouteLeg& leg,
                      const MapImageOptions& options = {});

/// The colour of the drawn path.
QColor routeColor();

} // namespace waymark
