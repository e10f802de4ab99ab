#include "simulated_fleet.h"

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QStandardPaths>

#include <sys/prctl.h>

#include <algorithm>
#include <csignal>

namespace waymark {

SimulatedFleet::SimulatedFleet(QObject* parent)
    : QObject(parent) {
    m_process.setProcessChannelMode(QProcess::SeparateChannels);
    m_process.setStandardOutputFile(QProcess::nullDevice());
    // Should the editor die without stopping it (killed, crashed), the simulator goes too (SIGTERM: its
    // robots still sign off) instead of driving on unseen.
    m_process.setChildProcessModifier([] { prctl(PR_SET_PDEATHSIG, SIGTERM); });
    connect(&m_process, &QProcess::readyReadStandardError, this, [this] {
        m_errors += m_process.readAllStandardError();
        if (m_errors.size() > 4096) // only the last lines tell why it stopped
            m_errors = m_errors.right(4096);
    });
    connect(&m_process, &QProcess::started, this, [this] { Q_EMIT runningChanged(true); });
    connect(&m_process, &QProcess::finished, this, [this](int code, QProcess::ExitStatus status) {
        const bool expected = m_stopping;
        m_stopping = false;
        Q_EMIT runningChanged(false);
        if (expected)
            return;
        const QString why = status == QProcess::CrashExit
                                ? QStringLiteral("the fleet simulator crashed")
                                : QStringLiteral("the fleet simulator stopped (exit code %1)").arg(code);
        const QStringList lines = QString::fromUtf8(m_errors).trimmed().split(QLatin1Char('\n'));
        const QString tail = lines.mid(std::max<qsizetype>(0, lines.size() - 3)).join(QLatin1Char(' '));
        Q_EMIT failed(tail.isEmpty() ? why : why + QStringLiteral(": ") + tail);
    });
    connect(&m_process, &QProcess::errorOccurred, this, [this](QProcess::ProcessError error) {
        if (error == QProcess::FailedToStart)
            Q_EMIT failed(QStringLiteral("cannot start the fleet simulator %1: %2")
                              .arg(m_process.program(), m_process.errorString()));
    });
}

SimulatedFleet::~SimulatedFleet() {
    stop();
}

QString SimulatedFleet::findProgram() {
    const QString given = qEnvironmentVariable("WAYMARK_SIM");
    if (!given.isEmpty())
        return QFileInfo(given).isExecutable() ? given : QString();
    const QDir here(QCoreApplication::applicationDirPath());
    for (const QString& candidate :
         {here.filePath(QStringLiteral("waymark-sim")), here.filePath(QStringLiteral("../sim/waymark-sim"))})
        if (QFileInfo(candidate).isExecutable())
            return QDir::cleanPath(candidate);
    return QStandardPaths::findExecutable(QStringLiteral("waymark-sim"));
}

Status SimulatedFleet::start(const QString& projectPath, quint16 linkPort, int robots) {
    if (isRunning())
        return Error{{}, {}, QStringLiteral("the simulated robots are already running"), {}};
    if (projectPath.isEmpty() || !QFileInfo::exists(projectPath))
        return Error{
            {}, {}, QStringLiteral("save the project first: the simulated robots read it from its file"), {}};
    if (linkPort == 0)
        return Error{
            {}, {}, QStringLiteral("the socket link is not listening, so the robots cannot connect"), {}};
    const QString program = findProgram();
    if (program.isEmpty())
        return Error{{},
                     {},
                     QStringLiteral("waymark-sim was not found next to waymark, in the build tree or on the "
                                    "PATH (set WAYMARK_SIM to it)"),
                     {}};
    m_errors.clear();
    m_robots = robots;
    m_process.start(program, {QStringLiteral("--project"), projectPath, QStringLiteral("--link"),
                              QStringLiteral("ws://127.0.0.1:%1").arg(linkPort), QStringLiteral("--robots"),
                              QString::number(robots)});
    return std::nullopt;
}

void SimulatedFleet::stop() {
    if (!isRunning())
        return;
    m_stopping = true;
    m_process.terminate(); // SIGTERM: the robots send OFFLINE and the simulator exits
    if (!m_process.waitForFinished(3000)) {
        m_process.kill();
        m_process.waitForFinished(1000);
    }
}

} // namespace waymark
