#pragma once

#include "link_server.h"
#include "mqtt_client.h"
#include "vda5050_order.h"

#include <QObject>

#include <memory>

class QThread;

namespace waymark {

/// The live link of the app and of `waymark monitor`: the embedded socket link (on its own thread), an
/// MQTT client (on libmosquitto's thread), or both, all feeding one fleet model. The GUI thread never
/// touches a socket.
class LiveLink : public QObject {
    Q_OBJECT

public:
    explicit LiveLink(FleetModel& fleet, QObject* parent = nullptr);
    ~LiveLink() override;

    Status listen(const LinkServerSettings& settings, const IngestOptions& options = {});
    /// The port the embedded link listens on, 0 when it does not.
    quint16 listeningPort() const;
    Status connectMqtt(const MqttSettings& settings, const IngestOptions& options = {});
    void stop();

    /// One per transport started, in the order they were.
    QList<LinkStatus*> statuses() const;

    /// Sends an order to its robot: over MQTT when connected, else over the socket link the robot uses.
    bool sendOrder(const Order& order);

private:
    FleetModel& m_fleet;
    // The socket link.
    std::unique_ptr<LinkStatus> m_linkStatus;
    std::unique_ptr<MessageIngest> m_linkIngest;
    QThread* m_linkThread = nullptr;
    LinkServer* m_linkServer = nullptr;
    quint16 m_port = 0;
    // MQTT.
    std::unique_ptr<LinkStatus> m_mqttStatus;
    std::unique_ptr<MessageIngest> m_mqttIngest;
    std::unique_ptr<MqttClient> m_mqtt;
    TopicScheme m_mqttScheme;
    qint64 m_orderHeaderId = 0;
};

} // namespace waymark
