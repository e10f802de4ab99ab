#include "project_file.h"

#include "bounded_file.h"

#include "doorplate_template_json.h"
#include "json_fields.h"
#include "pressure_reference_json.h"
#include "ros_map.h"
#include "schedule_json.h"

#include "model/floor_order.h"
#include "model/project_validator.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>

namespace waymark {

namespace {

constexpr qint64 kMaxProjectBytes = qint64(256) << 20;
const QString kFormatTag = QStringLiteral("waymark-project");

Floor readFloor(JsonFields& f) {
    Floor floor;
    floor.id = f.string("id");
    floor.name = f.string("name");
    floor.order = f.integer("order");
    floor.elevationM = f.optionalNumber("elevation_m").value_or(0.0);
    floor.meanPressureHpa = f.optionalNumber("mean_pressure_hpa");
    if (floor.meanPressureHpa && *floor.meanPressureHpa <= 0)
        f.fail(QStringLiteral("mean_pressure_hpa must be positive"));
    return floor;
}

LocalMap readMap(JsonFields& f) {
    LocalMap map;
    map.id = f.string("id");
    map.name = f.string("name");
    map.floorId = f.optionalString("floor");
    map.sourcePath = f.string("file");
    map.floorPlacement = f.optionalPose("placement");
    map.scheduleId = f.optionalString("schedule");
    if (!f.failed() && map.sourcePath.isEmpty())
        f.fail(QStringLiteral("file: must name the map's YAML"));
    return map;
}

Poi readPoi(JsonFields& f) {
    Poi poi;
    poi.id = f.string("id");
    poi.name = f.string("name");
    poi.mapId = f.string("map");
    poi.pose = f.pose("pose");
    const QString category = f.optionalString("category", QStringLiteral("other"));
    if (const auto c = poiCategoryFromString(category))
        poi.category = *c;
    else if (!f.failed())
        f.fail(QStringLiteral("category: unknown category “%1” (expected one of %2)")
                   .arg(category, poiCategoryNames().join(QStringLiteral(", "))));
    poi.department = f.optionalString("department");
    poi.room = f.optionalString("room");
    poi.phone = f.optionalString("phone");
    poi.email = f.optionalString("email");
    poi.url = f.optionalString("url");
    poi.hours = f.optionalString("hours");
    poi.description = f.optionalString("description");
    if (f.has("plate")) {
        const QJsonArray a = f.array("plate");
        bool numbers = a.size() == 4;
        for (const QJsonValue& v : a)
            numbers = numbers && v.isDouble();
        if (numbers)
            poi.plate = PlatePose{a[0].toDouble(), a[1].toDouble(), a[2].toDouble(), a[3].toDouble()};
        else if (!f.failed())
            f.fail(QStringLiteral("plate: expected [x, y, z, theta] (metres, radians)"));
    }
    return poi;
}

SwitchingNode readSwitchingNode(JsonFields& f) {
    SwitchingNode node;
    node.id = f.string("id");
    node.name = f.optionalString("name");
    node.tagId = f.integer("tag");
    if (!f.failed() && node.tagId < 0)
        f.fail(QStringLiteral("tag: must not be negative"));
    f.forEachObject(f.array("placements"), "placements", [&](JsonFields& p) {
        const QString mapId = p.string("map");
        const Pose2D pose = p.pose("pose");
        if (!p.failed() && node.placements.contains(mapId))
            p.fail(QStringLiteral("a switching node is placed at most once on each map (“%1” twice)")
                       .arg(mapId));
        node.placements.insert(mapId, pose);
    });
    return node;
}

Connector readConnector(JsonFields& f) {
    Connector c;
    c.id = f.string("id");
    c.name = f.optionalString("name");
    const QString kind = f.optionalString("kind", QStringLiteral("elevator"));
    if (const auto k = connectorKindFromString(kind))
        c.kind = *k;
    else if (!f.failed())
        f.fail(QStringLiteral("kind: unknown connector kind “%1” (expected elevator, stairs or ramp)")
                   .arg(kind));
    const QJsonArray nodes = f.array("nodes");
    for (int i = 0; i < nodes.size(); ++i) {
        if (!nodes.at(i).isString()) {
            f.fail(QStringLiteral("nodes[%1]: expected a switching node id").arg(i));
            break;
        }
        c.nodeIds << nodes.at(i).toString();
    }
    c.travelTimeS = f.optionalNumber("travel_time_s").value_or(60.0);
    c.scheduleId = f.optionalString("schedule");
    if (!f.failed() && c.travelTimeS < 0)
        f.fail(QStringLiteral("travel_time_s: must not be negative"));
    return c;
}

template <class T, class ReadFn>
void readList(JsonFields& root, const char* key, std::vector<T>& out, ReadFn read) {
    root.forEachObject(root.optionalArray(key), key, [&](JsonFields& item) { out.push_back(read(item)); });
}

QJsonObject toJson(const Floor& f) {
    QJsonObject o{{QStringLiteral("id"), f.id},
                  {QStringLiteral("name"), f.name},
                  {QStringLiteral("order"), f.order},
                  {QStringLiteral("elevation_m"), f.elevationM}};
    if (f.meanPressureHpa)
        o.insert(QStringLiteral("mean_pressure_hpa"), *f.meanPressureHpa);
    return o;
}

QJsonObject toJson(const LocalMap& m, const QString& projectPath) {
    const QString file = projectPath.isEmpty() || QDir::isRelativePath(m.sourcePath)
                             ? m.sourcePath
                             : relativeMapPath(projectPath, m.sourcePath);
    QJsonObject o{
        {QStringLiteral("id"), m.id}, {QStringLiteral("name"), m.name}, {QStringLiteral("file"), file}};
    if (!m.floorId.isEmpty())
        o.insert(QStringLiteral("floor"), m.floorId);
    if (m.floorPlacement)
        o.insert(QStringLiteral("placement"), poseToJson(*m.floorPlacement));
    if (!m.scheduleId.isEmpty())
        o.insert(QStringLiteral("schedule"), m.scheduleId);
    return o;
}

QJsonObject toJson(const Poi& p) {
    QJsonObject o{{QStringLiteral("id"), p.id},
                  {QStringLiteral("name"), p.name},
                  {QStringLiteral("map"), p.mapId},
                  {QStringLiteral("pose"), poseToJson(p.pose)},
                  {QStringLiteral("category"), toString(p.category)}};
    const std::pair<const char*, const QString*> optional[] = {{"department", &p.department},
                                                               {"room", &p.room},
                                                               {"phone", &p.phone},
                                                               {"email", &p.email},
                                                               {"url", &p.url},
                                                               {"hours", &p.hours},
                                                               {"description", &p.description}};
    for (const auto& [key, value] : optional)
        if (!value->isEmpty())
            o.insert(QLatin1String(key), *value);
    if (p.plate)
        o.insert(QStringLiteral("plate"), QJsonArray{p.plate->x, p.plate->y, p.plate->z, p.plate->theta});
    return o;
}

QJsonObject toJson(const SwitchingNode& s) {
    QJsonArray placements;
    for (auto it = s.placements.begin(); it != s.placements.end(); ++it)
        placements.append(
            QJsonObject{{QStringLiteral("map"), it.key()}, {QStringLiteral("pose"), poseToJson(it.value())}});
    QJsonObject o{{QStringLiteral("id"), s.id},
                  {QStringLiteral("tag"), s.tagId},
                  {QStringLiteral("placements"), placements}};
    if (!s.name.isEmpty())
        o.insert(QStringLiteral("name"), s.name);
    return o;
}

QJsonObject toJson(const Connector& c) {
    QJsonObject o{{QStringLiteral("id"), c.id},
                  {QStringLiteral("name"), c.name},
                  {QStringLiteral("kind"), toString(c.kind)},
                  {QStringLiteral("nodes"), QJsonArray::fromStringList(c.nodeIds)},
                  {QStringLiteral("travel_time_s"), c.travelTimeS}};
    if (!c.scheduleId.isEmpty())
        o.insert(QStringLiteral("schedule"), c.scheduleId);
    return o;
}

template <class T> QJsonArray listToJson(const std::vector<T>& list) {
    QJsonArray a;
    for (const T& item : list)
        a.append(toJson(item));
    return a;
}

QJsonArray mapsToJson(const std::vector<LocalMap>& maps, const QString& projectPath) {
    QJsonArray a;
    for (const LocalMap& m : maps)
        a.append(toJson(m, projectPath));
    return a;
}

} // namespace

const std::vector<ProjectMigration>& projectMigrations() {
    static const std::vector<ProjectMigration> migrations{
        // 1 -> 2: only additions, all optional; a version 1 document is a valid version 2 one.
        [](QJsonObject& root) -> Status {
            root.insert(QStringLiteral("version"), 2);
            return std::nullopt;
        },
        // 2 -> 3: POIs may carry their measured doorplate pose ("plate"); a version 2 document is a valid
        // version 3 one, but an older Waymark must not drop the plates when it saves, so it is refused there.
        [](QJsonObject& root) -> Status {
            root.insert(QStringLiteral("version"), 3);
            return std::nullopt;
        },
    };
    return migrations;
}

Result<Project> projectFromJson(const QByteArray& json, const QString& path) {
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        const int line = int(json.left(parseError.offset).count('\n')) + 1;
        return Error{path,
                     QStringLiteral("line %1").arg(line),
                     QStringLiteral("not valid JSON: %1").arg(parseError.errorString()),
                     {}};
    }
    if (!doc.isObject())
        return Error{path, {}, QStringLiteral("expected a JSON object"), {}};
    QJsonObject root = doc.object();

