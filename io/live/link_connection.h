#pragma once

#include <QByteArray>
#include <QHostAddress>
#include <QObject>
#include <QString>

#include <functional>

class QTcpSocket;
class QTimer;

namespace waymark {

struct LinkConnectionLimits {
    int handshakeTimeoutMs = 2000; ///< the whole upgrade request, token included, within this
    int maxHandshakeBytes = 4096;  ///< the upgrade request's size
    qint64 maxMessageBytes = qint64(1) << 20;
};

/// The server side of one WebSocket connection (RFC 6455) of the socket link, on a TCP socket it owns.
/// Our own, not QWebSocketServer's: the token is checked on the upgrade request before anything else
/// is accepted, and every frame header is checked before its payload is held — Qt 6.4's server takes
/// unmasked client frames (§5.1: the server MUST close the connection) and reads an announced frame into
/// memory before it is refused. The connection is closed (with the status code §7.4.1 gives) on:
/// no complete upgrade request within the deadline or the byte limit (no answer, or 431), a wrong token
/// (401), an unmasked frame, reserved bits, a bad opcode or fragment order (1002), a binary frame (1003),
/// a frame or message over the limit (1009), invalid UTF-8 (1007). Lives on the server's thread.
class LinkConnection : public QObject {
    Q_OBJECT

public:
    /// Decides on the request target ("/?token=...") and the Authorization header's value.
    using Authorizer = std::function<bool(const QByteArray& target, const QByteArray& authorization)>;

    LinkConnection(QTcpSocket* socket, LinkConnectionLimits limits, Authorizer authorize,
                   QObject* parent = nullptr);
    ~LinkConnection() override;

    QHostAddress peerAddress() const { return m_peer; }
    bool isOpen() const { return m_state == State::Open; }
    void sendText(const QByteArray& utf8);
    /// Sends a close frame and ends the connection.
    void close(quint16 code, const QString& reason);
    void abort();

Q_SIGNALS:
    void opened();
    void textReceived(const QByteArray& utf8);
    /// The connection was refused or closed for breaking the protocol or a limit (before `finished`).
    void refused(quint16 code, const QString& why);
    /// The TCP connection is gone; emitted once, then the object may be deleted.
    void finished();

private:
    enum class State { Handshake, Open, Closing, Done };
    void onReadyRead();
    void readHandshake();
    void readFrames();
    void answerAndDrop(const QByteArray& status, const QString& why);
    void fail(quint16 code, const QString& why);
    void sendFrame(quint8 opcode, const QByteArray& payload);
    void onDisconnected();

    QTcpSocket* m_socket;
    LinkConnectionLimits m_limits;
    Authorizer m_authorize;
    QHostAddress m_peer;
    QTimer* m_deadline;
    State m_state = State::Handshake;
    QByteArray m_in;      ///< received, not yet parsed
    QByteArray m_message; ///< the text message being assembled from fragments
    bool m_inMessage = false;
};

} // namespace waymark
