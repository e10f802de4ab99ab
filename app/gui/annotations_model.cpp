#include "annotations_model.h"

#include <cmath>

namespace waymark {

AnnotationsModel::AnnotationsModel(QObject* parent)
    : QAbstractTableModel(parent) {}

void AnnotationsModel::setDocument(Document* document) {
    if (m_document)
        disconnect(m_document, nullptr, this, nullptr);
    m_document = document;
    if (m_document)
        connect(m_document, &Document::changed, this, &AnnotationsModel::onDocumentChanged);
    relist();
}

void AnnotationsModel::relist() {
    beginResetModel();
    m_rows.clear();
    if (m_document) {
        const Project& p = m_document->project();
        for (const Poi& poi : p.pois)
            m_rows.push_back({ObjectKind::Poi, poi.id, poi.mapId});
        for (const SwitchingNode& s : p.switchingNodes) {
            if (s.placements.isEmpty())
                m_rows.push_back({ObjectKind::SwitchingNode, s.id, QString()});
            for (auto it = s.placements.begin(); it != s.placements.end(); ++it)
                m_rows.push_back({ObjectKind::SwitchingNode, s.id, it.key()});
        }
    }
    endResetModel();
}

void AnnotationsModel::onDocumentChanged(const Change& change) {
    const bool structural = change.type == Change::Type::Added || change.type == Change::Type::Removed ||
                            change.type == Change::Type::PlacementChanged ||
                            (change.kind == ObjectKind::Poi && change.property == Property::MapId);
    if (structural && (change.kind == ObjectKind::Poi || change.kind == ObjectKind::SwitchingNode)) {
        // A placement that merely moved keeps its row.
        if (change.type == Change::Type::PlacementChanged) {
            const SwitchingNode* s = m_document->project().find<SwitchingNode>(change.id);
            const bool placed = s && s->placements.contains(change.mapId);
            for (std::size_t i = 0; i < m_rows.size(); ++i)
                if (placed && m_rows[i].id == change.id && m_rows[i].mapId == change.mapId) {
                    Q_EMIT dataChanged(index(int(i), 0), index(int(i), ColumnCount - 1));
                    return;
                }
        }
        relist();
        return;
    }
    if (change.kind == ObjectKind::Floor && change.type != Change::Type::Modified)
        return;
    // Names of maps and floors, fields of annotations: same rows, new values.
    if (!m_rows.empty())
        Q_EMIT dataChanged(index(0, 0), index(int(m_rows.size()) - 1, ColumnCount - 1));
}

int AnnotationsModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : int(m_rows.size());
}

int AnnotationsModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

ObjectRef AnnotationsModel::refAt(int row) const {
    return {m_rows[std::size_t(row)].kind, m_rows[std::size_t(row)].id};
}

QString AnnotationsModel::mapIdAt(int row) const {
    return m_rows[std::size_t(row)].mapId;
}

QList<int> AnnotationsModel::rowsOf(const ObjectRef& ref) const {
    QList<int> rows;
    for (std::size_t i = 0; i < m_rows.size(); ++i)
        if (m_rows[i].kind == ref.kind && m_rows[i].id == ref.id)
            rows << int(i);
    return rows;
}

QVariant AnnotationsModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    switch (section) {
    case Kind:
        return QStringLiteral("Kind");
    case Name:
        return QStringLiteral("Name");
    case Tag:
        return QStringLiteral("Tag");
    case Map:
        return QStringLiteral("Map");
    case Floor:
        return QStringLiteral("Floor");
    case X:
        return QStringLiteral("x (m)");
    case Y:
        return QStringLiteral("y (m)");
    case Heading:
        return QStringLiteral("Heading (°)");
    default:
        return {};
    }
}

QVariant AnnotationsModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid() || !m_document || index.row() >= int(m_rows.size()))
        return {};
    const Row& row = m_rows[std::size_t(index.row())];
    if (role == RefKindRole)
        return int(row.kind);
    if (role == RefIdRole)
        return row.id;
    if (role == MapIdRole)
        return row.mapId;
    if (role != Qt::DisplayRole && role != Qt::EditRole)
        return {};

    const Project& p = m_document->project();
    QString name;
    std::optional<int> tag;
    std::optional<Pose2D> pose;
    if (row.kind == ObjectKind::Poi) {
        const Poi* poi = p.find<Poi>(row.id);
        if (!poi)
            return {};
        name = poi->name;
        pose = poi->pose;
    } else {
        const SwitchingNode* s = p.find<SwitchingNode>(row.id);
        if (!s)
            return {};
        name = s->name;
        tag = s->tagId;
        if (s->placements.contains(row.mapId))
            pose = s->placements.value(row.mapId);
    }
    const LocalMap* map = p.find<LocalMap>(row.mapId);
    const waymark::Floor* floor = map ? p.find<waymark::Floor>(map->floorId) : nullptr;
    switch (index.column()) {
    case Kind:
        return row.kind == ObjectKind::Poi ? QStringLiteral("POI") : QStringLiteral("node");
    case Name:
        return name;
    case Tag:
        return tag ? QVariant(*tag) : QVariant();
    case Map:
        return map ? map->name : QStringLiteral("— not placed —");
    case Floor:
        return floor ? floor->name : QString();
    case X:
        return pose ? QVariant(std::round(pose->x * 100) / 100) : QVariant();
    case Y:
        return pose ? QVariant(std::round(pose->y * 100) / 100) : QVariant();
    case Heading:
        return pose ? QVariant(std::round(pose->theta * 1800 / std::numbers::pi) / 10) : QVariant();
    default:
        return {};
    }
}

} // namespace waymark
