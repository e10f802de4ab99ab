#pragma once

#include "message_ingest.h"

#include <QHash>
#include <QHostAddress>
#include <QObject>

class QWebSocket;
class QWebSocketServer;

namespace waymark {

struct LinkServerSettings {
    QHostAddress address = QHostAddress::LocalHost;
    quint16 port = 7505; ///< 0 picks a free port
    /// Required (as ?token= in the URL or a first frame {"token": ...}) when not listening on loopback.
    QString token;
};

/// The embedded socket link: robots or a simulator connect straight to Waymark over a WebSocket and send
/// text frames {"topic": ..., "message": ...} carrying the same VDA 5050 messages as MQTT, so a gateway
/// can bridge the two by copying frames. Lives on its own thread (see LiveLink); decodes there.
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
        bool authorised = false;
        QList<RobotKey> robots;
        QList<RobotKey> signedOff; ///< said OFFLINE themselves
    };
    void onNewConnection();
    void onText(QWebSocket* socket, const QString& text);
    void onDisconnected(QWebSocket* socket);
    bool tokenRequired() const;

    LinkServerSettings m_settings;
    MessageIngest& m_ingest;
    LinkStatus& m_status;
    QWebSocketServer* m_server;
    QHash<QWebSocket*, Client> m_clients;
    QHash<RobotKey, QWebSocket*> m_robotSockets;
};

} // namespace waymark
