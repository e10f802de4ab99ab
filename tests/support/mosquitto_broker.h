#pragma once

#include <QProcess>
#include <QTemporaryDir>

#include <memory>

namespace waymark::test {

/// A real Mosquitto broker (Debian's) on a free loopback port, with persistence so that sessions and
/// queued QoS 1 messages survive a restart (without, for benchmarks: persistence saves its database on
/// every change). Stopped when destroyed.
class MosquittoBroker {
public:
    explicit MosquittoBroker(bool persistence = true);
    ~MosquittoBroker();

    bool start();
    /// Kills the broker as a crash would (SIGKILL), or stops it cleanly.
    void kill();
    void stop();
    bool isRunning() const;
    int port() const { return m_port; }
    QString endpoint() const;

    /// Publishes with Debian's mosquitto_pub; true when it exited 0.
    bool publish(const QString& topic, const QByteArray& payload, bool retain = false, int qos = 1) const;

private:
    bool waitUntilAccepting(int timeoutMs) const;

    QTemporaryDir m_dir;
    int m_port = 0;
    std::unique_ptr<QProcess> m_process;
};

int freeTcpPort();

} // namespace waymark::test
