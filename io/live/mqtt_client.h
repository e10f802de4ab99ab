#pragma once

#include "link_status.h"

#include "model/result.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

#include <atomic>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <unordered_set>

struct mosquitto;
struct mosquitto_message;

namespace waymark {

struct MqttSettings {
    QString host = QStringLiteral("localhost");
    int port = 1883;
    QString clientId; ///< empty: "waymark-<pid>"
    QString username;
    QString password;
    QString caFile; ///< TLS when set
    int keepAliveS = 15;
    /// A persistent session: messages published for our subscriptions while we were away (QoS 1) are
    /// delivered when we are back.
    bool persistentSession = true;
    /// After a lost connection: one retry at once, then one every reconnectFastMs for reconnectFastForS
    /// (a broker restarting is back within a few seconds, and what robots send meanwhile is lost), then
    /// back-off from reconnectMinS doubling to reconnectMaxS. A broker not there at the start gets the
    /// back-off at once.
    int reconnectFastMs = 250;
    int reconnectFastForS = 5;
    int reconnectMinS = 1;
    int reconnectMaxS = 30;
    /// QoS 1 messages sent before their acknowledgement; 0 is unlimited (a publisher that must not let
    /// a burst wait on round trips, as the simulator's gateway). libmosquitto's default is 20.
    int maxInflight = 20;
    /// Small messages go out at once instead of waiting for Nagle's algorithm to fill a segment.
    bool tcpNoDelay = true;
};

/// A libmosquitto client. Network I/O runs on a thread of its own, which (re)connects by itself with
/// exponential back-off — also when the broker is not there at first, which libmosquitto's own loop
/// thread does not retry — and renews the subscriptions on every connect. Incoming messages are handed
/// to the handler on that thread. Nothing here blocks the caller or opens a dialog.
class MqttClient {
public:
    using MessageHandler = std::function<void(const QString& topic, const QByteArray& payload)>;

    MqttClient(MqttSettings settings, LinkStatus& status);
    ~MqttClient();
    MqttClient(const MqttClient&) = delete;
    MqttClient& operator=(const MqttClient&) = delete;

    void setMessageHandler(MessageHandler handler) { m_handler = std::move(handler); }
    /// Called on the network thread after every successful (re)connect, subscriptions renewed: where a
    /// robot announces itself ONLINE again. Set before start().
    void setConnectHandler(std::function<void()> handler) { m_connectHandler = std::move(handler); }
    /// The last will, sent by the broker if we vanish; set before start().
    void setWill(const QString& topic, const QByteArray& payload, int qos, bool retain);
    /// Starts connecting in the background; an error only for settings that can never work.
    Status start();
    /// Disconnects cleanly: what was published before is sent first (for at most 2 s), so no last will.
    void stop();

    /// Remembered and renewed on reconnects.
    void subscribe(const QString& filter, int qos);
    bool publish(const QString& topic, const QByteArray& payload, int qos, bool retain);
    /// Waits, at most `timeoutMs`, until the broker has acknowledged every QoS 1 message published; false
    /// when some are still out. (A client that disconnects before its PUBACKs make Mosquitto see a broken
    /// connection, and send the last will.)
    bool flush(int timeoutMs);
    bool isConnected() const { return m_connected.load(); }

private:
    void run();
    static void onConnect(mosquitto*, void* self, int rc);
    static void onDisconnect(mosquitto*, void* self, int rc);
    static void onMessage(mosquitto*, void* self, const mosquitto_message* message);
    static void onPublish(mosquitto*, void* self, int mid);

    MqttSettings m_settings;
    LinkStatus& m_status;
    mosquitto* m_mosq = nullptr;
    MessageHandler m_handler;
    std::function<void()> m_connectHandler;
    std::mutex m_mutex;
    QList<std::pair<QString, int>> m_subscriptions;
    // Message ids of QoS 1 messages not acknowledged yet, and of messages libmosquitto reported done
    // (any QoS) before publish() had noted their id: the acknowledgement can overtake it.
    std::mutex m_ackMutex;
    std::unordered_set<int> m_unacknowledged;
    std::unordered_set<int> m_doneEarly;
    std::deque<int> m_doneEarlyOrder;
    std::atomic<bool> m_connected{false};
    std::atomic<bool> m_accepted{false}; ///< the broker accepted the connection being served
    std::atomic<bool> m_running{false};
    std::atomic<bool> m_stopping{false};
    std::atomic<bool> m_finished{false};
    std::thread m_thread;
};

} // namespace waymark
