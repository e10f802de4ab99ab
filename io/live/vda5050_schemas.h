#pragma once

#include "json_schema.h"

#include <QString>

namespace waymark {

enum class Vda5050Topic { Connection, State, Visualization, Order, InstantActions };

QString toString(Vda5050Topic topic);
std::optional<Vda5050Topic> vda5050TopicFromString(const QString& text);

/// The official VDA 5050 schema (compiled in from resources/vda5050) for a topic and the protocol
/// version a message declares: 2.0.x uses the 2.0.0 schemas, later 2.x the 2.1.0 ones. Null for
/// versions this build does not speak (1.x, 3.x) and topics without a schema in that version.
const JsonSchema* vda5050Schema(Vda5050Topic topic, const QString& version);

/// The schema version used for `version` ("2.0.0" or "2.1.0"), or empty when unsupported.
QString vda5050SchemaVersion(const QString& version);

namespace detail {
struct SchemaText {
    const char* version;
    const char* topic;
    const char* text;
};
/// The generated table of schema texts (build/io/vda5050_schema_texts.cpp).
extern const SchemaText kVda5050Schemas[];
extern const int kVda5050SchemaCount;
} // namespace detail

} // namespace waymark
