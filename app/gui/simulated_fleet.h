#pragma once

#include "model/result.h"

#include <QObject>
#include <QProcess>

namespace waymark {

/// The fleet simulator (`waymark-sim`) run as a child process on the editor's own socket link, so that
/// there are robots to watch with no fleet and no broker at hand. It reads the project from its file.
class SimulatedFleet : public QObject {
    Q_OBJECT

public:
    explicit SimulatedFleet(QObject* parent = nullptr);
    /// Stops the robots (they sign off OFFLINE) before the editor goes.
    ~SimulatedFleet() override;

    /// Where waymark-sim is: $WAYMARK_SIM, next to this executable, in the build tree's sim/, or on the
    /// PATH; empty when nowhere.
    static QString findProgram();

    Status start(const QString& projectPath, quint16 linkPort, int robots);
    void stop();
    bool isRunning() const { return m_process.state() != QProcess::NotRunning; }
    int robots() const { return m_robots; }

Q_SIGNALS:
    void runningChanged(bool running);
    /// The simulator ended by itself: why, with the last lines it wrote.
    void failed(const QString& message);

private:
    QProcess m_process;
    QByteArray m_errors;
    bool m_stopping = false;
    int m_robots = 0;
};

} // namespace waymark
