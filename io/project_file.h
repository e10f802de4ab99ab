#pragma once

#include "model/project.h"
#include "model/result.h"

#include <QByteArray>
#include <QJsonObject>
#include <QString>

#include <functional>
#include <vector>

namespace waymark {

/// The project format this build writes. Older versions are migrated on reading; newer ones are refused.
/// Version 2 added edge-cost schedules (`schedules`, and `schedule` on maps and connectors), doorplate
/// templates (`doorplate_templates`) and the pressure reference (`pressure_reference`); a version 1 file
/// has none of them, which version 2 reads as "none" — and a build that reads only version 1 refuses
/// version 2 files rather than silently dropping what it does not know on its next save. Version 3 added
/// the measured doorplate pose of POIs (`plate`: [x, y, z, theta]).
constexpr int kProjectFormatVersion = 3;

/// One step of the migration chain: turns a document of version N into one of version N + 1.
using ProjectMigration = std::function<Status(QJsonObject& root)>;
/// migrations()[i] migrates version i + 1 to i + 2.
const std::vector<ProjectMigration>& projectMigrations();

/// Parses a project document (maps are not loaded). Checks the format tag and version, every field's
/// type, and the project's integrity (unique ids, no dangling references); errors name the field.
/// Map file paths come back absolute, resolved against `path`'s folder (when `path` is not empty).
Result<Project> projectFromJson(const QByteArray& json, const QString& path);
/// Map file paths are written relative to `projectPath`'s folder (when given).
QByteArray projectToJson(const Project& project, const QString& projectPath = {});

Result<Project> readProjectFile(const QString& path);
/// Writes atomically (QSaveFile): a failed save leaves the previous file as it was.
Status writeProjectFile(const QString& path, const Project& project);

/// Loads the grid of every map from its YAML (relative to the project file's folder). Returns an error
/// per map that could not be loaded; those maps keep a null grid.
std::vector<Error> loadProjectMaps(Project& project, const QString& projectPath);

/// The absolute path of a map's YAML.
QString resolveMapPath(const QString& projectPath, const QString& sourcePath);
/// The path to store for a map file, relative to the project's folder when possible.
QString relativeMapPath(const QString& projectPath, const QString& mapFilePath);

} // namespace waymark
