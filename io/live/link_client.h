#pragma once

#include <QJsonObject>
#include <QObject>
#include <QUrl>

class QTimer;
class QWebSocket;

namespace waymark {

/// The robot's side of the embedded socket link (the simulator, a gateway): sends frames
/// {"topic": ..., "message": ...}, receives orders the same way, and reconnects by itself with back-off
/// (1 s doubling to 30 s) whenever the connection is lost.
class LinkClient : public QObject {
    Q_OBJECT

public:
    explicit LinkClient(QUrl url, QObject* parent = nullptr);
    ~LinkClient() override;

    void open();
    /// Sends what is queued, then closes (no reconnect).
    void close();
    bool isConnected() const;
    /// Drops the frame (returns false) when not connected: robots publish fresh data, not backlogs.
    bool send(const QString& topic, const QJsonObject& message);
    /// The same for a frame its sender serialised itself (compact JSON {"topic": ..., "message": ...}).
    bool sendFrame(const QByteArray& frame);

Q_SIGNALS:
    void connected();
    void disconnected();
    void frameReceived(const QString& topic, const QJsonObject& message);

private:
    void scheduleReconnect();

    QUrl m_url;
    QWebSocket* m_socket;
    QTimer* m_retry;
    int m_backoffMs = 1000;
    bool m_wanted = false;
};

} // namespace waymark
