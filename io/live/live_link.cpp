#include "live_link.h"

#include <QJsonDocument>
#include <QThread>

namespace waymark {

LiveLink::LiveLink(FleetModel& fleet, QObject* parent)
    : QObject(parent)
    , m_fleet(fleet) {}

LiveLink::~LiveLink() {
    stop();
}

Status LiveLink::listen(const LinkServerSettings& settings, const IngestOptions& options) {
    if (m_linkServer)
        return Error{QStringLiteral("link"), {}, QStringLiteral("the socket link is already listening"), {}};
    m_linkStatus = std::make_unique<LinkStatus>(QStringLiteral("socket link"));
    m_linkIngest = std::make_unique<MessageIngest>(m_fleet, *m_linkStatus, options);
    m_linkThread = new QThread(this);
    m_linkThread->setObjectName(QStringLiteral("waymark-link"));
    m_linkServer = new LinkServer(settings, *m_linkIngest, *m_linkStatus);
    m_linkServer->moveToThread(m_linkThread);
    m_linkThread->start();
    Status result;
    QMetaObject::invokeMethod(
        m_linkServer,
        [&] {
            result = m_linkServer->listen();
            m_port = m_linkServer->port();
        },
        Qt::BlockingQueuedConnection);
    m_linkStatus->setName(
        QStringLiteral("socket link ws://%1:%2").arg(settings.address.toString()).arg(m_port));
    return result;
}

quint16 LiveLink::listeningPort() const {
    return m_port;
}

Status LiveLink::connectMqtt(const MqttSettings& settings, const IngestOptions& options) {
    if (m_mqtt)
        return Error{QStringLiteral("mqtt"), {}, QStringLiteral("already connected to a broker"), {}};
    m_mqttScheme = options.scheme;
    m_mqttStatus =
        std::make_unique<LinkStatus>(QStringLiteral("MQTT %1:%2").arg(settings.host).arg(settings.port));
    m_mqttIngest = std::make_unique<MessageIngest>(m_fleet, *m_mqttStatus, options);
    m_mqtt = std::make_unique<MqttClient>(settings, *m_mqttStatus);
    MessageIngest* ingest = m_mqttIngest.get();
    m_mqtt->setMessageHandler(
        [ingest](const QString& topic, const QByteArray& payload) { ingest->ingest(topic, payload); });
    // QoS 1 with a persistent session: what is published while we reconnect is delivered afterwards.
    for (Vda5050Topic t : {Vda5050Topic::Connection, Vda5050Topic::State, Vda5050Topic::Visualization})
        m_mqtt->subscribe(options.scheme.filter(t), 1);
    return m_mqtt->start();
}

void LiveLink::stop() {
    if (m_mqtt)
        m_mqtt->stop();
    m_mqtt.reset();
    if (m_linkServer) {
        QMetaObject::invokeMethod(
            m_linkServer, [server = m_linkServer] { delete server; }, Qt::BlockingQueuedConnection);
        m_linkServer = nullptr;
        m_linkThread->quit();
        m_linkThread->wait();
        delete m_linkThread;
        m_linkThread = nullptr;
        m_port = 0;
    }
}

QList<LinkStatus*> LiveLink::statuses() const {
    QList<LinkStatus*> list;
    if (m_linkStatus)
        list << m_linkStatus.get();
    if (m_mqttStatus)
        list << m_mqttStatus.get();
    return list;
}

bool LiveLink::sendOrder(const Order& given) {
    Order order = given;
    order.header.headerId = ++m_orderHeaderId;
    const QJsonObject message = encodeOrder(order);
    if (m_mqtt && m_mqtt->isConnected())
        return m_mqtt->publish(m_mqttScheme.topic(order.header.robot, Vda5050Topic::Order),
                               QJsonDocument(message).toJson(QJsonDocument::Compact), 1, false);
    if (!m_linkServer)
        return false;
    bool sent = false;
    const QString topic = m_linkIngest->options().scheme.topic(order.header.robot, Vda5050Topic::Order);
    QMetaObject::invokeMethod(
        m_linkServer, [&] { sent = m_linkServer->sendToRobot(order.header.robot, topic, message); },
        Qt::BlockingQueuedConnection);
    return sent;
}

} // namespace waymark
