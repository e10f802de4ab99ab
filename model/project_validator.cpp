#include "project_validator.h"

#include <QHash>
#include <QRegularExpression>
#include <QSet>

namespace waymark {

namespace {

void add(std::vector<Problem>& out, Problem::Severity severity, ObjectKind kind, const QString& id,
         QString message) {
    out.push_back(Problem{severity, kind, id, std::move(message)});
}

constexpr auto Error = Problem::Severity::Error;
constexpr auto Warning = Problem::Severity::Warning;

QString objectName(const Project& project, ObjectKind kind, const QString& id) {
    switch (kind) {
    case ObjectKind::Floor:
        if (const Floor* f = project.find<Floor>(id))
            return f->name;
        break;
    case ObjectKind::Map:
        if (const LocalMap* m = project.find<LocalMap>(id))
            return m->name;
        break;
    case ObjectKind::Poi:
        if (const Poi* p = project.find<Poi>(id))
            return p->name;
        break;
    case ObjectKind::SwitchingNode:
        if (const SwitchingNode* s = project.find<SwitchingNode>(id))
            return s->name.isEmpty() ? QStringLiteral("tag %1").arg(s->tagId) : s->name;
        break;
    case ObjectKind::Connector:
        if (const Connector* c = project.find<Connector>(id))
            return c->name;
        break;
    }
    return {};
}

template <class T>
void checkIds(const Project& project, QHash<QString, ObjectKind>& seen, std::vector<Problem>& out) {
    constexpr ObjectKind kind = ObjectTraits<T>::kind;
    for (const T& o : project.objects<T>()) {
        if (!isValidId(o.id)) {
            add(out, Error, kind, o.id,
                o.id.isEmpty()
                    ? QStringLiteral("has an empty id")
                    : QStringLiteral("id “%1” may only use letters, digits, '_', '-' and '.'").arg(o.id));
            continue;
        }
        if (seen.contains(o.id))
            add(out, Error, kind, o.id,
                QStringLiteral("id “%1” is already used by a %2").arg(o.id, toString(seen.value(o.id))));
        else
            seen.insert(o.id, kind);
    }
}

// Whether a map-frame point lies in the grid, and what the cell there holds.
enum class CellCheck { Outside, Free, Blocked };
CellCheck checkCell(const OccupancyGrid& grid, const Pose2D& pose) {
    const auto cell = grid.cellAt({pose.x, pose.y});
    if (!cell)
        return CellCheck::Outside;
    return grid.at(cell->col, cell->row) == OccupancyGrid::Free ? CellCheck::Free : CellCheck::Blocked;
}

void checkAnnotationOnMap(const Project& project, ObjectKind kind, const QString& id, const QString& mapId,
                          const Pose2D& pose, std::vector<Problem>& out) {
    const LocalMap* map = project.find<LocalMap>(mapId);
    if (!map || !map->grid)
        return;
    switch (checkCell(*map->grid, pose)) {
    case CellCheck::Outside:
        add(out, Error, kind, id,
            QStringLiteral("at (%1, %2) is outside map “%3”")
                .arg(pose.x, 0, 'f', 2)
                .arg(pose.y, 0, 'f', 2)
                .arg(mapId));
        break;
    case CellCheck::Blocked:
        add(out, Warning, kind, id,
            QStringLiteral("at (%1, %2) sits on an occupied or unknown cell of map “%3”")
                .arg(pose.x, 0, 'f', 2)
                .arg(pose.y, 0, 'f', 2)
                .arg(mapId));
        break;
    case CellCheck::Free:
        break;
    }
}

// Schedules are not objects of their own kind (the project file reader checks their ids and windows);
// a dangling reference is reported on the map or connector that makes it.
void checkScheduleReferences(const Project& project, std::vector<Problem>& out) {
    QSet<QString> ids;
    for (const EdgeCostSchedule& s : project.schedules)
        ids.insert(s.id);
    for (const LocalMap& m : project.maps)
        if (!m.scheduleId.isEmpty() && !ids.contains(m.scheduleId))
            add(out, Error, ObjectKind::Map, m.id,
                QStringLiteral("uses schedule “%1”, which does not exist").arg(m.scheduleId));
    for (const Connector& c : project.connectors)
        if (!c.scheduleId.isEmpty() && !ids.contains(c.scheduleId))
            add(out, Error, ObjectKind::Connector, c.id,
                QStringLiteral("uses schedule “%1”, which does not exist").arg(c.scheduleId));
}

} // namespace

QString Problem::toString(const Project& project) const {
    const QString name = objectName(project, kind, id);
    const QString who = name.isEmpty() || name == id
                            ? QStringLiteral("%1 %2").arg(waymark::toString(kind), id)
                            : QStringLiteral("%1 “%2” (%3)").arg(waymark::toString(kind), name, id);
    return QStringLiteral("%1: %2 %3")
        .arg(severity == Severity::Error ? QStringLiteral("error") : QStringLiteral("warning"), who, message);
}

bool isValidId(const QString& id) {
    static const QRegularExpression pattern(QStringLiteral("^[A-Za-z0-9][A-Za-z0-9_.-]*$"));
    return pattern.match(id).hasMatch();
}

bool hasErrors(const std::vector<Problem>& problems) {
    return std::any_of(problems.begin(), problems.end(),
                       [](const Problem& p) { return p.severity == Error; });
}

std::vector<Problem> checkIntegrity(const Project& project) {
    std::vector<Problem> out;
    QHash<QString, ObjectKind> seen;
    checkIds<Floor>(project, seen, out);
    checkIds<LocalMap>(project, seen, out);
    checkIds<Poi>(project, seen, out);
    checkIds<SwitchingNode>(project, seen, out);
    checkIds<Connector>(project, seen, out);

    for (const LocalMap& m : project.maps)
        if (!m.floorId.isEmpty() && !project.find<Floor>(m.floorId))
            add(out, Error, ObjectKind::Map, m.id,
                QStringLiteral("refers to floor “%1”, which does not exist").arg(m.floorId));
    for (const Poi& p : project.pois)
        if (!project.find<LocalMap>(p.mapId))
            add(out, Error, ObjectKind::Poi, p.id,
                QStringLiteral("refers to map “%1”, which does not exist").arg(p.mapId));
    for (const SwitchingNode& s : project.switchingNodes)
        for (auto it = s.placements.begin(); it != s.placements.end(); ++it)
            if (!project.find<LocalMap>(it.key()))
                add(out, Error, ObjectKind::SwitchingNode, s.id,
                    QStringLiteral("is placed on map “%1”, which does not exist").arg(it.key()));
    for (const Connector& c : project.connectors)
        for (const QString& nodeId : c.nodeIds)
            if (!project.find<SwitchingNode>(nodeId))
                add(out, Error, ObjectKind::Connector, c.id,
                    QStringLiteral("joins switching node “%1”, which does not exist").arg(nodeId));
    checkScheduleReferences(project, out);
    return out;
}

std::vector<Problem> validateProject(const Project& project) {
    std::vector<Problem> out = checkIntegrity(project);

    QHash<QString, QString> poiNames;
    for (const Poi& p : project.pois) {
        if (p.name.trimmed().isEmpty())
            add(out, Error, ObjectKind::Poi, p.id, QStringLiteral("has no name"));
        else if (poiNames.contains(p.name))
            add(out, Error, ObjectKind::Poi, p.id,
                QStringLiteral("has the same name as POI %1; POI names must be unique")
                    .arg(poiNames.value(p.name)));
        else
            poiNames.insert(p.name, p.id);
        checkAnnotationOnMap(project, ObjectKind::Poi, p.id, p.mapId, p.pose, out);
    }

    QHash<int, QString> tags;
    for (const SwitchingNode& s : project.switchingNodes) {
        if (tags.contains(s.tagId))
            add(out, Error, ObjectKind::SwitchingNode, s.id,
                QStringLiteral("has tag id %1, which switching node %2 has too")
                    .arg(s.tagId)
                    .arg(tags.value(s.tagId)));
        else
            tags.insert(s.tagId, s.id);
        if (s.placements.isEmpty())
            add(out, Error, ObjectKind::SwitchingNode, s.id, QStringLiteral("is not placed on any map"));
        for (auto it = s.placements.begin(); it != s.placements.end(); ++it)
            checkAnnotationOnMap(project, ObjectKind::SwitchingNode, s.id, it.key(), it.value(), out);
        const bool inConnector = std::any_of(project.connectors.begin(), project.connectors.end(),
                                             [&](const Connector& c) { return c.nodeIds.contains(s.id); });
        if (s.placements.size() == 1 && !inConnector)
            add(out, Warning, ObjectKind::SwitchingNode, s.id,
                QStringLiteral("is placed on one map only and in no connector, so it links nothing"));
    }

    for (const Connector& c : project.connectors) {
        if (c.nodeIds.size() < 2)
            add(out, Error, ObjectKind::Connector, c.id,
                QStringLiteral("must join at least two switching nodes"));
        QSet<QString> floorsServed;
        for (const QString& nodeId : c.nodeIds) {
            const SwitchingNode* s = project.find<SwitchingNode>(nodeId);
            if (!s)
                continue;
            for (auto it = s->placements.begin(); it != s->placements.end(); ++it)
                if (const LocalMap* m = project.find<LocalMap>(it.key()))
                    floorsServed.insert(m->floorId);
        }
        if (c.nodeIds.size() >= 2 && floorsServed.size() < 2)
            add(out, Warning, ObjectKind::Connector, c.id,
                QStringLiteral("joins switching nodes on one floor only"));
    }

    QHash<QString, QString> sources;
    for (const LocalMap& m : project.maps) {
        if (m.floorId.isEmpty())
            add(out, Warning, ObjectKind::Map, m.id, QStringLiteral("is not assigned to a floor"));
        if (sources.contains(m.sourcePath))
            add(out, Warning, ObjectKind::Map, m.id,
                QStringLiteral("uses the same file as map %1 (%2)")
                    .arg(sources.value(m.sourcePath), m.sourcePath));
        else
            sources.insert(m.sourcePath, m.id);
    }
    return out;
}

} // namespace waymark
