#include "project_session.h"

#include "io/project_file.h"
#include "io/ros_map.h"

#include <QDir>
#include <QFileInfo>
#include <QRegularExpression>
#include <QStandardPaths>

namespace waymark {

Result<OpenedDocument> openDocument(const QString& documentPath, const QString& contentPath) {
    const QString source = contentPath.isEmpty() ? documentPath : contentPath;
    auto project = readProjectFile(source);
    if (!project)
        return project.error();
    OpenedDocument opened;
    for (const Error& e : loadProjectMaps(project.value(), source))
        opened.mapProblems << e.toString();
    opened.document =
        std::make_unique<Document>(std::move(project).value(), QFileInfo(documentPath).absoluteFilePath());
    return opened;
}

Status saveDocument(Document& document, const QString& path) {
    const QString absolute = QFileInfo(path).absoluteFilePath();
    if (Status s = writeProjectFile(absolute, document.project()))
        return s;
    document.setFilePath(absolute);
    document.markSaved();
    QFile::remove(autosavePath(absolute));
    return std::nullopt;
}

Result<QString> importMap(Document& document, const QString& yamlPath, const QString& floorId) {
    auto loaded = loadRosMap(yamlPath);
    if (!loaded)
        return loaded.error();
    // A readable id from the file name, made unique: "ward_b", "ward_b-2".
    QString base = QFileInfo(yamlPath).completeBaseName().toLower();
    base.replace(QRegularExpression(QStringLiteral("[^a-z0-9_.-]+")), QStringLiteral("_"));
    if (base.isEmpty() || !base.at(0).isLetterOrNumber())
        base.prepend(QStringLiteral("map"));
    QString id = base;
    for (int n = 2; document.project().idInUse(id); ++n)
        id = QStringLiteral("%1-%2").arg(base).arg(n);

    LocalMap map;
    map.id = id;
    map.name = QFileInfo(yamlPath).completeBaseName();
    map.floorId = floorId;
    map.sourcePath = QFileInfo(yamlPath).absoluteFilePath();
    map.grid = std::make_shared<const OccupancyGrid>(std::move(loaded.value().grid));
    document.addMap(std::move(map));
    return id;
}

QString autosavePath(const QString& documentPath) {
    if (!documentPath.isEmpty())
        return documentPath + QStringLiteral(".autosave");
    const QString dir = QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
    QDir().mkpath(dir);
    return QDir(dir).filePath(QStringLiteral("untitled.waymark.autosave"));
}

std::optional<QDateTime> recoverableAutosave(const QString& documentPath) {
    const QFileInfo autosave(autosavePath(documentPath));
    if (!autosave.exists())
        return std::nullopt;
    if (!documentPath.isEmpty()) {
        const QFileInfo project(documentPath);
        if (project.exists() && project.lastModified() > autosave.lastModified())
            return std::nullopt;
    }
    return autosave.lastModified();
}

} // namespace waymark
