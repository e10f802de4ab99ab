#include "json_fields.h"

#include <cmath>

namespace waymark {

JsonFields::JsonFields(const QJsonObject& object, QString path, QString* firstError)
    : m_object(object)
    , m_path(std::move(path))
    , m_error(firstError) {}

QString JsonFields::fieldPath(const char* key) const {
    return m_path.isEmpty() ? QString::fromLatin1(key) : m_path + QLatin1Char('.') + QLatin1String(key);
}

bool JsonFields::present(const char* key) const {
    return m_object.contains(QLatin1String(key)) && !m_object.value(QLatin1String(key)).isNull();
}

void JsonFields::typeError(const char* key, const char* expected) {
    if (failed())
        return;
    *m_error = present(key)
                   ? QStringLiteral("%1: expected %2").arg(fieldPath(key), QLatin1String(expected))
                   : QStringLiteral("%1: missing (expected %2)").arg(fieldPath(key), QLatin1String(expected));
}

void JsonFields::fail(const QString& message) {
    if (!failed())
        *m_error = m_path.isEmpty() ? message : QStringLiteral("%1: %2").arg(m_path, message);
}

QString JsonFields::string(const char* key) {
    const QJsonValue v = m_object.value(QLatin1String(key));
    if (!v.isString()) {
        typeError(key, "a string");
        return {};
    }
    return v.toString();
}

QString JsonFields::optionalString(const char* key, const QString& fallback) {
    return present(key) ? string(key) : fallback;
}

double JsonFields::number(const char* key) {
    const QJsonValue v = m_object.value(QLatin1String(key));
    if (!v.isDouble() || !std::isfinite(v.toDouble())) {
        typeError(key, "a number");
        return 0.0;
    }
    return v.toDouble();
}

std::optional<double> JsonFields::optionalNumber(const char* key) {
    if (!present(key))
        return std::nullopt;
    return number(key);
}

int JsonFields::integer(const char* key) {
    const QJsonValue v = m_object.value(QLatin1String(key));
    const double d = v.toDouble();
    if (!v.isDouble() || d != std::floor(d) || std::abs(d) > 2147483647.0) {
        typeError(key, "a whole number");
        return 0;
    }
    return int(d);
}

std::optional<int> JsonFields::optionalInteger(const char* key) {
    if (!present(key))
        return std::nullopt;
    return integer(key);
}

bool JsonFields::boolean(const char* key, bool fallback) {
    if (!present(key))
        return fallback;
    const QJsonValue v = m_object.value(QLatin1String(key));
    if (!v.isBool()) {
        typeError(key, "true or false");
        return fallback;
    }
    return v.toBool();
}

Pose2D JsonFields::pose(const char* key) {
    const QJsonValue v = m_object.value(QLatin1String(key));
    const QJsonArray a = v.toArray();
    if (!v.isArray() || a.size() != 3 || !a[0].isDouble() || !a[1].isDouble() || !a[2].isDouble() ||
        !std::isfinite(a[0].toDouble()) || !std::isfinite(a[1].toDouble()) ||
        !std::isfinite(a[2].toDouble())) {
        typeError(key, "[x, y, theta] (three numbers)");
        return {};
    }
    return {a[0].toDouble(), a[1].toDouble(), normalizeAngle(a[2].toDouble())};
}

std::optional<Pose2D> JsonFields::optionalPose(const char* key) {
    if (!present(key))
        return std::nullopt;
    return pose(key);
}

QJsonArray JsonFields::array(const char* key) {
    const QJsonValue v = m_object.value(QLatin1String(key));
    if (!v.isArray()) {
        typeError(key, "a list");
        return {};
    }
    return v.toArray();
}

QJsonArray JsonFields::optionalArray(const char* key) {
    return present(key) ? array(key) : QJsonArray();
}

QJsonObject JsonFields::object(const char* key) {
    const QJsonValue v = m_object.value(QLatin1String(key));
    if (!v.isObject()) {
        typeError(key, "an object");
        return {};
    }
    return v.toObject();
}

QJsonArray poseToJson(const Pose2D& pose) {
    return QJsonArray{pose.x, pose.y, pose.theta};
}

} // namespace waymark
