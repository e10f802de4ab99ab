#pragma once

#include "link_connection.h"
#include "message_ingest.h"

#include <QHash>
#include <QHostAddress>
#include <QObject>

class QTcpServer;

namespace waymark {

struct LinkServerSettings {
    QHostAddress address = QHostAddress::LocalHost;
    quint16 port = 7505; ///< 0 picks a free port
    /// Required when not listening on loopback, on the upgrade request: ?token= in the URL or an
    /// "Authorization: Bearer <token>" header. Nothing is accepted from a connection before it.
    QString token;
    /// Open connections (the upgrade pending included) from one IP address; beyond, refused at once.
    int maxConnectionsPerAddress = 32;
    /// The upgrade request's deadline and size (the message limit comes from the ingest's options).
    int handshakeTimeoutMs = 2000;
    int maxHandshakeBytes = 4096;
};

/// The embedded socket link: robots or a simulator connect straight to Waymark over a WebSocket and send
/// text frames {"topic": ..., "message": ...} carrying the same VDA 5050 messages as MQTT, so a gateway
/// can bridge the two by copying frames. Lives on its own thread (see LiveLink); decodes there. What a
/// connection may do, and what closes it, is LinkConnection's; the limits on robots are the ingest's.
class LinkServer : public QObject {
    Q_OBJECT

public:
    LinkServer(LinkServerSettings settings, MessageIngest& ingest, LinkStatus& status,
               QObject* parent = nullptr);
    ~LinkServer() override;

    /// Starts listening; call on the server's thread.
    Status listen();
    quint16 port() const;
    int clientCount() const { return int(m_clients.size()); }

public Q_SLOTS:
    /// Sends a frame to the connection the robot last spoke on; false when it has none.
    bool sendToRobot(const waymark::RobotKey& robot, const QString& topic, const QJsonObject& message);

private:
    struct Client {
        QList<RobotKey> robots;
        QList<RobotKey> signedOff; ///< said OFFLINE themselves
        NewRobotBudget newRobots;
    };
    void onNewConnection();
    void onText(LinkConnection* connection, const QByteArray& utf8);
    void onRefused(LinkConnection* connection, quint16 code, const QString& why);
    void onFinished(LinkConnection* connection);
    bool tokenRequired() const;
    bool authorize(const QByteArray& target, const QByteArray& authorization) const;

    LinkServerSettings m_settings;
    MessageIngest& m_ingest;
    LinkStatus& m_status;
    QTcpServer* m_server;
    QHash<LinkConnection*, Client> m_clients; ///< every connection, the upgrade pending included
    QHash<QHostAddress, int> m_perAddress;
    QHash<RobotKey, LinkConnection*> m_robotSockets;
};

} // namespace waymark
