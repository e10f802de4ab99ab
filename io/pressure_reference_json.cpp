#include "pressure_reference_json.h"

namespace waymark {

namespace {
constexpr const char* kKey = "pressure_reference";
}

std::optional<PressureReference> readPressureReference(const QJsonObject& root, JsonFields& fields) {
    const QJsonValue value = root.value(QLatin1String(kKey));
    if (value.isUndefined() || value.isNull())
        return std::nullopt;
    const QJsonObject object = fields.object(kKey);
    if (fields.failed())
        return std::nullopt;
    QString error;
    JsonFields f(object, fields.fieldPath(kKey), &error);
    PressureReference r;
    r.name = f.optionalString("name");
    r.baselineHpa = f.number("baseline_hpa");
    r.recordedAt = f.optionalString("recorded_at");
    if (!f.failed() && !(r.baselineHpa >= 300 && r.baselineHpa <= 1100))
        f.fail(QStringLiteral("baseline_hpa: %1 is not an air pressure in hPa").arg(r.baselineHpa));
    if (!error.isEmpty()) {
        fields.fail(error);
        return std::nullopt;
    }
    return r;
}

QJsonObject pressureReferenceToJson(const PressureReference& reference) {
    QJsonObject o{{QStringLiteral("baseline_hpa"), reference.baselineHpa}};
    if (!reference.name.isEmpty())
        o.insert(QStringLiteral("name"), reference.name);
    if (!reference.recordedAt.isEmpty())
        o.insert(QStringLiteral("recorded_at"), reference.recordedAt);
    return o;
}

} // namespace waymark
