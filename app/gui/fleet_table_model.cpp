#include "fleet_table_model.h"

#include "live_session.h"

#include <QColor>

namespace waymark {

QString describeRobotState(const RobotStatus& r, Liveness liveness, qint64 nowMs) {
    if (r.connection && *r.connection == ConnectionState::Offline)
        return QStringLiteral("offline");
    if (r.connection && *r.connection == ConnectionState::ConnectionBroken)
        return QStringLiteral("connection broken");
    if (liveness != Liveness::Live)
        return QStringLiteral("%1 %2 s")
            .arg(liveness == Liveness::Lost ? QStringLiteral("lost,") : QStringLiteral("stale,"))
            .arg((nowMs - r.lastMessageMs) / 1000);
    for (const RobotError& e : r.errors)
        if (e.level == ErrorLevel::Fatal)
            return QStringLiteral("FATAL: %1").arg(e.type);
    QString state = r.charging  ? QStringLiteral("charging")
                    : r.driving ? QStringLiteral("driving")
                                : QStringLiteral("idle");
    if (!r.errors.isEmpty())
        state += QStringLiteral(" (warning: %1)").arg(r.errors.front().type);
    return state;
}

FleetTableModel::FleetTableModel(const LiveSession* session, QObject* parent)
    : QAbstractTableModel(parent)
    , m_session(session) {}

void FleetTableModel::refresh() {
    const std::vector<RobotStatus>& robots = m_session->robots();
    bool same = std::size_t(m_keys.size()) == robots.size();
    for (std::size_t i = 0; same && i < robots.size(); ++i)
        same = m_keys[qsizetype(i)] == robots[i].key;
    if (same) {
        if (!m_keys.isEmpty())
            Q_EMIT dataChanged(index(0, 0), index(int(m_keys.size()) - 1, ColumnCount - 1));
        return;
    }
    beginResetModel();
    m_keys.clear();
    for (const RobotStatus& r : robots)
        m_keys << r.key;
    endResetModel();
}

void FleetTableModel::setMapNames(QHash<QString, QString> names) {
    if (names == m_mapNames)
        return;
    m_mapNames = std::move(names);
    if (!m_keys.isEmpty())
        Q_EMIT dataChanged(index(0, MapColumn), index(int(m_keys.size()) - 1, FloorColumn));
}

RobotKey FleetTableModel::keyAt(int row) const {
    return row >= 0 && row < m_keys.size() ? m_keys[row] : RobotKey{};
}

int FleetTableModel::rowOf(const RobotKey& key) const {
    return int(m_keys.indexOf(key));
}

int FleetTableModel::rowCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : int(m_keys.size());
}

int FleetTableModel::columnCount(const QModelIndex& parent) const {
    return parent.isValid() ? 0 : ColumnCount;
}

QVariant FleetTableModel::data(const QModelIndex& index, int role) const {
    const std::vector<RobotStatus>& robots = m_session->robots();
    // The rows are the snapshot's as of the last refresh; the snapshot only changes right before one.
    if (!index.isValid() || std::size_t(index.row()) >= robots.size() ||
        !(robots[std::size_t(index.row())].key == m_keys[index.row()]))
        return {};
    const RobotStatus& r = robots[std::size_t(index.row())];
    switch (role) {
    case Qt::DisplayRole:
        return text(r, index.column());
    case Qt::ForegroundRole: {
        const Liveness liveness = m_session->fleet().liveness(r);
        if (liveness != Liveness::Live)
            return QColor(140, 140, 140);
        return r.hasFatalError() ? QVariant(QColor(200, 20, 20)) : QVariant();
    }
    default:
        return {};
    }
}

QString FleetTableModel::text(const RobotStatus& r, int column) const {
    const FleetModel& fleet = m_session->fleet();
    switch (column) {
    case RobotColumn:
        return r.key.toString();
    case StateColumn:
        return describeRobotState(r, fleet.liveness(r), fleet.now());
    case BatteryColumn:
        return r.batteryCharge ? QStringLiteral("%1 %%2")
                                     .arg(*r.batteryCharge, 0, 'f', 0)
                                     .arg(r.charging ? QStringLiteral(" ⚡") : QString())
                               : QStringLiteral("—");
    case MapColumn: {
        const QString mapId = r.position ? r.position->mapId : QString();
        return mapId.isEmpty()             ? QStringLiteral("—")
               : fleet.isUnknownMap(mapId) ? QStringLiteral("%1 (unknown map)").arg(mapId)
                                           : m_mapNames.value(mapId, mapId);
    }
    case FloorColumn: {
        const QString floor = fleet.floorOf(r);
        return floor.isEmpty() ? QStringLiteral("—")
                               : m_mapNames.value(QStringLiteral("floor:") + floor, floor);
    }
    case SeenColumn:
        return QStringLiteral("%1 s ago")
            .arg(std::max<qint64>(0, fleet.now() - r.lastMessageMs) / 1000.0, 0, 'f', 1);
    }
    return {};
}

QVariant FleetTableModel::headerData(int section, Qt::Orientation orientation, int role) const {
    if (orientation != Qt::Horizontal || role != Qt::DisplayRole)
        return {};
    static const char* const names[] = {"Robot", "State", "Battery", "Map", "Floor", "Last seen"};
    return section >= 0 && section < ColumnCount ? QString::fromLatin1(names[section]) : QVariant();
}

} // namespace waymark
