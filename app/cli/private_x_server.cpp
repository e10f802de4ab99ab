#include "private_x_server.h"

#include <QElapsedTimer>
#include <QStandardPaths>

namespace waymark::cli {

std::unique_ptr<PrivateXServer> PrivateXServer::start(QString* error) {
    const QString xvfb = QStandardPaths::findExecutable(QStringLiteral("Xvfb"));
    if (xvfb.isEmpty()) {
        *error =
            QStringLiteral("no display and no Xvfb to start one (install the xvfb package, or set DISPLAY)");
        return nullptr;
    }
    std::unique_ptr<PrivateXServer> server(new PrivateXServer);
    // -displayfd 1: Xvfb chooses a free display and writes its number on stdout once it accepts clients.
    server->m_process.setProgram(xvfb);
    server->m_process.setArguments(
        {QStringLiteral("-displayfd"), QStringLiteral("1"), QStringLiteral("-screen"), QStringLiteral("0"),
         QStringLiteral("1920x1080x24"), QStringLiteral("-nolisten"), QStringLiteral("tcp")});
    server->m_process.setStandardErrorFile(QProcess::nullDevice());
    server->m_process.start();
    if (!server->m_process.waitForStarted(10000)) {
        *error = QStringLiteral("cannot start %1: %2").arg(xvfb, server->m_process.errorString());
        return nullptr;
    }
    QByteArray number;
    QElapsedTimer timer;
    timer.start();
    while (!number.contains('\n') && timer.elapsed() < 20000) {
        if (server->m_process.state() != QProcess::Running)
            break;
        server->m_process.waitForReadyRead(500);
        number += server->m_process.readAllStandardOutput();
    }
    number = number.trimmed();
    bool ok = false;
    number.toInt(&ok);
    if (!ok) {
        *error = QStringLiteral("Xvfb did not come up (no display number within 20 s)");
        return nullptr;
    }
    server->m_display = QStringLiteral(":") + QString::fromLatin1(number);
    server->m_previousDisplay = qgetenv("DISPLAY");
    qputenv("DISPLAY", server->m_display.toLatin1());
    return server;
}

PrivateXServer::~PrivateXServer() {
    if (m_previousDisplay.isEmpty())
        qunsetenv("DISPLAY");
    else
        qputenv("DISPLAY", m_previousDisplay);
    m_process.terminate();
    if (!m_process.waitForFinished(5000))
        m_process.kill();
    m_process.waitForFinished(2000);
}

} // namespace waymark::cli
