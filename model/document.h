#pragma once

#include "document_change.h"
#include "geometry.h"
#include "object_property.h"
#include "project.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

#include <algorithm>

#include <memory>
#include <optional>
#include <utility>

namespace waymark {

/// An open project: owns the data and its undo stack, and announces every change. Views read through
/// project() and edit through the methods below, each of which pushes one undoable command.
class Document : public QObject {
    Q_OBJECT

public:
    explicit Document(QObject* parent = nullptr);
    Document(Project project, QString filePath, QObject* parent = nullptr);
    ~Document() override;

    const Project& project() const { return *m_project; }
    QUndoStack* undoStack() const { return m_undoStack.get(); }

    QString filePath() const { return m_filePath; }
    void setFilePath(const QString& path);
    bool isModified() const { return !m_undoStack->isClean(); }
    /// Records the current state as the saved one.
    void markSaved();
    /// Makes the document count as modified whatever undo does (content recovered from an autosave).
    void markUnsaved();

    // --- Edits: each one undoable command -------------------------------------------------------
    void addFloor(Floor floor);
    void addMap(LocalMap map);
    void addPoi(Poi poi);
    void addSwitchingNode(SwitchingNode node);
    void addConnector(Connector connector);
    /// Removes an object and what depends on it (a map takes its POIs and placements with it; a
    /// switching node leaves its connectors; a floor unassigns its maps). Returns false if unknown.
    bool remove(ObjectKind kind, const QString& id);
    /// Removes several objects as one undo step.
    void removeAll(const std::vector<std::pair<ObjectKind, QString>>& objects);
    /// Returns false (nothing pushed) when the property does not apply or the value is invalid.
    /// Setting the value an object already has pushes nothing and returns true. `text` names the step
    /// in the undo history when the default ("Rename…", "Move…", "Change…") does not fit.
    bool setProperty(ObjectKind kind, const QString& id, Property property, const QVariant& value,
                     const QString& text = {});
    /// Adds, moves or (with nullopt) removes the placement of a switching node on a map.
    bool setPlacement(const QString& nodeId, const QString& mapId, std::optional<Pose2D> pose,
                      const QString& text = {});
    /// Sets or (with nullopt) clears the project's pressure reference.
    void setPressureReference(std::optional<PressureReference> reference);
    /// A fresh id for a new object: "poi-7", "sn-3", ...
    QString newId(ObjectKind kind) const;

    /// Adds a doorplate template (its id made unique among the templates); returns the id.
    QString addDoorplateTemplate(DoorplateTemplate t);
    /// Replaces the template with t.id. Consecutive edits of the same `what` ("code width") merge into one
    /// undo step, so that dragging a spin box is one step. Returns false when there is no such template.
    bool setDoorplateTemplate(const DoorplateTemplate& t, const QString& what = {});
    bool removeDoorplateTemplate(const QString& id);
    /// Adds (no schedule has s.id), replaces or, with nullopt, removes the edge-cost schedule `id`; a
    /// removed schedule is unassigned from its maps and connectors in the same step. Consecutive edits of
    /// the same `what` ("multiplier") merge. Returns false (nothing pushed) for an unknown schedule to
    /// remove or a schedule with a problem().
    bool setSchedule(const QString& id, std::optional<EdgeCostSchedule> schedule, const QString& what = {});

    // --- Primitive mutations. Only undo commands call these; each emits changed(). ----------------
    template <class T> void insertObject(int index, T object);
    template <class T> std::optional<std::pair<int, T>> takeObject(const QString& id);
    bool applyProperty(ObjectKind kind, const QString& id, Property property, const QVariant& value);
    void applyPlacement(const QString& nodeId, const QString& mapId, const std::optional<Pose2D>& pose);
    /// Inserts (index >= 0, no template with t.id), replaces (a template with t.id exists) or, with
    /// `t` null, removes the template `id`. Returns the index it had or has.
    int applyDoorplateTemplate(const QString& id, std::optional<DoorplateTemplate> t, int index = -1);
    void applyPressureReference(const std::optional<PressureReference>& reference);
    /// Inserts at `index` (when new), replaces or, with `s` null, removes schedule `id`; returns its index.
    int applySchedule(const QString& id, const std::optional<EdgeCostSchedule>& s, int index = -1);

Q_SIGNALS:
    void changed(const waymark::Change& change);
    void modifiedChanged(bool modified);
    void filePathChanged(const QString& path);
    /// A doorplate template was added, changed or removed.
    void doorplateTemplatesChanged(const QString& id);

private:
    /// setProperty of a floor's order: moves it there and renumbers the floors it passes.
    bool moveFloor(const QString& id, int to, const QString& text);

    std::unique_ptr<Project> m_project;
    std::unique_ptr<QUndoStack> m_undoStack;
    QString m_filePath;
};

template <class T> void Document::insertObject(int index, T object) {
    auto& list = m_project->objects<T>();
    index = std::clamp(index, 0, int(list.size()));
    const QString id = object.id;
    list.insert(list.begin() + index, std::move(object));
    Q_EMIT changed(Change{Change::Type::Added, ObjectTraits<T>::kind, id, std::nullopt, {}});
}

template <class T> std::optional<std::pair<int, T>> Document::takeObject(const QString& id) {
    auto& list = m_project->objects<T>();
    const int index = m_project->indexOf<T>(id);
    if (index < 0)
        return std::nullopt;
    T object = std::move(list[std::size_t(index)]);
    list.erase(list.begin() + index);
    Q_EMIT changed(Change{Change::Type::Removed, ObjectTraits<T>::kind, id, std::nullopt, {}});
    return std::make_pair(index, std::move(object));
}

} // namespace waymark