    if (root.value(QStringLiteral("format")).toString() != kFormatTag)
        return Error{path,
                     QStringLiteral("field format"),
                     QStringLiteral("not a Waymark project (expected \"format\": \"%1\")").arg(kFormatTag),
                     {}};
    const QJsonValue versionValue = root.value(QStringLiteral("version"));
    const int version = versionValue.toInt(-1);
    if (!versionValue.isDouble() || version < 1 || versionValue.toDouble() != version)
        return Error{
            path, QStringLiteral("field version"), QStringLiteral("expected a positive whole number"), {}};
    if (version > kProjectFormatVersion)
        return Error{
            path,
            QStringLiteral("field version"),
            QStringLiteral("the project was written by a newer Waymark (format version %1; this build reads "
                           "up to version %2). Update Waymark to open it; nothing was changed.")
                .arg(version)
                .arg(kProjectFormatVersion),
            {}};
    for (int v = version; v < kProjectFormatVersion; ++v)
        if (Status s = projectMigrations()[std::size_t(v - 1)](root)) {
            s->file = path;
            s->message = QStringLiteral("migrating from version %1: %2").arg(v).arg(s->message);
            return *s;
        }

    QString error;
    JsonFields fields(root, QString(), &error);
    Project project;
    project.name = fields.optionalString("name");
    readList(fields, "floors", project.floors, readFloor);
    readList(fields, "maps", project.maps, readMap);
    readList(fields, "pois", project.pois, readPoi);
    readList(fields, "switching_nodes", project.switchingNodes, readSwitchingNode);
    readList(fields, "connectors", project.connectors, readConnector);
    readDoorplateTemplates(fields, project.doorplateTemplates);
    project.pressureReference = readPressureReference(root, fields);
    project.schedules = readSchedules(fields);
    if (!error.isEmpty()) {
        const int colon = error.indexOf(QStringLiteral(": "));
        return Error{path, QStringLiteral("field %1").arg(error.left(colon)), error.mid(colon + 2), {}};
    }

