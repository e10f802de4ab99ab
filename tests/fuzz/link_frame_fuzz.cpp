// The socket link (io/live/link_server) from the wire: the input is every byte one client sends on a
// fresh TCP connection, the HTTP upgrade included (the seeds start with one), so the handshake, the
// WebSocket framing (masking, fragments, control frames, sizes), the {"topic", "message"} envelope and
// the ingest behind it are all reached. A fresh server and fleet each time; events are pumped until the
// server has nothing left to do, then the client goes away and the server cleans up.
#include "fuzz_input.h"

#include "io/live/link_server.h"

#include <QAbstractEventDispatcher>
#include <QCoreApplication>
#include <QTcpSocket>

#include <cstdlib>

namespace {

/// Runs the events that are pending, and those they cause, until none are left.
void settle() {
    QAbstractEventDispatcher* dispatcher = QAbstractEventDispatcher::instance();
    for (int idle = 0; idle < 3;) {
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
        idle = dispatcher->processEvents(QEventLoop::AllEvents) ? 0 : idle + 1;
    }
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    using namespace waymark;
    fuzz::ensureApplication();
    FleetModel fleet;
    LinkStatus status(QStringLiteral("fuzz"));
    MessageIngest ingest(fleet, status);
    LinkServerSettings settings;
    settings.port = 0;
    {
        LinkServer server(settings, ingest, status);
        if (server.listen())
            std::abort(); // no free loopback port: the harness, not the input
        QTcpSocket client;
        client.connectToHost(QHostAddress::LocalHost, server.port());
        if (!client.waitForConnected(5000))
            std::abort();
        // Like a real client: the upgrade request, then the frames once the server has answered it
        // (frames that came in one packet with the request were left unread when tried).
        const QByteArray input = fuzz::bytesOf(data, size);
        const qsizetype end = input.indexOf("\r\n\r\n");
        const qsizetype split = end < 0 ? input.size() : end + 4;
        client.write(input.left(split));
        client.flush();
        for (int round = 0; round < 1000 && client.bytesAvailable() == 0 &&
                            client.state() == QAbstractSocket::ConnectedState;
             ++round)
            QCoreApplication::processEvents(QEventLoop::AllEvents, 1);
        if (split < input.size() && client.state() == QAbstractSocket::ConnectedState) {
            client.write(input.mid(split));
            client.flush();
        }
        settle();
        client.abort();
        settle();
    }
    settle();
    return 0;
}
