#pragma once

#include "fleet_simulator.h"

#include "io/live/link_status.h"
#include "io/live/mqtt_client.h"

#include <QObject>
#include <QUrl>

#include <memory>
#include <vector>

namespace waymark {
class LinkClient;
}

namespace waymark::sim {

/// Where the simulator's messages go. Lives on the simulator's thread; its signals arrive there.
class SimTransport : public QObject {
    Q_OBJECT

public:
    using QObject::QObject;

    /// Starts connecting in the background; an error only for settings that can never work.
    virtual Status start() = 0;
    /// False when the message could not be handed on (not connected): robots send fresh data, they do
    /// not queue a backlog while the transport is down.
    virtual bool publish(const SimMessage& message) = 0;
    /// Sends what was published and disconnects cleanly (so no last will).
    virtual void finish() = 0;
    virtual bool everConnected() const = 0;
    virtual QString describe() const = 0;

Q_SIGNALS:
    /// (Re)connected: these robots (-1: the gateway) announce themselves ONLINE.
    void connected(const QList<int>& robots);
    void orderReceived(const QString& topic, const QJsonObject& message);
    /// Something whoever runs the simulator should know (a broker that is not there, a lost link).
    void problem(const QString& message);
};

/// VDA 5050 over MQTT (libmosquitto through MqttClient). By default every robot has a connection of its
/// own, as real robots do, with its own last will (CONNECTIONBROKEN, retained) and its own order
/// subscription. As a gateway, one connection carries every robot's topics — what scales to a
/// thousand robots; MQTT keeps one last will per connection, so the gateway's will is the
/// CONNECTIONBROKEN of the gateway itself (serial number "gateway"), which it announces ONLINE
/// and OFFLINE like a robot, and robots behind a gateway that died go stale and lost by timeout.
/// Connection and state messages are sent with QoS 1, visualization with QoS 0.
class MqttSimTransport : public SimTransport {
    Q_OBJECT

public:
    MqttSimTransport(FleetSimulator& simulator, MqttSettings settings, bool gateway,
                     QObject* parent = nullptr);
    ~MqttSimTransport() override;

    Status start() override;
    bool publish(const SimMessage& message) override;
    void finish() override;
    bool everConnected() const override;
    QString describe() const override;

private:
    struct Connection {
        std::unique_ptr<LinkStatus> status;
        std::unique_ptr<MqttClient> client;
        QList<int> robots; ///< announced on (re)connect
    };
    void watch(LinkStatus& status);

    FleetSimulator& m_simulator;
    MqttSettings m_settings;
    bool m_gateway;
    std::vector<Connection> m_connections;
    std::atomic<bool> m_everConnected{false};
    QString m_lastProblem;
};

/// The embedded socket link: one WebSocket to Waymark (or `waymark monitor --listen`) carries every
/// robot's frames {"topic": ..., "message": ...} and brings their orders; it reconnects by itself.
/// Waymark marks the robots of a connection that breaks CONNECTIONBROKEN, as a last will would.
class LinkSimTransport : public SimTransport {
    Q_OBJECT

public:
    LinkSimTransport(FleetSimulator& simulator, QUrl url, QObject* parent = nullptr);

    Status start() override;
    bool publish(const SimMessage& message) override;
    void finish() override;
    bool everConnected() const override { return m_everConnected; }
    QString describe() const override;

private:
    FleetSimulator& m_simulator;
    QUrl m_url;
    LinkClient* m_client = nullptr;
    bool m_everConnected = false;
    bool m_up = false;
};

} // namespace waymark::sim
