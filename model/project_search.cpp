#include "project_search.h"

#include "poi.h"

#include <algorithm>

namespace waymark {

namespace {

/// Lower case without accents: "Kæmpe Café" -> "kæmpe cafe".
QString folded(const QString& text) {
    const QString decomposed = text.normalized(QString::NormalizationForm_D);
    QString out;
    out.reserve(decomposed.size());
    for (const QChar c : decomposed)
        if (c.category() != QChar::Mark_NonSpacing)
            out += c.toLower();
    return out;
}

QString where(const Project& project, const QString& mapId) {
    const LocalMap* map = project.find<LocalMap>(mapId);
    if (!map)
        return mapId;
    const Floor* floor = project.find<Floor>(map->floorId);
    return floor ? QStringLiteral("%1, %2").arg(map->name, floor->name) : map->name;
}

} // namespace

std::vector<SearchEntry> searchEntries(const Project& project) {
    std::vector<SearchEntry> entries;
    for (const Poi& p : project.pois) {
        QStringList detail{QStringLiteral("POI")};
        if (!p.department.isEmpty())
            detail << p.department;
        if (!p.room.isEmpty())
            detail << QStringLiteral("room %1").arg(p.room);
        detail << where(project, p.mapId);
        const QString category = QString(toString(p.category)).replace(QLatin1Char('_'), QLatin1Char(' '));
        entries.push_back({ObjectKind::Poi,
                           p.id,
                           p.name,
                           detail.join(QStringLiteral(" · ")),
                           {p.room, p.department, category, p.id},
                           false});
    }
    for (const LocalMap& m : project.maps)
        entries.push_back({ObjectKind::Map,
                           m.id,
                           m.name,
                           QStringLiteral("Map · %1").arg(where(project, m.id)),
                           {m.id, m.sourcePath},
                           false});
    for (const Floor& f : project.floors)
        entries.push_back({ObjectKind::Floor,
                           f.id,
                           f.name,
                           QStringLiteral("Floor · %1 m").arg(f.elevationM, 0, 'f', 1),
                           {f.id},
                           false});
    for (const SwitchingNode& s : project.switchingNodes) {
        QStringList maps;
        for (auto it = s.placements.begin(); it != s.placements.end(); ++it)
            if (const LocalMap* m = project.find<LocalMap>(it.key()))
                maps << m->name;
        entries.push_back(
            {ObjectKind::SwitchingNode,
             s.id,
             s.name.isEmpty() ? QStringLiteral("Tag %1").arg(s.tagId) : s.name,
             QStringLiteral("Switching node · tag %1 · %2").arg(s.tagId).arg(maps.join(QStringLiteral(", "))),
             {QString::number(s.tagId), QStringLiteral("tag %1").arg(s.tagId), s.id},
             false});
    }
    for (const Connector& c : project.connectors)
        entries.push_back({ObjectKind::Connector,
                           c.id,
                           c.name,
                           QStringLiteral("Connector · %1").arg(toString(c.kind)),
                           {c.id, toString(c.kind)},
                           false});
    return entries;
}

int matchScore(const SearchEntry& entry, const QString& query) {
    const QStringList words = folded(query).split(QLatin1Char(' '), Qt::SkipEmptyParts);
    if (words.isEmpty())
        return 0;
    const QString name = folded(entry.title);
    const QStringList nameWords = name.split(QLatin1Char(' '), Qt::SkipEmptyParts);
    QStringList others;
    for (const QString& f : entry.fields)
        others << folded(f);
    int score = name == folded(query).trimmed() ? 100 : 0;
    for (const QString& w : words) {
        int best = 0;
        if (name.startsWith(w))
            best = 60;
        else if (std::any_of(nameWords.begin(), nameWords.end(),
                             [&](const QString& n) { return n.startsWith(w); }))
            best = 40;
        else if (name.contains(w))
            best = 25;
        else if (std::any_of(others.begin(), others.end(), [&](const QString& o) { return o == w; }))
            best = 20;
        else if (std::any_of(others.begin(), others.end(), [&](const QString& o) { return o.contains(w); }))
            best = 10;
        if (best == 0)
            return 0;
        score += best;
    }
    return score;
}

std::vector<SearchEntry> search(std::vector<SearchEntry> entries, const QString& query) {
    std::vector<std::pair<int, SearchEntry>> scored;
    for (SearchEntry& e : entries)
        if (const int s = matchScore(e, query); s > 0)
            scored.emplace_back(s, std::move(e));
    std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) {
        return a.first != b.first ? a.first > b.first
                                  : QString::localeAwareCompare(a.second.title, b.second.title) < 0;
    });
    std::vector<SearchEntry> out;
    out.reserve(scored.size());
    for (auto& [s, e] : scored)
        out.push_back(std::move(e));
    return out;
}

} // namespace waymark
