#pragma once

#include "model/result.h"

#include <QJsonObject>
#include <QJsonValue>
#include <QString>

#include <optional>

namespace waymark {

/// Where a JSON value broke its schema: "agvPosition.mapId: expected a string".
struct SchemaViolation {
    QString path; ///< dotted path to the value, "errors[2].errorLevel"; empty for the document itself
    QString message;
    QString toString() const { return path.isEmpty() ? message : path + QStringLiteral(": ") + message; }
};

/// A validator for the part of JSON Schema (draft 2020-12) the VDA 5050 schemas use: type (incl. lists
/// of types), properties, required, items, enum, minimum, maximum, format date-time, and $ref into
/// the schema's own definitions. Unknown extra properties are allowed, as the schemas allow them.
class JsonSchema {
public:
    static Result<JsonSchema> parse(const QByteArray& text, const QString& name);

    /// The first violation found, or nullopt when the value conforms.
    std::optional<SchemaViolation> validate(const QJsonValue& value) const;

private:
    std::optional<SchemaViolation> check(const QJsonObject& schema, const QJsonValue& value,
                                         const QString& path) const;
    QJsonObject resolve(const QJsonObject& schema) const;

    QJsonObject m_root;
};

} // namespace waymark
