#include "document.h"

#include "commands/doorplate_template_commands.h"
#include "commands/object_commands.h"
#include "commands/set_placement_command.h"
#include "commands/set_pressure_reference_command.h"
#include "commands/set_property_command.h"
#include "commands/set_schedule_command.h"
#include "floor_order.h"

#include <cmath>

namespace waymark {

Document::Document(QObject* parent)
    : Document(Project{}, QString(), parent) {}

Document::Document(Project project, QString filePath, QObject* parent)
    : QObject(parent)
    , m_project(std::make_unique<Project>(std::move(project)))
    , m_undoStack(std::make_unique<QUndoStack>())
    , m_filePath(std::move(filePath)) {
    qRegisterMetaType<waymark::Change>();
    connect(m_undoStack.get(), &QUndoStack::cleanChanged, this,
            [this](bool clean) { Q_EMIT modifiedChanged(!clean); });
}

// Out of line: the undo stack's commands point at this document and must go first.
Document::~Document() {
    // The undo stack's commands point at this document and must go first; its last signals (clean
    // state) must not reach listeners of a half-destroyed document.
    blockSignals(true);
    m_undoStack->disconnect(this);
    m_undoStack.reset();
}

void Document::setFilePath(const QString& path) {
    if (path == m_filePath)
        return;
    m_filePath = path;
    Q_EMIT filePathChanged(path);
}

void Document::markSaved() {
    m_undoStack->setClean();
}

void Document::markUnsaved() {
    m_undoStack->resetClean();
    Q_EMIT modifiedChanged(true);
}

void Document::addFloor(Floor floor) {
    m_undoStack->push(new AddObjectCommand<Floor>(this, std::move(floor), int(m_project->floors.size())));
}

void Document::addMap(LocalMap map) {
    m_undoStack->push(new AddObjectCommand<LocalMap>(this, std::move(map), int(m_project->maps.size())));
}

void Document::addPoi(Poi poi) {
    m_undoStack->push(new AddObjectCommand<Poi>(this, std::move(poi), int(m_project->pois.size())));
}

void Document::addSwitchingNode(SwitchingNode node) {
    m_undoStack->push(
        new AddObjectCommand<SwitchingNode>(this, std::move(node), int(m_project->switchingNodes.size())));
}

void Document::addConnector(Connector connector) {
    m_undoStack->push(
        new AddObjectCommand<Connector>(this, std::move(connector), int(m_project->connectors.size())));
}

bool Document::remove(ObjectKind kind, const QString& id) {
    auto command = makeRemoveCommand(this, kind, id);
    if (!command)
        return false;
    m_undoStack->push(command.release());
    return true;
}

void Document::removeAll(const std::vector<std::pair<ObjectKind, QString>>& objects) {
    // One macro, each removal computed against the state the previous ones left (a POI whose map is
    // removed first is already gone).
    m_undoStack->beginMacro(QStringLiteral("Remove %1 object(s)").arg(objects.size()));
    for (const auto& [kind, id] : objects)
        if (auto command = makeRemoveCommand(this, kind, id))
            m_undoStack->push(command.release());
    m_undoStack->endMacro();
}

bool Document::setProperty(ObjectKind kind, const QString& id, Property property, const QVariant& value,
                           const QString& text) {
    const auto oldValue = readProperty(*m_project, kind, id, property);
    if (!oldValue)
        return false;
    // Try the write so that an invalid value is refused before anything reaches the undo stack.
    if (!writeProperty(*m_project, kind, id, property, value))
        return false;
    const QVariant normalized = *readProperty(*m_project, kind, id, property);
    writeProperty(*m_project, kind, id, property, *oldValue);
    if (normalized == *oldValue)
        return true;
    if (kind == ObjectKind::Floor && property == Property::Order)
        return moveFloor(id, normalized.toInt(), text);
    auto* command = new SetPropertyCommand(this, kind, id, property, *oldValue, normalized);
    if (!text.isEmpty())
        command->setText(text);
    m_undoStack->push(command);
    return true;
}

bool Document::moveFloor(const QString& id, int to, const QString& text) {
    const FloorOrders changes = floorOrdersMoving(*m_project, id, to);
    if (changes.empty())
        return true;
    // One step: the floor and those it passes, so that the orders stay 0..n-1.
    const Floor* floor = m_project->find<Floor>(id);
    auto* command =
        new QUndoCommand(text.isEmpty() ? QStringLiteral("Move floor “%1” to order %2")
                                              .arg(floor->name.isEmpty() ? id : floor->name)
                                              .arg(std::clamp(to, 0, int(m_project->floors.size()) - 1))
                                        : text);
    for (const auto& [floorId, newOrder] : changes)
        new SetPropertyCommand(this, ObjectKind::Floor, floorId, Property::Order,
                               m_project->find<Floor>(floorId)->order, newOrder, command);
    m_undoStack->push(command);
    return true;
}

bool Document::setPlacement(const QString& nodeId, const QString& mapId, std::optional<Pose2D> pose,
                            const QString& text) {
    const SwitchingNode* node = m_project->find<SwitchingNode>(nodeId);
    if (!node || (pose && !m_project->find<LocalMap>(mapId)))
        return false;
    if (pose) {
        if (!std::isfinite(pose->x) || !std::isfinite(pose->y) || !std::isfinite(pose->theta))
            return false;
        pose->theta = normalizeAngle(pose->theta);
    }
    std::optional<Pose2D> oldPose;
    if (node->placements.contains(mapId))
        oldPose = node->placements.value(mapId);
    if (oldPose == pose)
        return true;
    auto* command = new SetPlacementCommand(this, nodeId, mapId, oldPose, pose);
    if (!text.isEmpty())
        command->setText(text);
    m_undoStack->push(command);
    return true;
}

void Document::setPressureReference(std::optional<PressureReference> reference) {
    if (reference == m_project->pressureReference)
        return;
    m_undoStack->push(
        new SetPressureReferenceCommand(this, m_project->pressureReference, std::move(reference)));
}

QString Document::newId(ObjectKind kind) const {
    switch (kind) {
    case ObjectKind::Floor:
        return m_project->uniqueId(QStringLiteral("floor"));
    case ObjectKind::Map:
        return m_project->uniqueId(QStringLiteral("map"));
    case ObjectKind::Poi:
        return m_project->uniqueId(QStringLiteral("poi"));
    case ObjectKind::SwitchingNode:
        return m_project->uniqueId(QStringLiteral("sn"));
    case ObjectKind::Connector:
        return m_project->uniqueId(QStringLiteral("connector"));
    }
    return {};
}

QString Document::addDoorplateTemplate(DoorplateTemplate t) {
    const auto& list = m_project->doorplateTemplates;
    const auto taken = [&](const QString& id) {
        return std::any_of(list.begin(), list.end(), [&](const DoorplateTemplate& x) { return x.id == id; });
    };
    const QString base = t.id.isEmpty() ? QStringLiteral("template") : t.id;
    t.id = base;
    for (int n = 2; taken(t.id); ++n)
        t.id = QStringLiteral("%1-%2").arg(base).arg(n);
    const QString id = t.id;
    m_undoStack->push(new AddDoorplateTemplateCommand(this, std::move(t), int(list.size())));
    return id;
}

bool Document::setDoorplateTemplate(const DoorplateTemplate& t, const QString& what) {
    const DoorplateTemplate* old = findDoorplateTemplate(m_project->doorplateTemplates, t.id);
    if (!old)
        return false;
    if (*old != t)
        m_undoStack->push(new EditDoorplateTemplateCommand(this, *old, t, what));
    return true;
}

bool Document::removeDoorplateTemplate(const QString& id) {
    if (!findDoorplateTemplate(m_project->doorplateTemplates, id))
        return false;
    m_undoStack->push(new RemoveDoorplateTemplateCommand(this, id));
    return true;
}

int Document::applyDoorplateTemplate(const QString& id, std::optional<DoorplateTemplate> t, int index) {
    auto& list = m_project->doorplateTemplates;
    const auto it =
        std::find_if(list.begin(), list.end(), [&](const DoorplateTemplate& x) { return x.id == id; });
    int at = int(it - list.begin());
    if (!t) {
        if (it == list.end())
            return -1;
        list.erase(it);
    } else if (it != list.end()) {
        *it = std::move(*t);
    } else {
        at = std::clamp(index, 0, int(list.size()));
        list.insert(list.begin() + at, std::move(*t));
    }
    Q_EMIT doorplateTemplatesChanged(id);
    return at;
}

bool Document::applyProperty(ObjectKind kind, const QString& id, Property property, const QVariant& value) {
    if (!writeProperty(*m_project, kind, id, property, value))
        return false;
    Q_EMIT changed(Change{Change::Type::Modified, kind, id, property, {}});
    return true;
}

void Document::applyPlacement(const QString& nodeId, const QString& mapId,
                              const std::optional<Pose2D>& pose) {
    SwitchingNode* node = m_project->find<SwitchingNode>(nodeId);
    if (!node)
        return;
    if (pose)
        node->placements.insert(mapId, *pose);
    else
        node->placements.remove(mapId);
    Q_EMIT changed(
        Change{Change::Type::PlacementChanged, ObjectKind::SwitchingNode, nodeId, std::nullopt, mapId});
}

void Document::applyPressureReference(const std::optional<PressureReference>& reference) {
    m_project->pressureReference = reference;
    Q_EMIT changed(Change{Change::Type::PressureReferenceChanged, ObjectKind::Floor, {}, std::nullopt, {}});
}

bool Document::setSchedule(const QString& id, std::optional<EdgeCostSchedule> schedule, const QString& what) {
    auto& list = m_project->schedules;
    const auto it =
        std::find_if(list.begin(), list.end(), [&](const EdgeCostSchedule& s) { return s.id == id; });
    std::optional<EdgeCostSchedule> before;
    if (it != list.end())
        before = *it;
    if ((!before && !schedule) || (schedule && (schedule->id != id || !schedule->problem().isEmpty())))
        return false;
    if (before == schedule)
        return true;
    const int index = it != list.end() ? int(it - list.begin()) : int(list.size());
    if (schedule) {
        m_undoStack->push(new SetScheduleCommand(this, id, before, std::move(schedule), index, what));
        return true;
    }
    // Removed: what used it runs at the nominal cost again, in the same step.
    m_undoStack->beginMacro(QStringLiteral("Remove schedule “%1”").arg(before->name));
    for (const LocalMap& m : std::vector<LocalMap>(m_project->maps))
        if (m.scheduleId == id)
            setProperty(ObjectKind::Map, m.id, Property::Schedule, QString());
    for (const Connector& c : std::vector<Connector>(m_project->connectors))
        if (c.scheduleId == id)
            setProperty(ObjectKind::Connector, c.id, Property::Schedule, QString());
    m_undoStack->push(new SetScheduleCommand(this, id, before, std::nullopt, index, what));
    m_undoStack->endMacro();
    return true;
}

int Document::applySchedule(const QString& id, const std::optional<EdgeCostSchedule>& s, int index) {
    auto& list = m_project->schedules;
    const auto it =
        std::find_if(list.begin(), list.end(), [&](const EdgeCostSchedule& x) { return x.id == id; });
    int at = index;
    if (it != list.end()) {
        at = int(it - list.begin());
        if (s)
            *it = *s;
        else
            list.erase(it);
    } else if (s) {
        at = std::clamp(index, 0, int(list.size()));
        list.insert(list.begin() + at, *s);
    }
    Q_EMIT changed(Change{Change::Type::ScheduleChanged, ObjectKind::Connector, id, std::nullopt, {}});
    return at;
}

} // namespace waymark
