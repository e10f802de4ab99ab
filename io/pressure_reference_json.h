#pragma once

#include "json_fields.h"

#include "model/pressure_reference.h"

#include <QJsonObject>

#include <optional>

namespace waymark {

/// The project file's optional top-level "pressure_reference" object:
/// {"name": "...", "baseline_hpa": 1009.87, "recorded_at": "2026-12-13T08:00:00Z"}.
/// Absent or null: nullopt. A malformed one is reported through `fields` with its field path.
std::optional<PressureReference> readPressureReference(const QJsonObject& root, JsonFields& fields);
QJsonObject pressureReferenceToJson(const PressureReference& reference);

} // namespace waymark
