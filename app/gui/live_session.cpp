#include "live_session.h"

#include "model/document.h"
#include "widgets/map_editor/robot_layer_item.h"

namespace waymark {

LiveSession::LiveSession(QObject* parent)
    : QObject(parent)
    , m_link(std::make_unique<LiveLink>(m_fleet)) {
    m_coalesce.setSingleShot(true);
    m_coalesce.setInterval(33);
    connect(&m_coalesce, &QTimer::timeout, this, &LiveSession::publish);
    // dataArrived comes from the transports' threads, once per batch: queued to this thread.
    connect(&m_fleet, &FleetModel::dataArrived, this, [this] {
        if (!m_coalesce.isActive())
            m_coalesce.start();
    });
    m_tick.setInterval(1000);
    connect(&m_tick, &QTimer::timeout, this, &LiveSession::publish);
    m_tick.start();
}

LiveSession::~LiveSession() {
    m_mqtt.reset();
    m_link.reset();
}

Status LiveSession::listen(const LinkServerSettings& settings) {
    Status s = m_link->listen(settings);
    for (LinkStatus* status : m_link->statuses())
        connect(status, &LinkStatus::changed, this, &LiveSession::statusChanged, Qt::UniqueConnection);
    Q_EMIT statusChanged();
    return s;
}

Status LiveSession::connectMqtt(const MqttSettings& settings) {
    disconnectMqtt();
    m_mqtt = std::make_unique<LiveLink>(m_fleet);
    Status s = m_mqtt->connectMqtt(settings);
    for (LinkStatus* status : m_mqtt->statuses())
        connect(status, &LinkStatus::changed, this, &LiveSession::statusChanged, Qt::UniqueConnection);
    Q_EMIT statusChanged();
    return s;
}

void LiveSession::disconnectMqtt() {
    if (!m_mqtt)
        return;
    m_mqtt.reset();
    Q_EMIT statusChanged();
}

void LiveSession::setProject(const Document* document) {
    QHash<QString, QString> floors;
    QHash<QString, double> pressures;
    if (document) {
        for (const LocalMap& m : document->project().maps)
            floors.insert(m.id, m.floorId);
        for (const Floor& f : document->project().floors)
            if (f.meanPressureHpa)
                pressures.insert(f.id, *f.meanPressureHpa);
    }
    m_fleet.setMapFloors(floors);
    m_fleet.setFloorPressures(pressures);
}

QList<LinkStatus*> LiveSession::statuses() const {
    QList<LinkStatus*> list = m_link->statuses();
    if (m_mqtt)
        list += m_mqtt->statuses();
    return list;
}

quint16 LiveSession::linkPort() const {
    return m_link->listeningPort();
}

bool LiveSession::sendOrder(const Order& order) {
    if (m_mqtt && m_mqtt->sendOrder(order))
        return true;
    return m_link->sendOrder(order);
}

void LiveSession::publish() {
    m_fleet.markSeen();
    for (LinkStatus* s : statuses())
        s->markSeen();
    // As much trail as the map draws (the fleet's size changes by a robot or two between snapshots).
    m_robots = m_fleet.snapshot(RobotLayerItem::trailPointsDrawn(m_robots.size()));
    Q_EMIT fleetUpdated();
}

} // namespace waymark
