#include "sim_transport.h"

#include "vda5050_writer.h"

#include "io/live/link_client.h"

#include <QEventLoop>
#include <QJsonDocument>
#include <QTimer>

namespace waymark::sim {

namespace {
// How long a link may take to come up before the simulator says it is still trying.
constexpr int kLinkPatienceMs = 3000;
constexpr int kLinkCloseMs = 1000;
} // namespace

MqttSimTransport::MqttSimTransport(FleetSimulator& simulator, MqttSettings settings, bool gateway,
                                   QObject* parent)
    : SimTransport(parent)
    , m_simulator(simulator)
    , m_settings(std::move(settings))
    , m_gateway(gateway) {}

MqttSimTransport::~MqttSimTransport() {
    finish();
}

QString MqttSimTransport::describe() const {
    return QStringLiteral("MQTT %1:%2 (%3)")
        .arg(m_settings.host)
        .arg(m_settings.port)
        .arg(m_gateway ? QStringLiteral("one gateway connection for all robots")
                       : QStringLiteral("one connection per robot"));
}

void MqttSimTransport::watch(LinkStatus& status) {
    // The status is the context: changes are queued from the client's thread, and those still pending
    // when a connection is closed go with its status instead of reaching a deleted one.
    connect(&status, &LinkStatus::changed, &status, [this, &status] {
        status.markSeen();
        const LinkStatus::State state = status.state();
        if (state != LinkStatus::State::Reconnecting && state != LinkStatus::State::Error)
            return;
        // Robots' connections fail alike: say it once, not once per robot.
        const QString text = QStringLiteral("%1: %2").arg(toString(state), status.detail());
        if (text != m_lastProblem)
            Q_EMIT problem(m_lastProblem = text);
    });
}

Status MqttSimTransport::start() {
    const QString prefix =
        m_settings.clientId.isEmpty() ? m_simulator.options().manufacturer : m_settings.clientId;
    const TopicScheme& scheme = m_simulator.options().scheme;
    const int robots = m_simulator.robotCount();
    const int connections = m_gateway ? 1 : robots;
    for (int c = 0; c < connections; ++c) {
        MqttSettings settings = m_settings;
        settings.persistentSession = false; // robots send fresh data; nothing to collect after a break
        settings.maxInflight = 0;           // a burst of QoS 1 state messages does not wait on round trips
        Connection connection;
        const int willOf = m_gateway ? -1 : c;
        settings.clientId =
            m_gateway ? prefix + QStringLiteral("-gateway")
                      : QStringLiteral("%1-%2").arg(prefix, m_simulator.robot(c).key().serialNumber);
        connection.status = std::make_unique<LinkStatus>(describe());
        connection.client = std::make_unique<MqttClient>(settings, *connection.status);
        connection.client->setWill(m_simulator.connectionTopic(willOf), m_simulator.lastWill(willOf), 1,
                                   true);
        if (m_gateway) {
            connection.robots << -1;
            for (int i = 0; i < robots; ++i)
                connection.robots << i;
            connection.client->subscribe(
                QStringLiteral("%1/%2/%3/+/order")
                    .arg(scheme.interfaceName, scheme.majorVersion, m_simulator.options().manufacturer),
                1);
        } else {
            connection.robots << c;
            connection.client->subscribe(m_simulator.topic(c, Vda5050Topic::Order), 1);
        }
        const QList<int> announce = connection.robots;
        connection.client->setConnectHandler([this, announce] {
            m_everConnected = true;
            QMetaObject::invokeMethod(
                this, [this, announce] { Q_EMIT connected(announce); }, Qt::QueuedConnection);
        });
        connection.client->setMessageHandler([this](const QString& topic, const QByteArray& payload) {
            const QJsonObject message = QJsonDocument::fromJson(payload).object();
            QMetaObject::invokeMethod(
                this, [this, topic, message] { Q_EMIT orderReceived(topic, message); }, Qt::QueuedConnection);
        });
        watch(*connection.status);
        if (Status s = connection.client->start())
            return s;
        m_connections.push_back(std::move(connection));
    }
    return std::nullopt;
}

bool MqttSimTransport::publish(const SimMessage& message) {
    const std::size_t c = m_gateway || message.robot < 0 ? 0 : std::size_t(message.robot);
    if (c >= m_connections.size() || !m_connections[c].client->isConnected())
        return false;
    return m_connections[c].client->publish(message.topicName, message.payload, message.qos,
                                            message.retained);
}

void MqttSimTransport::finish() {
    for (Connection& c : m_connections)
        c.client->stop();
    m_connections.clear();
}

bool MqttSimTransport::everConnected() const {
    return m_everConnected;
}

LinkSimTransport::LinkSimTransport(FleetSimulator& simulator, QUrl url, QObject* parent)
    : SimTransport(parent)
    , m_simulator(simulator)
    , m_url(std::move(url)) {}

QString LinkSimTransport::describe() const {
    return QStringLiteral("the socket link %1").arg(m_url.toString(QUrl::RemoveQuery));
}

Status LinkSimTransport::start() {
    if (!m_url.isValid() ||
        (m_url.scheme() != QLatin1String("ws") && m_url.scheme() != QLatin1String("wss")) ||
        m_url.host().isEmpty() || m_url.port() <= 0)
        return Error{m_url.toString(), {}, QStringLiteral("expected ws://HOST:PORT[/?token=...]"), {}};
    m_client = new LinkClient(m_url, this);
    QList<int> all;
    for (int i = 0; i < m_simulator.robotCount(); ++i)
        all << i;
    connect(m_client, &LinkClient::connected, this, [this, all] {
        m_everConnected = m_up = true;
        Q_EMIT connected(all);
    });
    connect(m_client, &LinkClient::disconnected, this, [this] {
        if (std::exchange(m_up, false))
            Q_EMIT problem(QStringLiteral("lost %1; reconnecting").arg(describe()));
    });
    connect(m_client, &LinkClient::frameReceived, this,
            [this](const QString& topic, const QJsonObject& message) {
                if (topic.endsWith(QLatin1String("/order")))
                    Q_EMIT orderReceived(topic, message);
            });
    QTimer::singleShot(kLinkPatienceMs, this, [this] {
        if (!m_client->isConnected() && !m_everConnected)
            Q_EMIT problem(QStringLiteral("cannot reach %1 yet; retrying (every 1 s, doubling to 30 s)")
                               .arg(describe()));
    });
    m_client->open();
    return std::nullopt;
}

bool LinkSimTransport::publish(const SimMessage& message) {
    if (!m_client || !m_client->isConnected())
        return false;
    QByteArray frame;
    frame.reserve(message.payload.size() + message.topicName.size() + 32);
    frame += "{\"topic\":";
    appendJsonString(frame, message.topicName);
    frame += ",\"message\":";
    frame += message.payload;
    frame += '}';
    return m_client->sendFrame(frame);
}

void LinkSimTransport::finish() {
    if (!m_client || !m_client->isConnected())
        return;
    m_up = false; // a disconnection asked for
    QEventLoop loop;
    connect(m_client, &LinkClient::disconnected, &loop, &QEventLoop::quit);
    QTimer::singleShot(kLinkCloseMs, &loop, &QEventLoop::quit);
    m_client->close();
    loop.exec();
}

} // namespace waymark::sim
