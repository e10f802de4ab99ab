#include "fleet_dock.h"

#include "live_session.h"

#include <QCheckBox>
#include <QHeaderView>
#include <QMenu>
#include <QTableWidget>
#include <QVBoxLayout>

namespace waymark {

namespace {
enum Column { RobotColumn, StateColumn, BatteryColumn, MapColumn, FloorColumn, SeenColumn, ColumnCount };
}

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

FleetDock::FleetDock(LiveSession* session, QWidget* parent)
    : QDockWidget(QStringLiteral("Fleet"), parent)
    , m_session(session)
    , m_table(new QTableWidget(0, ColumnCount))
    , m_follow(new QCheckBox(QStringLiteral("Follow the selected robot"))) {
    setObjectName(QStringLiteral("FleetDock"));
    m_table->setHorizontalHeaderLabels({QStringLiteral("Robot"), QStringLiteral("State"),
                                        QStringLiteral("Battery"), QStringLiteral("Map"),
                                        QStringLiteral("Floor"), QStringLiteral("Last seen")});
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->hide();
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::ResizeToContents);
    m_table->setContextMenuPolicy(Qt::CustomContextMenu);
    auto* body = new QWidget;
    auto* layout = new QVBoxLayout(body);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_table);
    layout->addWidget(m_follow);
    setWidget(body);

    connect(m_session, &LiveSession::fleetUpdated, this, &FleetDock::refresh);
    connect(m_table, &QTableWidget::cellClicked, this,
            [this](int row, int) { Q_EMIT robotActivated(keyAt(row)); });
    connect(m_table, &QTableWidget::customContextMenuRequested, this, [this](const QPoint& pos) {
        const int row = m_table->rowAt(pos.y());
        if (row < 0)
            return;
        const RobotKey key = keyAt(row);
        QMenu menu(this);
        menu.addAction(QStringLiteral("Centre on %1").arg(key.toString()), this,
                       [this, key] { Q_EMIT robotActivated(key); });
        menu.addAction(QStringLiteral("Send %1 to a POI…").arg(key.toString()), this,
                       [this, key] { Q_EMIT sendToPoiRequested(key); });
        menu.exec(m_table->viewport()->mapToGlobal(pos));
    });
}

RobotKey FleetDock::keyAt(int row) const {
    const QTableWidgetItem* item = m_table->item(row, RobotColumn);
    return item ? RobotKey{item->data(Qt::UserRole).toString(), item->data(Qt::UserRole + 1).toString()}
                : RobotKey{};
}

std::optional<RobotKey> FleetDock::followed() const {
    if (!m_follow->isChecked() || m_table->selectionModel()->selectedRows().isEmpty())
        return std::nullopt;
    return keyAt(m_table->selectionModel()->selectedRows().first().row());
}

void FleetDock::follow(const QString& robot) {
    m_toFollow = robot;
    m_follow->setChecked(true);
    refresh();
}

void FleetDock::refresh() {
    const FleetModel& fleet = m_session->fleet();
    const std::vector<RobotStatus>& robots = m_session->robots();
    const qint64 now = fleet.now();
    // Rows follow the (sorted) snapshot; the selection stays on the same robot.
    std::optional<RobotKey> selected =
        m_table->selectionModel()->selectedRows().isEmpty()
            ? std::nullopt
            : std::optional(keyAt(m_table->selectionModel()->selectedRows().first().row()));
    if (!m_toFollow.isEmpty())
        for (const RobotStatus& r : robots)
            if (r.key.toString() == m_toFollow || r.key.serialNumber == m_toFollow) {
                selected = r.key;
                m_toFollow.clear();
                break;
            }
    m_table->setRowCount(int(robots.size()));
    for (int row = 0; row < int(robots.size()); ++row) {
        const RobotStatus& r = robots[std::size_t(row)];
        const Liveness liveness = fleet.liveness(r);
        const auto set = [&](int column, const QString& text) {
            QTableWidgetItem* item = m_table->item(row, column);
            if (!item) {
                item = new QTableWidgetItem;
                m_table->setItem(row, column, item);
            }
            if (item->text() != text)
                item->setText(text);
            item->setForeground(
                liveness == Liveness::Live
                    ? (r.hasFatalError() ? QColor(200, 20, 20) : palette().color(QPalette::Text))
                    : QColor(140, 140, 140));
            return item;
        };
        QTableWidgetItem* id = set(RobotColumn, r.key.toString());
        id->setData(Qt::UserRole, r.key.manufacturer);
        id->setData(Qt::UserRole + 1, r.key.serialNumber);
        set(StateColumn, describeRobotState(r, liveness, now));
        set(BatteryColumn, r.batteryCharge ? QStringLiteral("%1 %%2")
                                                 .arg(*r.batteryCharge, 0, 'f', 0)
                                                 .arg(r.charging ? QStringLiteral(" ⚡") : QString())
                                           : QStringLiteral("—"));
        const QString mapId = r.position ? r.position->mapId : QString();
        set(MapColumn, mapId.isEmpty()             ? QStringLiteral("—")
                       : fleet.isUnknownMap(mapId) ? QStringLiteral("%1 (unknown map)").arg(mapId)
                                                   : m_mapNames.value(mapId, mapId));
        const QString floor = fleet.floorOf(r);
        set(FloorColumn, floor.isEmpty() ? QStringLiteral("—")
                                         : m_mapNames.value(QStringLiteral("floor:") + floor, floor));
        set(SeenColumn,
            QStringLiteral("%1 s ago").arg(std::max<qint64>(0, now - r.lastMessageMs) / 1000.0, 0, 'f', 1));
        if (selected && r.key == *selected && !m_table->item(row, 0)->isSelected())
            m_table->selectRow(row);
    }
}

} // namespace waymark
