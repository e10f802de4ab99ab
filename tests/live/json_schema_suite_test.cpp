// The official JSON-Schema-Test-Suite (Debian's json-schema-test-suite, draft 7 -- the newest draft it
// ships, and the semantics the validator follows for $ref) for the keywords JsonSchema supports: every
// test group whose schema uses nothing else is run, every other group is listed as skipped.
#include "io/live/json_schema.h"

#include "support/test_files.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSet>

#include <gtest/gtest.h>

using namespace waymark;

namespace {

const QString kSuite = QStringLiteral("/usr/share/json-schema-test-suite/tests/draft7/");

// The keyword files of the validator's subset.
const char* const kFiles[] = {
    "type.json",    "properties.json", "required.json", "items.json",       "enum.json",
    "minimum.json", "maximum.json",    "ref.json",      "definitions.json", "optional/format/date-time.json"};

// Every keyword of draft 7 (json-schema-validation and core), so that a name outside it is known to be
// no keyword at all.
const QSet<QString> kDraft7Keywords = {QStringLiteral("$id"),
                                       QStringLiteral("$schema"),
                                       QStringLiteral("$ref"),
                                       QStringLiteral("$comment"),
                                       QStringLiteral("type"),
                                       QStringLiteral("enum"),
                                       QStringLiteral("const"),
                                       QStringLiteral("multipleOf"),
                                       QStringLiteral("maximum"),
                                       QStringLiteral("exclusiveMaximum"),
                                       QStringLiteral("minimum"),
                                       QStringLiteral("exclusiveMinimum"),
                                       QStringLiteral("maxLength"),
                                       QStringLiteral("minLength"),
                                       QStringLiteral("pattern"),
                                       QStringLiteral("items"),
                                       QStringLiteral("additionalItems"),
                                       QStringLiteral("maxItems"),
                                       QStringLiteral("minItems"),
                                       QStringLiteral("uniqueItems"),
                                       QStringLiteral("contains"),
                                       QStringLiteral("maxProperties"),
                                       QStringLiteral("minProperties"),
                                       QStringLiteral("required"),
                                       QStringLiteral("properties"),
                                       QStringLiteral("patternProperties"),
                                       QStringLiteral("additionalProperties"),
                                       QStringLiteral("dependencies"),
                                       QStringLiteral("propertyNames"),
                                       QStringLiteral("if"),
                                       QStringLiteral("then"),
                                       QStringLiteral("else"),
                                       QStringLiteral("allOf"),
                                       QStringLiteral("anyOf"),
                                       QStringLiteral("oneOf"),
                                       QStringLiteral("not"),
                                       QStringLiteral("format"),
                                       QStringLiteral("contentMediaType"),
                                       QStringLiteral("contentEncoding"),
                                       QStringLiteral("definitions"),
                                       QStringLiteral("title"),
                                       QStringLiteral("description"),
                                       QStringLiteral("default"),
                                       QStringLiteral("readOnly"),
                                       QStringLiteral("examples")};

/// Why the schema uses something outside the supported keywords, or empty when it does not.
QString unsupported(const QJsonValue& schema) {
    if (!schema.isObject())
        return QStringLiteral("a boolean schema");
    static const QSet<QString> annotations = {QStringLiteral("title"),   QStringLiteral("description"),
                                              QStringLiteral("default"), QStringLiteral("$comment"),
                                              QStringLiteral("$schema"), QStringLiteral("examples")};
    static const QSet<QString> plain = {QStringLiteral("type"), QStringLiteral("required"),
                                        QStringLiteral("enum"), QStringLiteral("minimum"),
                                        QStringLiteral("maximum")};
    const QJsonObject o = schema.toObject();
    for (auto it = o.begin(); it != o.end(); ++it) {
        const QString& key = it.key();
        if (annotations.contains(key) || plain.contains(key))
            continue;
        if (key == QLatin1String("format") && it.value().toString() == QLatin1String("date-time"))
            continue;
        if (key == QLatin1String("$ref") && it.value().toString().startsWith(QLatin1Char('#')))
            continue;
        if (key == QLatin1String("items") && it.value().isObject()) {
            if (QString why = unsupported(it.value()); !why.isEmpty())
                return why;
            continue;
        }
        if (key == QLatin1String("properties") || key == QLatin1String("definitions")) {
            const QJsonObject children = it.value().toObject();
            for (auto c = children.begin(); c != children.end(); ++c)
                if (QString why = unsupported(c.value()); !why.isEmpty())
                    return why;
            continue;
        }
        if (kDraft7Keywords.contains(key))
            return QStringLiteral("keyword %1").arg(key);
        // Not a keyword: ignored by validators, but it may hold the target of a $ref.
        if (it.value().isObject())
            if (QString why = unsupported(it.value()); !why.isEmpty())
                return why;
    }
    return {};
}

} // namespace

