#pragma once

#include "model/document.h"
#include "model/result.h"

#include <QDateTime>
#include <QString>
#include <QStringList>

#include <memory>
#include <optional>

namespace waymark {

/// A project opened from disk: the document, and the maps that could not be loaded (they stay in the
/// project, shown as missing, so nothing is lost on save).
struct OpenedDocument {
    std::unique_ptr<Document> document;
    QStringList mapProblems;
};

/// Reads a project and its maps. A project that cannot be read (bad JSON, newer version, dangling ids)
/// is an error; maps that fail to load are reported, not fatal. `contentPath` is where the bytes come
/// from (an autosave file when recovering); `documentPath` the file the document is saved to.
Result<OpenedDocument> openDocument(const QString& documentPath, const QString& contentPath = {});

/// Saves atomically to `path` and makes it the document's file; the document is then unmodified.
Status saveDocument(Document& document, const QString& path);

/// Imports a ROS map YAML as a new local map of the document (undoable), assigned to `floorId`.
/// Returns the new map's id.
Result<QString> importMap(Document& document, const QString& yamlPath, const QString& floorId);

/// Where the autosave of a document goes: beside its file, or in the user's data folder when untitled.
QString autosavePath(const QString& documentPath);
/// An autosave left by a session that did not end cleanly, newer than the project file itself.
std::optional<QDateTime> recoverableAutosave(const QString& documentPath);

} // namespace waymark
