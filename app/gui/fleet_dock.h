#pragma once

#include "model/fleet_model.h"

#include <QDockWidget>

class QCheckBox;
class QTableView;

namespace waymark {

class FleetTableModel;
class LiveSession;

/// The robots the links report: id, state, battery, map and floor, last seen. Clicking a robot centres
/// the map on it; "Follow" keeps it centred; the context menu sends it to a POI.
class FleetDock : public QDockWidget {
    Q_OBJECT

public:
    FleetDock(LiveSession* session, QWidget* parent = nullptr);

    /// The map names to show instead of ids (unknown ids are shown as such).
    void setMapNames(QHash<QString, QString> names);
    std::optional<RobotKey> followed() const;
    /// Selects and follows a robot ("manufacturer/serial" or just the serial number), now or as soon as
    /// it is first heard from.
    void follow(const QString& robot);
    void stopFollowing();
    QTableView* table() const { return m_table; }

Q_SIGNALS:
    void robotActivated(const waymark::RobotKey& robot);
    void sendToPoiRequested(const waymark::RobotKey& robot);

private:
    void refresh();
    RobotKey keyAt(int row) const;

    LiveSession* m_session;
    FleetTableModel* m_model;
    QTableView* m_table;
    QCheckBox* m_follow;
    QString m_toFollow;
    int m_sizedForRows = -1; ///< the row count the columns were last fitted to
};

} // namespace waymark