TEST(JsonSchemaSuite, SupportedKeywordsPassTheOfficialTestSuite) {
    ASSERT_TRUE(QDir(kSuite).exists()) << "install Debian's json-schema-test-suite (scripts/setup)";
    int groups = 0, cases = 0;
    QStringList skipped, ran;
    for (const char* file : kFiles) {
        const QString path = kSuite + QLatin1String(file);
        const QJsonDocument doc = QJsonDocument::fromJson(test::readFile(path));
        ASSERT_TRUE(doc.isArray()) << path.toStdString();
        for (const QJsonValue& g : doc.array()) {
            const QJsonObject group = g.toObject();
            const QString name = QLatin1String(file) + QStringLiteral(": ") +
                                 group.value(QStringLiteral("description")).toString();
            const QJsonValue schemaValue = group.value(QStringLiteral("schema"));
            if (const QString why = unsupported(schemaValue); !why.isEmpty()) {
                skipped << name + QStringLiteral(" (") + why + QLatin1Char(')');
                continue;
            }
            auto schema = JsonSchema::parse(QJsonDocument(schemaValue.toObject()).toJson(), name);
            ASSERT_TRUE(schema) << schema.error().toString().toStdString();
            ++groups;
            ran << name;
            for (const QJsonValue& t : group.value(QStringLiteral("tests")).toArray()) {
                const QJsonObject test = t.toObject();
                const bool valid = test.value(QStringLiteral("valid")).toBool();
                const auto violation = schema.value().validate(test.value(QStringLiteral("data")));
                EXPECT_EQ(!violation, valid)
                    << name.toStdString() << ": "
                    << test.value(QStringLiteral("description")).toString().toStdString()
                    << (violation ? ": " + violation->toString().toStdString() : std::string());
                ++cases;
            }
        }
    }
    std::cout << "ran " << groups << " groups (" << cases << " cases); skipped " << skipped.size() << ":\n  "
              << skipped.join(QStringLiteral("\n  ")).toStdString() << '\n';
    // The audit's case, and enough of the suite that skipping cannot hide a keyword.
    EXPECT_TRUE(ran.contains(QStringLiteral("ref.json: nested refs")));
    EXPECT_TRUE(ran.contains(QStringLiteral("ref.json: escaped pointer ref")));
    EXPECT_GE(groups, 23);
    EXPECT_GE(cases, 110);
}

TEST(JsonSchemaSuite, ReferencesThatLeadNowhereAreRefused) {
    for (const char* text :
         {R"({"$ref": "#/definitions/missing", "definitions": {}})",
          R"({"definitions": {"a": {"$ref": "#/definitions/b"}, "b": {"$ref": "#/definitions/a"}},
                                 "properties": {"x": {"$ref": "#/definitions/a"}}})",
          R"({"properties": {"x": {"$ref": "http://example.com/schema"}}})"}) {
        auto schema = JsonSchema::parse(QByteArray(text), QStringLiteral("s.json"));
        ASSERT_FALSE(schema) << text;
        EXPECT_TRUE(schema.error().message.contains(QStringLiteral("$ref")))
            << schema.error().toString().toStdString();
    }
}
