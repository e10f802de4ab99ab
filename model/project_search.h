#pragma once

#include "project.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace waymark {

/// One thing "Find anything" can jump to: a project object or, with `robot` set, a live robot.
struct SearchEntry {
    ObjectKind kind = ObjectKind::Poi;
    QString id;
    QString title;      ///< what the list shows first (the name)
    QString detail;     ///< where it is: "POI · Ward 7 · room 1.23 · Waiting Room, 1st floor"
    QStringList fields; ///< the other texts that are searched (room, department, category, ids)
    bool robot = false; ///< `id` is "manufacturer/serial"
};

/// Every searchable object of the project: POIs (name, room, department, category, id, their map and
/// floor), maps, floors, switching nodes (by name, tag id, id) and connectors.
std::vector<SearchEntry> searchEntries(const Project& project);

/// How well an entry matches a query: 0 when some word of the query is in none of its texts, else
/// higher the better (the whole name, a name starting with the word, a word of the name starting with
/// it, the name containing it, another field containing it). Case and accents do not matter.
int matchScore(const SearchEntry& entry, const QString& query);

/// The entries that match, best first (ties by title).
std::vector<SearchEntry> search(std::vector<SearchEntry> entries, const QString& query);

} // namespace waymark
