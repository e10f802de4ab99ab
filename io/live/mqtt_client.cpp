#include "mqtt_client.h"

#include <QCoreApplication>
#include <QFileInfo>

#include <mosquitto.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <optional>

namespace waymark {

namespace {
void initLibrary() {
    static std::once_flag once;
    std::call_once(once, [] { mosquitto_lib_init(); });
}

QString endpoint(const MqttSettings& s) {
    return QStringLiteral("%1:%2").arg(s.host).arg(s.port);
}
} // namespace

MqttClient::MqttClient(MqttSettings settings, LinkStatus& status)
    : m_settings(std::move(settings))
    , m_status(status) {
    initLibrary();
    if (m_settings.clientId.isEmpty())
        m_settings.clientId = QStringLiteral("waymark-%1").arg(QCoreApplication::applicationPid());
    m_mosq = mosquitto_new(m_settings.clientId.toUtf8().constData(), !m_settings.persistentSession, this);
    if (m_mosq) {
        mosquitto_connect_callback_set(m_mosq, &MqttClient::onConnect);
        mosquitto_disconnect_callback_set(m_mosq, &MqttClient::onDisconnect);
        mosquitto_message_callback_set(m_mosq, &MqttClient::onMessage);
        mosquitto_publish_callback_set(m_mosq, &MqttClient::onPublish);
    }
}

MqttClient::~MqttClient() {
    stop();
    if (m_mosq)
        mosquitto_destroy(m_mosq);
}

void MqttClient::setWill(const QString& topic, const QByteArray& payload, int qos, bool retain) {
    if (m_mosq)
        mosquitto_will_set(m_mosq, topic.toUtf8().constData(), int(payload.size()), payload.constData(), qos,
                           retain);
}

Status MqttClient::start() {
    if (!m_mosq)
        return Error{endpoint(m_settings), {}, QStringLiteral("cannot create an MQTT client"), {}};
    if (!m_settings.username.isEmpty())
        mosquitto_username_pw_set(m_mosq, m_settings.username.toUtf8().constData(),
                                  m_settings.password.isEmpty() ? nullptr
                                                                : m_settings.password.toUtf8().constData());
    if (!m_settings.caFile.isEmpty()) {
        if (!QFileInfo::exists(m_settings.caFile))
            return Error{m_settings.caFile, {}, QStringLiteral("the TLS CA file does not exist"), {}};
        const int rc = mosquitto_tls_set(m_mosq, m_settings.caFile.toUtf8().constData(), nullptr, nullptr,
                                         nullptr, nullptr);
        if (rc != MOSQ_ERR_SUCCESS)
            return Error{m_settings.caFile,
                         {},
                         QStringLiteral("TLS: %1").arg(QString::fromUtf8(mosquitto_strerror(rc))),
                         {}};
    }
    if (m_settings.host.isEmpty() || m_settings.port <= 0 || m_settings.port > 65535)
        return Error{endpoint(m_settings), {}, QStringLiteral("invalid broker address"), {}};
    // 0 here means no maximum (libmosquitto keeps 65535 then), as for mosquitto_max_inflight_messages_set.
    mosquitto_int_option(m_mosq, MOSQ_OPT_SEND_MAXIMUM, std::clamp(m_settings.maxInflight, 0, 65535));
    mosquitto_int_option(m_mosq, MOSQ_OPT_TCP_NODELAY, m_settings.tcpNoDelay ? 1 : 0);
    m_status.setState(LinkStatus::State::Connecting, endpoint(m_settings));
    m_running = true;
    m_stopping = false;
    m_finished = false;
    m_thread = std::thread([this] { run(); });
    return std::nullopt;
}

void MqttClient::run() {
    const QByteArray host = m_settings.host.toUtf8();
    int backoffMs = m_settings.reconnectMinS * 1000;
    bool everConnected = false;
    // When the last connection was lost (steady clock); unset before the first connection.
    std::optional<std::chrono::steady_clock::time_point> lostAt;
    auto pause = [this](int ms) {
        for (int waited = 0; m_running && !m_stopping && waited < ms; waited += 50)
            std::this_thread::sleep_for(std::chrono::milliseconds(std::min(50, ms - waited)));
    };
    while (m_running && !m_stopping) {
        const int rc = everConnected ? mosquitto_reconnect(m_mosq)
                                     : mosquitto_connect(m_mosq, host.constData(), m_settings.port,
                                                         m_settings.keepAliveS);
        if (rc != MOSQ_ERR_SUCCESS) {
            const bool fast = lostAt && std::chrono::steady_clock::now() - *lostAt <
                                            std::chrono::seconds(m_settings.reconnectFastForS);
            const int waitMs = fast ? m_settings.reconnectFastMs : backoffMs;
            m_status.setState(LinkStatus::State::Reconnecting,
                              QStringLiteral("%1: %2, retrying in %3 s")
                                  .arg(endpoint(m_settings), QString::fromUtf8(mosquitto_strerror(rc)))
                                  .arg(waitMs / 1000.0));
            pause(waitMs);
            if (!fast)
                backoffMs = std::min(backoffMs * 2, m_settings.reconnectMaxS * 1000);
            continue;
        }
        everConnected = true;
        // Serve the connection until it breaks, or until stop()'s DISCONNECT is out (the connect callback
        // renews subscriptions).
        int loop = MOSQ_ERR_SUCCESS;
        while (m_running && loop == MOSQ_ERR_SUCCESS)
            loop = mosquitto_loop(m_mosq, 100, 1);
        // The disconnect callback has cleared m_connected by now: whether the broker had accepted us is
        // what the connect callback noted.
        if (m_accepted.exchange(false)) {
            backoffMs = m_settings.reconnectMinS * 1000; // it had worked: start the back-off again
            lostAt = std::chrono::steady_clock::now();
        }
        m_connected = false;
        if (m_running && !m_stopping)
            m_status.setState(LinkStatus::State::Reconnecting,
                              QStringLiteral("%1: connection lost, reconnecting").arg(endpoint(m_settings)));
    }
    m_finished = true;
}

void MqttClient::stop() {
    if (!m_mosq || !m_running)
        return;
    // The DISCONNECT goes out once what was published is acknowledged; then the network thread's loop
    // ends. A connection that cannot drain in time is cut.
    if (m_connected)
        flush(2000);
    m_stopping = true;
    mosquitto_disconnect(m_mosq);
    for (int waited = 0; !m_finished && waited < 2000; waited += 10)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    m_running = false;
    if (m_thread.joinable())
        m_thread.join();
    m_connected = false;
    m_status.setState(LinkStatus::State::Idle, endpoint(m_settings));
}

void MqttClient::subscribe(const QString& filter, int qos) {
    {
        std::lock_guard lock(m_mutex);
        m_subscriptions.push_back({filter, qos});
    }
    if (m_connected)
        mosquitto_subscribe(m_mosq, nullptr, filter.toUtf8().constData(), qos);
}

bool MqttClient::publish(const QString& topic, const QByteArray& payload, int qos, bool retain) {
    if (!m_mosq)
        return false;
    int mid = 0;
    if (mosquitto_publish(m_mosq, &mid, topic.toUtf8().constData(), int(payload.size()), payload.constData(),
                          qos, retain) != MOSQ_ERR_SUCCESS)
        return false;
    if (qos > 0) {
        std::lock_guard lock(m_ackMutex);
        if (!m_doneEarly.erase(mid))
            m_unacknowledged.insert(mid);
    }
    return true;
}

bool MqttClient::flush(int timeoutMs) {
    for (int waited = 0;; waited += 5) {
        {
            std::lock_guard lock(m_ackMutex);
            if (m_unacknowledged.empty())
                return true;
        }
        if (waited >= timeoutMs || !m_connected)
            return false;
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
}

void MqttClient::onPublish(mosquitto*, void* self, int mid) {
    // Called for QoS 0 messages once written, for QoS 1 ones once acknowledged. An id publish() has not
    // noted yet is kept a while; ids come round again only after 65535 messages.
    constexpr std::size_t kKeepDone = 4096;
    auto* client = static_cast<MqttClient*>(self);
    std::lock_guard lock(client->m_ackMutex);
    if (client->m_unacknowledged.erase(mid))
        return;
    if (client->m_doneEarly.insert(mid).second)
        client->m_doneEarlyOrder.push_back(mid);
    while (client->m_doneEarlyOrder.size() > kKeepDone) {
        client->m_doneEarly.erase(client->m_doneEarlyOrder.front());
        client->m_doneEarlyOrder.pop_front();
    }
}

void MqttClient::onConnect(mosquitto* mosq, void* self, int rc) {
    auto* client = static_cast<MqttClient*>(self);
    if (rc != 0) {
        client->m_status.setState(LinkStatus::State::Error, QString::fromUtf8(mosquitto_connack_string(rc)));
        client->m_status.report(
            QStringLiteral("mqtt:connack"),
            QStringLiteral("the broker refused the connection: %1")
                .arg(QString::fromUtf8(mosquitto_connack_string(rc))),
            QStringLiteral("check the user name, password and client id the broker expects"));
        return;
    }
    client->m_connected = true;
    client->m_accepted = true;
    {
        std::lock_guard lock(client->m_mutex);
        for (const auto& [filter, qos] : client->m_subscriptions)
            mosquitto_subscribe(mosq, nullptr, filter.toUtf8().constData(), qos);
    }
    client->m_status.setState(LinkStatus::State::Connected, endpoint(client->m_settings));
    if (client->m_connectHandler)
        client->m_connectHandler();
}

void MqttClient::onDisconnect(mosquitto*, void* self, int rc) {
    auto* client = static_cast<MqttClient*>(self);
    client->m_connected = false;
    if (rc != 0) { // not asked for: the network thread reconnects with back-off
        client->m_status.report(
            QStringLiteral("mqtt:lost"),
            QStringLiteral("lost the connection to the broker %1").arg(endpoint(client->m_settings)),
            QStringLiteral("reconnecting by itself; check that the broker is running and reachable"));
    }
}

void MqttClient::onMessage(mosquitto*, void* self, const mosquitto_message* message) {
    auto* client = static_cast<MqttClient*>(self);
    if (client->m_handler)
        client->m_handler(QString::fromUtf8(message->topic),
                          QByteArray(static_cast<const char*>(message->payload), message->payloadlen));
}

} // namespace waymark
