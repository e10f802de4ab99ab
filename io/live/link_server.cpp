#include "link_server.h"

#include <QJsonDocument>
#include <QUrlQuery>
#include <QWebSocket>
#include <QWebSocketServer>

namespace waymark {

namespace {
// Qt closes a connection beyond this; below it, frames over the ingest limit are refused one by one
// and the connection stays.
constexpr qint64 kHardFrameLimitFactor = 64;
} // namespace

LinkServer::LinkServer(LinkServerSettings settings, MessageIngest& ingest, LinkStatus& status,
                       QObject* parent)
    : QObject(parent)
    , m_settings(std::move(settings))
    , m_ingest(ingest)
    , m_status(status)
    , m_server(new QWebSocketServer(QStringLiteral("Waymark"), QWebSocketServer::NonSecureMode, this)) {
    connect(m_server, &QWebSocketServer::newConnection, this, &LinkServer::onNewConnection);
    connect(m_server, &QWebSocketServer::acceptError, this, [this](QAbstractSocket::SocketError) {
        m_status.report(QStringLiteral("link:accept"),
                        QStringLiteral("a connection could not be accepted: %1").arg(m_server->errorString()),
                        QString());
    });
}

LinkServer::~LinkServer() {
    for (QWebSocket* socket : m_clients.keys())
        socket->abort();
}

bool LinkServer::tokenRequired() const {
    return !m_settings.address.isLoopback();
}

Status LinkServer::listen() {
    if (tokenRequired() && m_settings.token.isEmpty())
        return Error{
            QStringLiteral("link"),
            {},
            QStringLiteral("listening on %1 (not loopback) needs a token").arg(m_settings.address.toString()),
            {}};
    if (!m_server->listen(m_settings.address, m_settings.port)) {
        const QString why = m_server->errorString();
        m_status.setState(LinkStatus::State::Error, why);
        m_status.report(
            QStringLiteral("link:listen"),
            QStringLiteral("cannot listen on %1:%2: %3")
                .arg(m_settings.address.toString())
                .arg(m_settings.port)
                .arg(why),
            QStringLiteral("another program (or another Waymark) uses the port; choose another one"));
        return Error{QStringLiteral("link"),
                     {},
                     QStringLiteral("cannot listen on %1:%2: %3")
                         .arg(m_settings.address.toString())
                         .arg(m_settings.port)
                         .arg(why),
                     {}};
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
    while (QWebSocket* socket = m_server->nextPendingConnection()) {
        socket->setParent(this);
        socket->setMaxAllowedIncomingMessageSize(
            quint64(m_ingest.options().maxMessageBytes * kHardFrameLimitFactor));
        socket->setMaxAllowedIncomingFrameSize(
            quint64(m_ingest.options().maxMessageBytes * kHardFrameLimitFactor));
        Client client;
        client.authorised =
            !tokenRequired() ||
            QUrlQuery(socket->requestUrl()).queryItemValue(QStringLiteral("token")) == m_settings.token;
        m_clients.insert(socket, client);
        connect(socket, &QWebSocket::textMessageReceived, this,
                [this, socket](const QString& text) { onText(socket, text); });
        connect(socket, &QWebSocket::binaryMessageReceived, this, [this, socket](const QByteArray&) {
            m_ingest.reject(QStringLiteral("link:binary:") + socket->peerAddress().toString(),
                            QStringLiteral("%1 sent a binary frame").arg(socket->peerAddress().toString()),
                            QStringLiteral("frames are JSON text: {\"topic\": ..., \"message\": ...}"));
        });
        connect(socket, &QWebSocket::disconnected, this, [this, socket] { onDisconnected(socket); });
    }
}

void LinkServer::onText(QWebSocket* socket, const QString& text) {
    auto it = m_clients.find(socket);
    if (it == m_clients.end())
        return;
    const QString peer = socket->peerAddress().toString();
    const QByteArray utf8 = text.toUtf8();
    if (utf8.size() > m_ingest.options().maxMessageBytes) {
        m_ingest.reject(QStringLiteral("link:oversized:") + peer,
                        QStringLiteral("%1 sent a frame of %2 bytes (limit %3)")
                            .arg(peer)
                            .arg(utf8.size())
                            .arg(m_ingest.options().maxMessageBytes),
                        QStringLiteral("VDA 5050 messages are a few kilobytes"));
        return;
    }
    QJsonParseError error;
    const QJsonDocument doc = QJsonDocument::fromJson(utf8, &error);
    const QJsonObject frame = doc.object();
    if (!it->authorised) {
        if (frame.value(QStringLiteral("token")).toString() == m_settings.token &&
            !m_settings.token.isEmpty()) {
            it->authorised = true;
            return;
        }
        m_status.report(
            QStringLiteral("link:token:") + peer,
            QStringLiteral("%1 did not present the link token").arg(peer),
            QStringLiteral("connect with ws://host:port/?token=... or send {\"token\": ...} first"));
        socket->close(QWebSocketProtocol::CloseCodePolicyViolated, QStringLiteral("token required"));
        return;
    }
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
    if (m_ingest.ingest(topic, frame.value(QStringLiteral("message")).toObject()) ==
        MessageIngest::Outcome::Rejected)
        return;
    if (const auto parsed = parseTopic(topic, m_ingest.options().scheme)) {
        m_robotSockets.insert(parsed->robot, socket);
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

void LinkServer::onDisconnected(QWebSocket* socket) {
    const Client client = m_clients.take(socket);
    // What MQTT's last will would say: the robot did not sign off.
    for (const RobotKey& robot : client.robots)
        if (m_robotSockets.value(robot) == socket && !client.signedOff.contains(robot)) {
            m_robotSockets.remove(robot);
            ConnectionReport broken;
            broken.header.robot = robot;
            broken.state = ConnectionState::ConnectionBroken;
            m_ingest.ingest(m_ingest.options().scheme.topic(robot, Vda5050Topic::Connection),
                            QJsonObject(encodeConnection(broken)));
        } else if (m_robotSockets.value(robot) == socket) {
            m_robotSockets.remove(robot);
        }
    socket->deleteLater();
}

bool LinkServer::sendToRobot(const RobotKey& robot, const QString& topic, const QJsonObject& message) {
    QWebSocket* socket = m_robotSockets.value(robot);
    if (!socket)
        return false;
    const QJsonObject frame{{QStringLiteral("topic"), topic}, {QStringLiteral("message"), message}};
    socket->sendTextMessage(QString::fromUtf8(QJsonDocument(frame).toJson(QJsonDocument::Compact)));
    return true;
}

} // namespace waymark
