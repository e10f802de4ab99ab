#include "json_schema.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QUrl>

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

int digits(const QString& s, qsizetype at, int count) {
    int value = 0;
    for (int i = 0; i < count; ++i) {
        const char16_t c = at + i < s.size() ? s.at(at + i).unicode() : u' ';
        if (c < u'0' || c > u'9')
            return -1;
        value = value * 10 + (c - u'0');
    }
    return value;
}

/// RFC 3339 §5.6 date-time, what JSON Schema's format "date-time" means:
/// YYYY-MM-DDTHH:MM:SS[.frac](Z|+HH:MM|-HH:MM), T and Z in either case, real calendar dates.
bool isRfc3339DateTime(const QString& s) {
    const int year = digits(s, 0, 4), month = digits(s, 5, 2), day = digits(s, 8, 2);
    const int hour = digits(s, 11, 2), minute = digits(s, 14, 2), second = digits(s, 17, 2);
    if (year < 0 || month < 1 || month > 12 || day < 1 || hour < 0 || hour > 23 || minute < 0 ||
        minute > 59 || second < 0 || second > 60 || s.at(4) != QLatin1Char('-') ||
        s.at(7) != QLatin1Char('-') || s.at(10).toUpper() != QLatin1Char('T') ||
        s.at(13) != QLatin1Char(':') || s.at(16) != QLatin1Char(':'))
        return false;
    const bool leap = (year % 4 == 0 && year % 100 != 0) || year % 400 == 0;
    const int monthDays[] = {31, leap ? 29 : 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
    if (day > monthDays[month - 1])
        return false;
    qsizetype i = 19;
    if (i < s.size() && s.at(i) == QLatin1Char('.')) {
        const qsizetype start = ++i;
        while (i < s.size() && digits(s, i, 1) >= 0)
            ++i;
        if (i == start)
            return false;
    }
    if (i + 1 == s.size() && s.at(i).toUpper() == QLatin1Char('Z'))
        return true;
    if (i + 6 != s.size() || (s.at(i) != QLatin1Char('+') && s.at(i) != QLatin1Char('-')) ||
        s.at(i + 3) != QLatin1Char(':'))
        return false;
    const int offsetHour = digits(s, i + 1, 2), offsetMinute = digits(s, i + 4, 2);
    return offsetHour >= 0 && offsetHour <= 23 && offsetMinute >= 0 && offsetMinute <= 59;
}

/// A JSON pointer's reference tokens (RFC 6901), from a URI fragment ("#/definitions/a~1b%25"):
/// percent-decoded, then ~1 -> '/', ~0 -> '~'.
QStringList pointerTokens(const QString& fragment) {
    const QString pointer = QUrl::fromPercentEncoding(fragment.toUtf8());
    if (pointer.isEmpty())
        return {};
    QStringList tokens = pointer.mid(1).split(QLatin1Char('/'));
    for (QString& t : tokens)
        t.replace(QStringLiteral("~1"), QStringLiteral("/"))
            .replace(QStringLiteral("~0"), QStringLiteral("~"));
    return tokens;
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
    QStringList problems;
    schema.compile(schema.m_root, refs, problems);
    if (!problems.isEmpty())
        return Error{name, {}, problems.front(), problems.mid(1)};
    return schema;
}

int JsonSchema::compile(const QJsonObject& schema, QHash<QString, int>& refs, QStringList& problems) {
    // Only references within the schema: "#" and JSON pointers "#/definitions/name". A reference stands
    // for its target alone (its sibling keywords are ignored, as in draft 7); a target that is itself a
    // reference is followed, to the end of the chain.
    QJsonObject target = schema;
    QStringList chain;
    for (QString ref = target.value(QStringLiteral("$ref")).toString(); !ref.isEmpty();
         ref = target.value(QStringLiteral("$ref")).toString()) {
        if (const auto it = refs.constFind(ref); it != refs.constEnd()) {
            for (const QString& r : chain)
                refs.insert(r, *it);
            return *it;
        }
        if (!ref.startsWith(QLatin1Char('#'))) {
            problems
                << QStringLiteral("$ref \"%1\": only references within the schema are supported").arg(ref);
            break;
        }
        if (chain.contains(ref)) {
            problems << QStringLiteral("$ref \"%1\" refers to itself through %2")
                            .arg(ref, chain.join(QStringLiteral(" -> ")));
            break;
        }
        chain << ref;
        QJsonValue resolved = m_root;
        for (const QString& token : pointerTokens(ref.mid(1))) {
            const QJsonObject object = resolved.toObject();
            if (!resolved.isObject() || !object.contains(token)) {
                resolved = QJsonValue::Undefined;
                break;
            }
            resolved = object.value(token);
        }
        if (!resolved.isObject()) {
            problems << QStringLiteral("$ref \"%1\" does not lead to a schema object").arg(ref);
            break;
        }
        target = resolved.toObject();
    }
    return compileResolved(target, refs, problems, chain);
}

int JsonSchema::compileResolved(const QJsonObject& schema, QHash<QString, int>& refs, QStringList& problems,
                                const QStringList& chain) {
    const int index = int(m_nodes->size());
    m_nodes->emplace_back();
    if (index == 0)
        refs.insert(QStringLiteral("#"), index);
    for (const QString& ref : chain)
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
            n.properties.insert(it.key(), compile(it.value().toObject(), refs, problems));
    if (const QJsonValue items = schema.value(QStringLiteral("items")); items.isObject())
        n.items = compile(items.toObject(), refs, problems);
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
    if (n.dateTime && value.isString() && !isRfc3339DateTime(value.toString()))
        return SchemaViolation{
            {},
            QStringLiteral(
                "%1 is not an ISO 8601 date and time as RFC 3339 has it (2025-03-01T12:00:00.000Z)")
                .arg(describe(value))};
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
