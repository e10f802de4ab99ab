#pragma once

#include "io/live/live_link.h"
#include "model/fleet_model.h"

#include <QObject>
#include <QTimer>

#include <memory>
#include <vector>

namespace waymark {

class Document;

/// The app's live link: the fleet model, the embedded socket link (listening on loopback from the
/// start, so a robot or `waymark-sim --link` can connect at once) and, when asked, an MQTT broker.
/// Whatever the message rate, the GUI hears of changes at most every ~33 ms (`fleetUpdated`), plus once
/// a second so that silent robots turn stale on screen.
class LiveSession : public QObject {
    Q_OBJECT

public:
    static constexpr quint16 kDefaultLinkPort = 7505;

    explicit LiveSession(QObject* parent = nullptr);
    ~LiveSession() override;

    /// Starts the embedded link; on failure (port in use) the problem shows in the link's status.
    Status listen(const LinkServerSettings& settings);
    Status connectMqtt(const MqttSettings& settings);
    void disconnectMqtt();
    bool mqttConnected() const { return m_mqtt != nullptr; }

    /// Map ids and floors of the open project, for the robots' floors and "unknown map".
    void setProject(const Document* document);

    FleetModel& fleet() { return m_fleet; }
    const FleetModel& fleet() const { return m_fleet; }
    const std::vector<RobotStatus>& robots() const { return m_robots; }
    QList<LinkStatus*> statuses() const;
    quint16 linkPort() const;
    bool sendOrder(const Order& order);
    /// Takes a snapshot of the fleet and hands it to the views now (otherwise at most every 33 ms after
    /// new data, and once a second).
    void publish();

Q_SIGNALS:
    void fleetUpdated();
    void statusChanged();

private:
    FleetModel m_fleet;
    std::unique_ptr<LiveLink> m_link; ///< the socket link
    std::unique_ptr<LiveLink> m_mqtt; ///< MQTT, when connected
    QTimer m_coalesce;
    QTimer m_tick;
    std::vector<RobotStatus> m_robots;
};

} // namespace waymark
