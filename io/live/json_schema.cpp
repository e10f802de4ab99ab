#include "json_schema.h"

#include <QDateTime>
#include <QJsonArray>
#include <QJsonDocument>

#include <algorithm>
#include <cmath>

namespace waymark {

namespace {

/// `inner` (a path relative to a child) as a path relative to its parent, reached by `step`: "errors[2]"
/// then ".errorLevel" makes "errors[2].errorLevel".
QString prefixed(const QString& step, const QString& inner) {
    if (inner.isEmpty())
        return step;
    return inner.startsWith(QLatin1Char('[')) ? step + inner : step + QLatin1Char('.') + inner;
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

struct JsonSchema::Node {
    QJsonValue type; ///< as written: a string, a list of them, or undefined
    QStringList types;
    bool hasEnum = false;
    QJsonArray enumValues;
    std::optional<double> minimum;
    std::optional<double> maximum;
    bool dateTime = false;
    QStringList required;
    QHash<QString, int> properties;
    int items = -1;
};

Result<JsonSchema> JsonSchema::parse(const QByteArray& text, const QString& name) {
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(text, &error);
    if (error.error != QJsonParseError::NoError || !doc.isObject())
        return Error{name, {}, QStringLiteral("not a JSON schema: %1").arg(error.errorString()), {}};
    JsonSchema schema;
    schema.m_root = doc.object();
    schema.m_nodes = std::make_shared<std::vector<Node>>();
    QHash<QString, int> refs;
    schema.compile(schema.m_root, refs);
    return schema;
}

int JsonSchema::compile(const QJsonObject& schema, QHash<QString, int>& refs) {
    // Only local references are used: "#/definitions/name". A reference stands for its target alone, and
    // the target's own $ref is not followed again.
    const QString ref = schema.value(QStringLiteral("$ref")).toString();
    if (ref.isEmpty() || !ref.startsWith(QStringLiteral("#/")))
        return compileResolved(schema, refs);
    if (const auto it = refs.constFind(ref); it != refs.constEnd())
        return *it;
    QJsonValue target = m_root;
    for (const QString& part : ref.mid(2).split(QLatin1Char('/')))
        target = target.toObject().value(part);
    return compileResolved(target.toObject(), refs, ref);
}

int JsonSchema::compileResolved(const QJsonObject& schema, QHash<QString, int>& refs, const QString& ref) {
    const int index = int(m_nodes->size());
    m_nodes->emplace_back();
    if (!ref.isEmpty())
        refs.insert(ref, index); // before the children: a definition may refer to itself
    Node n;
    n.type = schema.value(QStringLiteral("type"));
    if (n.type.isString())
        n.types << n.type.toString();
    for (const QJsonValue& t : n.type.toArray())
        n.types << t.toString();
    const QJsonValue allowed = schema.value(QStringLiteral("enum"));
    n.hasEnum = allowed.isArray();
    n.enumValues = allowed.toArray();
    if (const QJsonValue min = schema.value(QStringLiteral("minimum")); min.isDouble())
        n.minimum = min.toDouble();
    if (const QJsonValue max = schema.value(QStringLiteral("maximum")); max.isDouble())
        n.maximum = max.toDouble();
    n.dateTime = schema.value(QStringLiteral("format")).toString() == QLatin1String("date-time");
    for (const QJsonValue& key : schema.value(QStringLiteral("required")).toArray())
        n.required << key.toString();
    const QJsonObject properties = schema.value(QStringLiteral("properties")).toObject();
    for (auto it = properties.begin(); it != properties.end(); ++it)
        if (it.value().isObject())
            n.properties.insert(it.key(), compile(it.value().toObject(), refs));
    if (const QJsonValue items = schema.value(QStringLiteral("items")); items.isObject())
        n.items = compile(items.toObject(), refs);
    (*m_nodes)[std::size_t(index)] = std::move(n);
    return index;
}

std::optional<SchemaViolation> JsonSchema::validate(const QJsonValue& value) const {
    if (!m_nodes || m_nodes->empty())
        return std::nullopt;
    return check(0, value);
}

std::optional<SchemaViolation> JsonSchema::check(int index, const QJsonValue& value) const {
    const Node& n = (*m_nodes)[std::size_t(index)];
    if (n.type.isString() && !hasType(value, n.types.front()))
        return SchemaViolation{{},
                               QStringLiteral("expected %1, found %2").arg(n.types.front(), describe(value))};
    if (n.type.isArray() &&
        std::none_of(n.types.begin(), n.types.end(), [&](const QString& t) { return hasType(value, t); }))
        return SchemaViolation{
            {},
            QStringLiteral("expected one of %1, found %2")
                .arg(QString::fromUtf8(QJsonDocument(n.type.toArray()).toJson(QJsonDocument::Compact)),
                     describe(value))};
    if (n.hasEnum && !n.enumValues.contains(value)) {
        QStringList names;
        for (const QJsonValue& a : n.enumValues)
            names << a.toString();
        return SchemaViolation{
            {}, QStringLiteral("%1 is not one of %2").arg(describe(value), names.join(QStringLiteral(", ")))};
    }
    if (value.isDouble()) {
        const double d = value.toDouble();
        if (n.minimum && d < *n.minimum)
            return SchemaViolation{{}, QStringLiteral("%1 is below the minimum %2").arg(d).arg(*n.minimum)};
        if (n.maximum && d > *n.maximum)
            return SchemaViolation{{}, QStringLiteral("%1 is above the maximum %2").arg(d).arg(*n.maximum)};
    }
    if (n.dateTime && value.isString() &&
        !QDateTime::fromString(value.toString(), Qt::ISODateWithMs).isValid())
        return SchemaViolation{{},
                               QStringLiteral("%1 is not an ISO 8601 date and time").arg(describe(value))};
    if (value.isObject()) {
        const QJsonObject object = value.toObject();
        for (const QString& key : n.required)
            if (!object.contains(key))
                return SchemaViolation{key, QStringLiteral("missing (required)")};
        if (!n.properties.isEmpty())
            for (auto it = object.begin(); it != object.end(); ++it)
                if (const auto sub = n.properties.constFind(it.key()); sub != n.properties.constEnd())
                    if (auto v = check(*sub, it.value())) {
                        v->path = prefixed(it.key(), v->path);
                        return v;
                    }
    }
    if (value.isArray() && n.items >= 0) {
        const QJsonArray array = value.toArray();
        for (int i = 0; i < array.size(); ++i)
            if (auto v = check(n.items, array.at(i))) {
                v->path = prefixed(QStringLiteral("[%1]").arg(i), v->path);
                return v;
            }
    }
    return std::nullopt;
}

} // namespace waymark
