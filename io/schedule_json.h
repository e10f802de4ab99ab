#pragma once

#include "json_fields.h"

#include "model/edge_cost_schedule.h"

#include <QJsonArray>

#include <vector>

namespace waymark {

/// Reads the project file's optional top-level `schedules` list:
/// `[{"id": "tunnel-rush", "name": "…", "windows": [{"days": ["mon", …, "fri"], "from": "09:00",
/// "to": "10:00", "multiplier": 3}]}]`. `days` defaults to every day; `to` may be "24:00". Problems are
/// recorded in `root` with their field path ("schedules[0].windows[1].from").
std::vector<EdgeCostSchedule> readSchedules(JsonFields& root);
QJsonArray schedulesToJson(const std::vector<EdgeCostSchedule>& schedules);

} // namespace waymark
