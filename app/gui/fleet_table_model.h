#pragma once

#include "model/fleet_model.h"

#include <QAbstractTableModel>
#include <QHash>

namespace waymark {

class LiveSession;

/// A robot's state in a few words: "driving", "FATAL: emergencyStop", "stale 4 s", "offline".
QString describeRobotState(const RobotStatus& robot, Liveness liveness, qint64 nowMs);

/// The Fleet dock's table: one row per robot of the session's latest snapshot (id, state, battery, map,
/// floor, last seen). Cells are worked out when shown, and a refresh with the same robots is one
/// dataChanged for the whole table: a thousand robots cost the GUI what the visible rows cost.
class FleetTableModel : public QAbstractTableModel {
    Q_OBJECT

public:
    enum Column { RobotColumn, StateColumn, BatteryColumn, MapColumn, FloorColumn, SeenColumn, ColumnCount };

    explicit FleetTableModel(const LiveSession* session, QObject* parent = nullptr);

    /// Follows the session's latest snapshot (rows are reset only when the set of robots changed).
    void refresh();
    /// The map (and "floor:<id>") names to show instead of ids; unknown ids are shown as such.
    void setMapNames(QHash<QString, QString> names);

    RobotKey keyAt(int row) const;
    int rowOf(const RobotKey& key) const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role = Qt::DisplayRole) const override;

private:
    QString text(const RobotStatus& robot, int column) const;

    const LiveSession* m_session;
    QList<RobotKey> m_keys; ///< the rows, as of the last refresh
    QHash<QString, QString> m_mapNames;
};

} // namespace waymark
