#pragma once

#include "model/router.h"

#include <QJsonObject>

namespace waymark {

/// What `waymark route --json` prints: `nodes` (id, name, kind poi|switching, map), `legs` (kind
/// local|connector, map — null on a connector —, connector, from, to, length_m, depart_s, duration_s, path
/// in the map's frame), `length_m`, `duration_s`, `departure` ("Mon 09:30"). Metres and seconds.
QJsonObject routeToJson(const Route& route);

} // namespace waymark