    if (!path.isEmpty())
        for (LocalMap& m : project.maps)
            m.sourcePath = resolveMapPath(path, m.sourcePath);
    // Files written before orders were kept contiguous may have gaps (0, 1, 4, 5) left by removed
    // floors; they read as 0..n-1, in the same order, with nothing to warn about.
    makeFloorOrdersContiguous(project);

    const auto problems = checkIntegrity(project);
    if (!problems.empty()) {
        Error e{
            path, {}, QStringLiteral("the project is inconsistent (%1 problem(s))").arg(problems.size()), {}};
        for (const Problem& p : problems)
            e.details << p.toString(project);
        return e;
    }
    return project;
}

QByteArray projectToJson(const Project& project, const QString& projectPath) {
    QJsonObject root{{QStringLiteral("format"), kFormatTag},
                     {QStringLiteral("version"), kProjectFormatVersion},
                     {QStringLiteral("name"), project.name},
                     {QStringLiteral("floors"), listToJson(project.floors)},
                     {QStringLiteral("maps"), mapsToJson(project.maps, projectPath)},
                     {QStringLiteral("pois"), listToJson(project.pois)},
                     {QStringLiteral("switching_nodes"), listToJson(project.switchingNodes)},
                     {QStringLiteral("connectors"), listToJson(project.connectors)}};
    if (!project.doorplateTemplates.empty())
        root.insert(QStringLiteral("doorplate_templates"),
                    doorplateTemplatesToJson(project.doorplateTemplates));
    if (project.pressureReference)
        root.insert(QStringLiteral("pressure_reference"),
                    pressureReferenceToJson(*project.pressureReference));
    if (!project.schedules.empty())
        root.insert(QStringLiteral("schedules"), schedulesToJson(project.schedules));
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

Result<Project> readProjectFile(const QString& path) {
    auto bytes = readBoundedFile(path, kMaxProjectBytes, QStringLiteral("a project file"));
    if (!bytes)
        return bytes.error();
    return projectFromJson(bytes.value(), path);
}

Status writeProjectFile(const QString& path, const Project& project) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return Error::io(path, QStringLiteral("cannot write: %1").arg(file.errorString()));
    file.write(projectToJson(project, path));
    if (!file.commit())
        return Error::io(path, QStringLiteral("cannot write: %1").arg(file.errorString()));
    return std::nullopt;
}

QString resolveMapPath(const QString& projectPath, const QString& sourcePath) {
    return QFileInfo(QFileInfo(projectPath).absoluteDir(), sourcePath).absoluteFilePath();
}

QString relativeMapPath(const QString& projectPath, const QString& mapFilePath) {
    return QFileInfo(projectPath).absoluteDir().relativeFilePath(QFileInfo(mapFilePath).absoluteFilePath());
}

std::vector<Error> loadProjectMaps(Project& project, const QString& projectPath) {
    std::vector<Error> errors;
    for (LocalMap& map : project.maps) {
        auto loaded = loadRosMap(resolveMapPath(projectPath, map.sourcePath));
        if (loaded) {
            map.grid = std::make_shared<const OccupancyGrid>(std::move(loaded.value().grid));
        } else {
            map.grid.reset();
            Error e = loaded.error();
            e.message = QStringLiteral("map “%1”: %2").arg(map.id, e.message);
            errors.push_back(std::move(e));
        }
    }
    return errors;
}

} // namespace waymark
