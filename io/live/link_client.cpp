#include "link_client.h"

#include <QJsonDocument>
#include <QTimer>
#include <QWebSocket>

namespace waymark {

LinkClient::LinkClient(QUrl url, QObject* parent)
    : QObject(parent)
    , m_url(std::move(url))
    , m_socket(new QWebSocket(QString(), QWebSocketProtocol::VersionLatest, this))
    , m_retry(new QTimer(this)) {
    m_retry->setSingleShot(true);
    connect(m_retry, &QTimer::timeout, this, [this] {
        if (m_wanted)
            m_socket->open(m_url);
    });
    connect(m_socket, &QWebSocket::connected, this, [this] {
        m_backoffMs = 1000;
        Q_EMIT connected();
    });
    connect(m_socket, &QWebSocket::disconnected, this, &LinkClient::disconnected);
    // Also after a failed attempt (connection refused), which never reaches "connected".
    connect(m_socket, &QWebSocket::stateChanged, this, [this](QAbstractSocket::SocketState state) {
        if (state == QAbstractSocket::UnconnectedState)
            scheduleReconnect();
    });
    connect(m_socket, &QWebSocket::textMessageReceived, this, [this](const QString& text) {
        const QJsonObject frame = QJsonDocument::fromJson(text.toUtf8()).object();
        if (frame.value(QStringLiteral("topic")).isString() &&
            frame.value(QStringLiteral("message")).isObject())
            Q_EMIT frameReceived(frame.value(QStringLiteral("topic")).toString(),
                                 frame.value(QStringLiteral("message")).toObject());
    });
}

LinkClient::~LinkClient() {
    m_wanted = false;
    m_socket->abort();
}

void LinkClient::open() {
    m_wanted = true;
    m_socket->open(m_url);
}

void LinkClient::close() {
    m_wanted = false;
    m_retry->stop();
    m_socket->flush();
    m_socket->close();
}

bool LinkClient::isConnected() const {
    return m_socket->state() == QAbstractSocket::ConnectedState;
}

bool LinkClient::send(const QString& topic, const QJsonObject& message) {
    if (!isConnected())
        return false;
    const QJsonObject frame{{QStringLiteral("topic"), topic}, {QStringLiteral("message"), message}};
    return m_socket->sendTextMessage(QString::fromUtf8(QJsonDocument(frame).toJson(QJsonDocument::Compact))) >
           0;
}

bool LinkClient::sendFrame(const QByteArray& frame) {
    if (!isConnected())
        return false;
    return m_socket->sendTextMessage(QString::fromUtf8(frame)) > 0;
}

void LinkClient::scheduleReconnect() {
    if (!m_wanted || m_retry->isActive())
        return;
    m_retry->start(m_backoffMs);
    m_backoffMs = std::min(m_backoffMs * 2, 30000);
}

} // namespace waymark
