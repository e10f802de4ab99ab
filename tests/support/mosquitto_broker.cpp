#include "mosquitto_broker.h"

#include <QElapsedTimer>
#include <QFile>
#include <QTcpServer>
#include <QTcpSocket>
#include <QThread>

namespace waymark::test {

int freeTcpPort() {
    QTcpServer server;
    server.listen(QHostAddress::LocalHost, 0);
    return server.serverPort();
}

MosquittoBroker::MosquittoBroker(bool persistence)
    : m_port(freeTcpPort()) {
    QFile conf(m_dir.filePath(QStringLiteral("mosquitto.conf")));
    if (conf.open(QIODevice::WriteOnly))
        // As root, Mosquitto would switch to its own user, which cannot write the test folder.
        conf.write(QStringLiteral("listener %1 127.0.0.1\n"
                                  "user root\n"
                                  "allow_anonymous true\n"
                                  "%3"
                                  "max_queued_messages 100000\n"
                                  "log_dest file %2/mosquitto.log\n")
                       .arg(m_port)
                       .arg(m_dir.path(), persistence ? QStringLiteral("persistence true\n"
                                                                       "persistence_location %1/\n"
                                                                       "autosave_on_changes true\n"
                                                                       "autosave_interval 1\n")
                                                            .arg(m_dir.path())
                                                      : QString())
                       .toUtf8());
}

MosquittoBroker::~MosquittoBroker() {
    stop();
}

bool MosquittoBroker::start() {
    m_process = std::make_unique<QProcess>();
    m_process->setStandardOutputFile(m_dir.filePath(QStringLiteral("stdout.log")), QIODevice::Append);
    m_process->setStandardErrorFile(m_dir.filePath(QStringLiteral("stderr.log")), QIODevice::Append);
    m_process->start(QStringLiteral("/usr/sbin/mosquitto"),
                     {QStringLiteral("-c"), m_dir.filePath(QStringLiteral("mosquitto.conf"))});
    if (!m_process->waitForStarted(5000))
        return false;
    return waitUntilAccepting(5000);
}

bool MosquittoBroker::waitUntilAccepting(int timeoutMs) const {
    QElapsedTimer timer;
    timer.start();
    while (timer.elapsed() < timeoutMs) {
        QTcpSocket probe;
        probe.connectToHost(QHostAddress::LocalHost, quint16(m_port));
        if (probe.waitForConnected(200))
            return true;
        QThread::msleep(50);
    }
    return false;
}

void MosquittoBroker::kill() {
    if (m_process && m_process->state() != QProcess::NotRunning) {
        m_process->kill();
        m_process->waitForFinished(5000);
    }
}

void MosquittoBroker::stop() {
    if (m_process && m_process->state() != QProcess::NotRunning) {
        m_process->terminate();
        if (!m_process->waitForFinished(5000))
            kill();
    }
}

bool MosquittoBroker::isRunning() const {
    return m_process && m_process->state() == QProcess::Running;
}

QString MosquittoBroker::endpoint() const {
    return QStringLiteral("127.0.0.1:%1").arg(m_port);
}

bool MosquittoBroker::publish(const QString& topic, const QByteArray& payload, bool retain, int qos) const {
    QStringList args{QStringLiteral("-h"),    QStringLiteral("127.0.0.1"), QStringLiteral("-p"),
                     QString::number(m_port), QStringLiteral("-t"),        topic,
                     QStringLiteral("-q"),    QString::number(qos),        QStringLiteral("-s")};
    if (retain)
        args << QStringLiteral("-r");
    QProcess pub;
    pub.start(QStringLiteral("/usr/bin/mosquitto_pub"), args);
    if (!pub.waitForStarted(5000))
        return false;
    pub.write(payload);
    pub.closeWriteChannel();
    return pub.waitForFinished(10000) && pub.exitStatus() == QProcess::NormalExit && pub.exitCode() == 0;
}

} // namespace waymark::test
