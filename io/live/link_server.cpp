#include "link_server.h"

#include <QJsonDocument>
#include <QTcpServer>
#include <QTcpSocket>
#include <QUrl>
#include <QUrlQuery>

namespace waymark {

namespace {

/// Compares in time independent of where the texts differ, so that the token cannot be guessed from
/// how fast a wrong one is refused.
bool sameSecret(const QByteArray& a, const QByteArray& b) {
    unsigned char diff = a.size() == b.size() ? 0 : 1;
    for (qsizetype i = 0; i < a.size(); ++i)
        diff |= static_cast<unsigned char>(a[i] ^ b[i % std::max<qsizetype>(1, b.size())]);
    return diff == 0 && !b.isEmpty();
}

} // namespace

LinkServer::LinkServer(LinkServerSettings settings, MessageIngest& ingest, LinkStatus& status,
                       QObject* parent)
    : QObject(parent)
    , m_settings(std::move(settings))
    , m_ingest(ingest)
    , m_status(status)
    , m_server(new QTcpServer(this)) {
    connect(m_server, &QTcpServer::newConnection, this, &LinkServer::onNewConnection);
    connect(m_server, &QTcpServer::acceptError, this, [this](QAbstractSocket::SocketError) {
        m_status.report(QStringLiteral("link:accept"),
                        QStringLiteral("a connection could not be accepted: %1").arg(m_server->errorString()),
                        QString());
    });
}

LinkServer::~LinkServer() {
    const QList<LinkConnection*> connections = m_clients.keys();
    m_clients.clear();
    for (LinkConnection* connection : connections) {
        connection->disconnect(this);
        connection->abort();
    }
}

bool LinkServer::tokenRequired() const {
    return !m_settings.address.isLoopback();
}

bool LinkServer::authorize(const QByteArray& target, const QByteArray& authorization) const {
    if (!tokenRequired())
        return true;
    const QByteArray token = m_settings.token.toUtf8();
    const QUrlQuery query(QUrl::fromEncoded(target));
    if (query.hasQueryItem(QStringLiteral("token")) &&
        sameSecret(query.queryItemValue(QStringLiteral("token"), QUrl::FullyDecoded).toUtf8(), token))
        return true;
    return authorization.startsWith("Bearer ") && sameSecret(authorization.mid(7).trimmed(), token);
}

Status LinkServer::listen() {
    if (tokenRequired() && m_settings.token.isEmpty())
        return Error{
            QStringLiteral("link"),
            {},
            QStringLiteral("listening on %1 (not loopback) needs a token").arg(m_settings.address.toString()),
            {}};
    if (!m_server->listen(m_settings.address, m_settings.port)) {
        const QString why = QStringLiteral("cannot listen on %1:%2: %3")
                                .arg(m_settings.address.toString())
                                .arg(m_settings.port)
                                .arg(m_server->errorString());
        m_status.setState(LinkStatus::State::Error, m_server->errorString());
        m_status.report(
            QStringLiteral("link:listen"), why,
            QStringLiteral("another program (or another Waymark) uses the port; choose another one"));
        return Error{QStringLiteral("link"), {}, why, {}};
    }
    m_status.setState(LinkStatus::State::Connected, QStringLiteral("listening on ws://%1:%2")
                                                        .arg(m_settings.address.toString())
                                                        .arg(m_server->serverPort()));
    return std::nullopt;
}

quint16 LinkServer::port() const {
    return m_server->serverPort();
}

void LinkServer::onNewConnection() {
    while (QTcpSocket* socket = m_server->nextPendingConnection()) {
        const QHostAddress peer = socket->peerAddress();
        int& open = m_perAddress[peer];
        if (open >= m_settings.maxConnectionsPerAddress) {
            m_status.report(QStringLiteral("link:connections:") + peer.toString(),
                            QStringLiteral("%1 opened more than %2 connections; the others were refused")
                                .arg(peer.toString())
                                .arg(m_settings.maxConnectionsPerAddress),
                            QStringLiteral("one connection carries any number of robots; see Security in "
                                           "the README for the limit"));
            socket->abort();
            socket->deleteLater();
            continue;
        }
        ++open;
        LinkConnectionLimits limits;
        limits.handshakeTimeoutMs = m_settings.handshakeTimeoutMs;
        limits.maxHandshakeBytes = m_settings.maxHandshakeBytes;
        limits.maxMessageBytes = m_ingest.options().maxMessageBytes;
        auto* connection = new LinkConnection(
            socket, limits,
            [this](const QByteArray& target, const QByteArray& authorization) {
                return authorize(target, authorization);
            },
            this);
        m_clients.insert(connection, Client{});
        connect(connection, &LinkConnection::textReceived, this,
                [this, connection](const QByteArray& utf8) { onText(connection, utf8); });
        connect(connection, &LinkConnection::refused, this,
                [this, connection](quint16 code, const QString& why) { onRefused(connection, code, why); });
        connect(connection, &LinkConnection::finished, this, [this, connection] { onFinished(connection); });
    }
}

void LinkServer::onRefused(LinkConnection* connection, quint16 code, const QString& why) {
    const QString peer = connection->peerAddress().toString();
    if (code == 0) { // the upgrade: nothing of the connection was accepted
        m_status.report(QStringLiteral("link:upgrade:") + peer,
                        QStringLiteral("%1 was refused: %2").arg(peer, why),
                        QStringLiteral("connect with ws://host:port/?token=... (the token is needed off "
                                       "loopback)"));
        return;
    }
    m_ingest.reject(
        QStringLiteral("link:protocol:%1:%2").arg(peer).arg(code),
        QStringLiteral("%1 sent %2; connection closed (%3)").arg(peer, why).arg(code),
        QStringLiteral("frames are masked JSON text {\"topic\": ..., \"message\": ...} of at most "
                       "%1 bytes")
            .arg(m_ingest.options().maxMessageBytes));
}

void LinkServer::onText(LinkConnection* connection, const QByteArray& utf8) {
    auto it = m_clients.find(connection);
    if (it == m_clients.end())
        return;
    const QString peer = connection->peerAddress().toString();
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(utf8, &error);
    const QJsonObject frame = doc.object();
    if (error.error != QJsonParseError::NoError || !doc.isObject() ||
        !frame.value(QStringLiteral("topic")).isString() ||
        !frame.value(QStringLiteral("message")).isObject()) {
        m_ingest.reject(
            QStringLiteral("link:frame:") + peer,
            error.error != QJsonParseError::NoError
                ? QStringLiteral("%1 sent a frame that is not JSON: %2").arg(peer, error.errorString())
                : QStringLiteral("%1 sent a frame without a \"topic\" string and a \"message\" object")
                      .arg(peer),
            QStringLiteral(
                "frames are {\"topic\": \"uagv/v2/<manufacturer>/<serial>/state\", \"message\": {...}}"));
        return;
    }
    const QString topic = frame.value(QStringLiteral("topic")).toString();
    if (m_ingest.ingest(topic, frame.value(QStringLiteral("message")).toObject(), &it->newRobots) !=
        MessageIngest::Outcome::Applied)
        return;
    if (const auto parsed = parseTopic(topic, m_ingest.options().scheme)) {
        m_robotSockets.insert(parsed->robot, connection);
        if (!it->robots.contains(parsed->robot))
            it->robots << parsed->robot;
        if (parsed->topic == Vda5050Topic::Connection) {
            const bool offline = frame.value(QStringLiteral("message"))
                                     .toObject()
                                     .value(QStringLiteral("connectionState"))
                                     .toString() == QLatin1String("OFFLINE");
            it->signedOff.removeAll(parsed->robot);
            if (offline)
                it->signedOff << parsed->robot;
        }
    }
}

void LinkServer::onFinished(LinkConnection* connection) {
    const auto it = m_clients.find(connection);
    if (it == m_clients.end())
        return;
    const Client client = *it;
    m_clients.erase(it);
    const QHostAddress peer = connection->peerAddress();
    if (--m_perAddress[peer] <= 0)
        m_perAddress.remove(peer);
    // What MQTT's last will would say: the robot did not sign off.
    for (const RobotKey& robot : client.robots)
        if (m_robotSockets.value(robot) == connection && !client.signedOff.contains(robot)) {
            m_robotSockets.remove(robot);
            ConnectionReport broken;
            broken.header.robot = robot;
            broken.state = ConnectionState::ConnectionBroken;
            m_ingest.ingest(m_ingest.options().scheme.topic(robot, Vda5050Topic::Connection),
                            QJsonObject(encodeConnection(broken)));
        } else if (m_robotSockets.value(robot) == connection) {
            m_robotSockets.remove(robot);
        }
    connection->deleteLater();
}

bool LinkServer::sendToRobot(const RobotKey& robot, const QString& topic, const QJsonObject& message) {
    LinkConnection* connection = m_robotSockets.value(robot);
    if (!connection || !connection->isOpen())
        return false;
    const QJsonObject frame{{QStringLiteral("topic"), topic}, {QStringLiteral("message"), message}};
    connection->sendText(QJsonDocument(frame).toJson(QJsonDocument::Compact));
    return true;
}

} // namespace waymark
