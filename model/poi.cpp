#include "poi.h"

#include <array>
#include <utility>

namespace waymark {

namespace {
constexpr std::array<std::pair<PoiCategory, const char*>, 10> kCategories{{
    {PoiCategory::Ward, "ward"},
    {PoiCategory::Office, "office"},
    {PoiCategory::Storage, "storage"},
    {PoiCategory::Lab, "lab"},
    {PoiCategory::ElevatorLobby, "elevator_lobby"},
    {PoiCategory::Charger, "charger"},
    {PoiCategory::Entrance, "entrance"},
    {PoiCategory::Reception, "reception"},
    {PoiCategory::WaitingArea, "waiting_area"},
    {PoiCategory::Other, "other"},
}};
} // namespace

QString toString(PoiCategory category) {
    for (const auto& [c, name] : kCategories)
        if (c == category)
            return QString::fromLatin1(name);
    return QStringLiteral("other");
}

std::optional<PoiCategory> poiCategoryFromString(const QString& text) {
    for (const auto& [c, name] : kCategories)
        if (text == QLatin1String(name))
            return c;
    return std::nullopt;
}

QStringList poiCategoryNames() {
    QStringList names;
    for (const auto& entry : kCategories)
        names << QString::fromLatin1(entry.second);
    return names;
}

} // namespace waymark
