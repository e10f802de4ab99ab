#pragma once

#include "model/result.h"

#include <QJsonObject>
#include <QJsonValue>
#include <QString>
#include <QStringList>

#include <QHash>

#include <memory>
#include <optional>
#include <vector>

namespace waymark {

/// Where a JSON value broke its schema: "agvPosition.mapId: expected a string".
struct SchemaViolation {
    QString path; ///< dotted path to the value, "errors[2].errorLevel"; empty for the document itself
    QString message;
    QString toString() const { return path.isEmpty() ? message : path + QStringLiteral(": ") + message; }
};

/// A validator for the part of JSON Schema the VDA 5050 schemas use: type (incl. lists of types),
/// properties, required, items (one schema for every item), enum, minimum, maximum, format date-time
/// (RFC 3339), and $ref within the schema (JSON pointers, chains of references followed; a reference
/// stands for its target alone, as in draft 7). Unknown extra properties are allowed, as the schemas
/// allow them. The official JSON-Schema-Test-Suite's cases for these keywords pass (tests/live).
/// The schema is compiled once into a tree of nodes ($refs resolved), so that validating a message
/// looks nothing up by name but the message's own keys: thousands of messages a second pass through it.
class JsonSchema {
public:
    static Result<JsonSchema> parse(const QByteArray& text, const QString& name);

    /// The first violation found, or nullopt when the value conforms.
    std::optional<SchemaViolation> validate(const QJsonValue& value) const;

private:
    struct Node;
    /// The node index of `schema`, following its $ref chain; unresolvable references go to `problems`.
    int compile(const QJsonObject& schema, QHash<QString, int>& refs, QStringList& problems);
    int compileResolved(const QJsonObject& schema, QHash<QString, int>& refs, QStringList& problems,
                        const QStringList& chain);
    /// The violation's path is relative to `value` (built on the way back up, only for a violation).
    std::optional<SchemaViolation> check(int node, const QJsonValue& value) const;

    QJsonObject m_root;
    std::shared_ptr<std::vector<Node>> m_nodes;
};

} // namespace waymark
