#pragma once

#include <QProcess>
#include <QString>

#include <memory>

namespace waymark::cli {

/// A private Xvfb for commands that render with VTK on a machine with no display (CI). Debian's VTK
/// renders through GLX only, so an X server is needed even for offscreen rendering. The server is
/// started with -displayfd (it picks a free display number itself), DISPLAY is pointed at it, and it
/// is stopped when this object goes.
class PrivateXServer {
public:
    /// Starts Xvfb; null with `error` set when it cannot (not installed, did not come up).
    static std::unique_ptr<PrivateXServer> start(QString* error);
    ~PrivateXServer();
    PrivateXServer(const PrivateXServer&) = delete;
    PrivateXServer& operator=(const PrivateXServer&) = delete;

    QString display() const { return m_display; }

private:
    PrivateXServer() = default;
    QProcess m_process;
    QString m_display;
    QByteArray m_previousDisplay;
};

} // namespace waymark::cli
