#include "json_schema.h"

#include <QDateTime>
#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>

namespace waymark {

namespace {

QString child(const QString& path, const QString& key) {
    return path.isEmpty() ? key : path + QLatin1Char('.') + key;
}

bool hasType(const QJsonValue& v, const QString& type) {
    if (type == QLatin1String("object"))
        return v.isObject();
    if (type == QLatin1String("array"))
        return v.isArray();
    if (type == QLatin1String("string"))
        return v.isString();
    if (type == QLatin1String("boolean"))
        return v.isBool();
    if (type == QLatin1String("null"))
        return v.isNull();
    if (type == QLatin1String("number"))
        return v.isDouble() && std::isfinite(v.toDouble());
    if (type == QLatin1String("integer"))
        return v.isDouble() && std::isfinite(v.toDouble()) && v.toDouble() == std::floor(v.toDouble());
    return true; // a type this subset does not know constrains nothing
}

QString describe(const QJsonValue& v) {
    switch (v.type()) {
    case QJsonValue::Null:
        return QStringLiteral("null");
    case QJsonValue::Bool:
        return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    case QJsonValue::Double:
        return QString::number(v.toDouble());
    case QJsonValue::String:
        return QStringLiteral("\"%1\"").arg(v.toString().left(40));
    case QJsonValue::Array:
        return QStringLiteral("a list");
    case QJsonValue::Object:
        return QStringLiteral("an object");
    case QJsonValue::Undefined:
        break;
    }
    return QStringLiteral("nothing");
}

} // namespace

Result<JsonSchema> JsonSchema::parse(const QByteArray& text, const QString& name) {
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(text, &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject())
        return Error{name, {}, QStringLiteral("not a JSON schema: %1").arg(error.errorString()), {}};
    JsonSchema schema;
    schema.m_root = doc.object();
    return schema;
}

std::optional<SchemaViolation> JsonSchema::validate(const QJsonValue& value) const {
    return check(m_root, value, {});
}

QJsonObject JsonSchema::resolve(const QJsonObject& schema) const {
    // Only local references are used: "#/definitions/name".
    const QString ref = schema.value(QStringLiteral("$ref")).toString();
    if (ref.isEmpty() || !ref.startsWith(QStringLiteral("#/")))
        return schema;
    QJsonValue target = m_root;
    for (const QString& part : ref.mid(2).split(QLatin1Char('/')))
        target = target.toObject().value(part);
    return target.toObject();
}

std::optional<SchemaViolation> JsonSchema::check(const QJsonObject& rawSchema, const QJsonValue& value,
                                                 const QString& path) const {
    const QJsonObject schema = resolve(rawSchema);
    const QJsonValue type = schema.value(QStringLiteral("type"));
    if (type.isString() && !hasType(value, type.toString()))
        return SchemaViolation{path,
                               QStringLiteral("expected %1, found %2").arg(type.toString(), describe(value))};
    if (type.isArray()) {
        bool any = false;
        for (const QJsonValue& t : type.toArray())
            any = any || hasType(value, t.toString());
        if (!any)
            return SchemaViolation{
                path,
                QStringLiteral("expected one of %1, found %2")
                    .arg(QString::fromUtf8(QJsonDocument(type.toArray()).toJson(QJsonDocument::Compact)),
                         describe(value))};
    }
    if (const QJsonValue allowed = schema.value(QStringLiteral("enum"));
        allowed.isArray() && !allowed.toArray().contains(value)) {
        QStringList names;
        for (const QJsonValue& a : allowed.toArray())
            names << a.toString();
        return SchemaViolation{
            path,
            QStringLiteral("%1 is not one of %2").arg(describe(value), names.join(QStringLiteral(", ")))};
    }
    if (value.isDouble()) {
        const double d = value.toDouble();
        if (const QJsonValue min = schema.value(QStringLiteral("minimum"));
            min.isDouble() && d < min.toDouble())
            return SchemaViolation{path,
                                   QStringLiteral("%1 is below the minimum %2").arg(d).arg(min.toDouble())};
        if (const QJsonValue max = schema.value(QStringLiteral("maximum"));
            max.isDouble() && d > max.toDouble())
            return SchemaViolation{path,
                                   QStringLiteral("%1 is above the maximum %2").arg(d).arg(max.toDouble())};
    }
    if (value.isString() && schema.value(QStringLiteral("format")).toString() == QLatin1String("date-time") &&
        !QDateTime::fromString(value.toString(), Qt::ISODateWithMs).isValid())
        return SchemaViolation{path,
                               QStringLiteral("%1 is not an ISO 8601 date and time").arg(describe(value))};
    if (value.isObject()) {
        const QJsonObject object = value.toObject();
        for (const QJsonValue& key : schema.value(QStringLiteral("required")).toArray())
            if (!object.contains(key.toString()))
                return SchemaViolation{child(path, key.toString()), QStringLiteral("missing (required)")};
        const QJsonObject properties = schema.value(QStringLiteral("properties")).toObject();
        for (auto it = object.begin(); it != object.end(); ++it)
            if (const QJsonValue sub = properties.value(it.key()); sub.isObject())
                if (auto v = check(sub.toObject(), it.value(), child(path, it.key())))
                    return v;
    }
    if (value.isArray())
        if (const QJsonValue items = schema.value(QStringLiteral("items")); items.isObject()) {
            const QJsonArray array = value.toArray();
            for (int i = 0; i < array.size(); ++i)
                if (auto v = check(items.toObject(), array.at(i), QStringLiteral("%1[%2]").arg(path).arg(i)))
                    return v;
        }
    return std::nullopt;
}

} // namespace waymark
