#include "vda5050_schemas.h"

#include <QHash>

#include <mutex>

namespace waymark {

namespace {

const std::pair<Vda5050Topic, const char*> kTopics[] = {{Vda5050Topic::Connection, "connection"},
                                                        {Vda5050Topic::State, "state"},
                                                        {Vda5050Topic::Visualization, "visualization"},
                                                        {Vda5050Topic::Order, "order"},
                                                        {Vda5050Topic::InstantActions, "instantActions"}};

/// Parsed once, on first use, from the compiled-in texts; read-only afterwards (safe across threads).
const QHash<QString, JsonSchema>& schemas() {
    static QHash<QString, JsonSchema> table;
    static std::once_flag once;
    std::call_once(once, [] {
        for (int i = 0; i < detail::kVda5050SchemaCount; ++i) {
            const auto& s = detail::kVda5050Schemas[i];
            auto parsed = JsonSchema::parse(QByteArray(s.text), QString::fromLatin1(s.topic));
            if (parsed)
                table.insert(QString::fromLatin1(s.version) + QLatin1Char('/') + QString::fromLatin1(s.topic),
                             std::move(parsed).value());
        }
    });
    return table;
}

} // namespace

QString toString(Vda5050Topic topic) {
    for (const auto& [t, name] : kTopics)
        if (t == topic)
            return QString::fromLatin1(name);
    return {};
}

std::optional<Vda5050Topic> vda5050TopicFromString(const QString& text) {
    for (const auto& [t, name] : kTopics)
        if (text == QLatin1String(name))
            return t;
    return std::nullopt;
}

QString vda5050SchemaVersion(const QString& version) {
    const QStringList parts = version.split(QLatin1Char('.'));
    if (parts.size() < 2 || parts[0] != QLatin1String("2"))
        return {};
    bool ok = false;
    const int minor = parts[1].toInt(&ok);
    if (!ok || minor < 0)
        return {};
    return minor == 0 ? QStringLiteral("2.0.0") : QStringLiteral("2.1.0");
}

const JsonSchema* vda5050Schema(Vda5050Topic topic, const QString& version) {
    const QString schemaVersion = vda5050SchemaVersion(version);
    if (schemaVersion.isEmpty())
        return nullptr;
    const auto& table = schemas();
    auto it = table.find(schemaVersion + QLatin1Char('/') + toString(topic));
    if (it == table.end() &&
        schemaVersion == QLatin1String("2.0.0")) // no 2.0.0 order schema ships: use 2.1.0's
        it = table.find(QStringLiteral("2.1.0/") + toString(topic));
    return it == table.end() ? nullptr : &it.value();
}

} // namespace waymark
