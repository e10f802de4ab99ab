#include "fleet_dock.h"

#include "fleet_table_model.h"
#include "live_session.h"

#include <QCheckBox>
#include <QHeaderView>
#include <QMenu>
#include <QTableView>
#include <QVBoxLayout>

namespace waymark {

FleetDock::FleetDock(LiveSession* session, QWidget* parent)
    : QDockWidget(QStringLiteral("Fleet"), parent)
    , m_session(session)
    , m_model(new FleetTableModel(session, this))
    , m_table(new QTableView)
    , m_follow(new QCheckBox(QStringLiteral("Follow the selected robot"))) {
    setObjectName(QStringLiteral("FleetDock"));
    m_table->setModel(m_model);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_table->verticalHeader()->hide();
    // Columns are fitted when robots come or go, not on every update (fitting measures rows); the state,
    // whose text changes most ("driving (warning: obstacleDetected)"), takes the room left.
    m_table->horizontalHeader()->setResizeContentsPrecision(100);
    m_table->horizontalHeader()->setSectionResizeMode(FleetTableModel::StateColumn, QHeaderView::Stretch);
    m_table->setContextMenuPolicy(Qt::CustomContextMenu);
    auto* body = new QWidget;
    auto* layout = new QVBoxLayout(body);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_table);
    layout->addWidget(m_follow);
    setWidget(body);

    connect(m_session, &LiveSession::fleetUpdated, this, &FleetDock::refresh);
    connect(m_table, &QTableView::clicked, this,
            [this](const QModelIndex& index) { Q_EMIT robotActivated(keyAt(index.row())); });
    connect(m_table, &QTableView::customContextMenuRequested, this, [this](const QPoint& pos) {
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

void FleetDock::setMapNames(QHash<QString, QString> names) {
    m_model->setMapNames(std::move(names));
}

RobotKey FleetDock::keyAt(int row) const {
    return m_model->keyAt(row);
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

void FleetDock::stopFollowing() {
    m_toFollow.clear();
    m_follow->setChecked(false);
}

void FleetDock::refresh() {
    // The selection stays on the same robot when rows come and go.
    std::optional<RobotKey> selected =
        m_table->selectionModel()->selectedRows().isEmpty()
            ? std::nullopt
            : std::optional(keyAt(m_table->selectionModel()->selectedRows().first().row()));
    m_model->refresh();
    if (!m_toFollow.isEmpty())
        for (const RobotStatus& r : m_session->robots())
            if (r.key.toString() == m_toFollow || r.key.serialNumber == m_toFollow) {
                selected = r.key;
                m_toFollow.clear();
                break;
            }
    if (selected) {
        const int row = m_model->rowOf(*selected);
        if (row >= 0 && !m_table->selectionModel()->isRowSelected(row))
            m_table->selectRow(row);
    }
    if (m_model->rowCount() != m_sizedForRows) {
        m_sizedForRows = m_model->rowCount();
        m_table->resizeColumnsToContents();
    }
}

} // namespace waymark
