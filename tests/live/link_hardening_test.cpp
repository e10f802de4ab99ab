// Issue 15, faults 2-4: the socket link against clients that do not play by the rules, spoken to with
// real sockets: QWebSocket where a client would use one, a raw QTcpSocket where the test needs bytes no
// WebSocket client sends (an unmasked frame, a frame header announcing 60 MB).
#include "io/live/link_client.h"
#include "io/live/live_link.h"

#include <QCryptographicHash>
#include <QJsonDocument>
#include <QRandomGenerator>
#include <QTcpSocket>
#include <QTest>
#include <QWebSocket>
#include <QtEndian>

#include <gtest/gtest.h>

#include <memory>

using namespace waymark;

namespace {

bool waitFor(const std::function<bool()>& condition, int timeoutMs = 5000) {
    QElapsedTimer timer;
    timer.start();
    while (!condition() && timer.elapsed() < timeoutMs)
        QTest::qWait(10);
    return condition();
}

QString stateFrame(const QString& manufacturer, const QString& serial) {
    StateReport s;
    s.header.robot = {manufacturer, serial};
    s.header.timestamp = QDateTime::currentDateTimeUtc();
    s.position = AgvPosition{2, 3, 0.5, QStringLiteral("icu"), true};
    return QString::fromUtf8(
        QJsonDocument(QJsonObject{{QStringLiteral("topic"),
                                   QStringLiteral("uagv/v2/%1/%2/state").arg(manufacturer, serial)},
                                  {QStringLiteral("message"), encodeState(s)}})
            .toJson(QJsonDocument::Compact));
}

/// A WebSocket frame as RFC 6455 §5.2 lays it out; `masked` false makes the frame a client must not send.
QByteArray wsFrame(quint8 opcode, const QByteArray& payload, bool masked, quint64 announcedLength = 0) {
    const quint64 length = announcedLength ? announcedLength : quint64(payload.size());
    QByteArray out;
    out.append(char(0x80 | opcode));
    const char maskBit = masked ? char(0x80) : char(0);
    if (length < 126) {
        out.append(char(maskBit | char(length)));
    } else if (length <= 0xffff) {
        out.append(char(maskBit | 126));
        out.append(char(length >> 8)).append(char(length & 0xff));
    } else {
        out.append(char(maskBit | 127));
        for (int shift = 56; shift >= 0; shift -= 8)
            out.append(char((length >> shift) & 0xff));
    }
    QByteArray body = payload;
    if (masked) {
        const char key[4] = {0x12, 0x34, 0x56, 0x78};
        out.append(key, 4);
        for (qsizetype i = 0; i < body.size(); ++i)
            body[i] = char(body[i] ^ key[i % 4]);
    }
    return out + body;
}

/// A raw TCP client that has completed the opening handshake (or been refused it).
struct RawClient {
    QTcpSocket socket;
    QByteArray response;

    bool handshake(quint16 port, const QString& target) {
        socket.connectToHost(QHostAddress::LocalHost, port);
        if (!socket.waitForConnected(3000))
            return false;
        const QByteArray key = QByteArray("0123456789abcdef").toBase64();
        socket.write("GET " + target.toUtf8() +
                     " HTTP/1.1\r\nHost: 127.0.0.1\r\nUpgrade: websocket\r\n"
                     "Connection: Upgrade\r\nSec-WebSocket-Key: " +
                     key + "\r\nSec-WebSocket-Version: 13\r\n\r\n");
        waitFor([&] {
            response += socket.readAll();
            return response.contains("\r\n\r\n") || socket.state() != QAbstractSocket::ConnectedState;
        });
        return response.startsWith("HTTP/1.1 101");
    }
    /// The close code of the first close frame the server sent (0 when none), after the connection ended.
    int closeCodeAfterDisconnect(int timeoutMs) {
        QByteArray data;
        waitFor(
            [&] {
                data += socket.readAll();
                return socket.state() == QAbstractSocket::UnconnectedState;
            },
            timeoutMs);
        data += socket.readAll();
        if (socket.state() != QAbstractSocket::UnconnectedState)
            return -1;
        const qsizetype at = data.indexOf(char(0x88));
        if (at < 0 || data.size() < at + 4)
            return 0;
        return (quint8(data[at + 2]) << 8) | quint8(data[at + 3]);
    }
};

class LinkHardeningTest : public ::testing::Test {
protected:
    void listen(LinkServerSettings settings = {}, IngestOptions options = {}) {
        settings.port = 0;
        ASSERT_FALSE(link.listen(settings, options));
        port = link.listeningPort();
    }
    QUrl url(const QString& query = {}) const {
        return QUrl(QStringLiteral("ws://127.0.0.1:%1/%2").arg(port).arg(query));
    }

    FleetModel fleet;
    LiveLink link{fleet};
    quint16 port = 0;
};

} // namespace

TEST_F(LinkHardeningTest, AnUnmaskedClientFrameClosesTheConnectionWithAProtocolError) {
    listen();
    RawClient client;
    ASSERT_TRUE(client.handshake(port, QStringLiteral("/"))) << client.response.toStdString();
    client.socket.write(
        wsFrame(0x1, stateFrame(QStringLiteral("sim"), QStringLiteral("bare")).toUtf8(), false));
    EXPECT_EQ(client.closeCodeAfterDisconnect(3000), 1002);
    QTest::qWait(100);
    EXPECT_FALSE(fleet.robot({QStringLiteral("sim"), QStringLiteral("bare")}));
    // A masked frame on a new connection is fine.
    RawClient good;
    ASSERT_TRUE(good.handshake(port, QStringLiteral("/")));
    good.socket.write(
        wsFrame(0x1, stateFrame(QStringLiteral("sim"), QStringLiteral("masked")).toUtf8(), true));
    EXPECT_TRUE(waitFor([&] {
        return fleet.robot({QStringLiteral("sim"), QStringLiteral("masked")}).has_value();
    }));
}

namespace {

qint64 residentKiB() {
    QFile status(QStringLiteral("/proc/self/status"));
    if (!status.open(QIODevice::ReadOnly))
        return 0;
    for (const QByteArray& line : status.readAll().split('\n'))
        if (line.startsWith("VmRSS:"))
            return line.mid(6).trimmed().split(' ').front().toLongLong();
    return 0;
}

/// Writes `total` bytes in 1 MiB pieces while the connection stays up; the bytes written when it ended.
qint64 pourInto(QTcpSocket& socket, qint64 total) {
    const QByteArray piece(1 << 20, 'x');
    qint64 written = 0;
    while (written < total && socket.state() == QAbstractSocket::ConnectedState) {
        written += socket.write(piece);
        socket.waitForBytesWritten(200);
        QTest::qWait(20);
    }
    return written;
}

} // namespace

TEST_F(LinkHardeningTest, AnIdleConnectionIsClosedAtTheHandshakeDeadline) {
    LinkServerSettings settings;
    settings.address = QHostAddress::AnyIPv4;
    settings.token = QStringLiteral("s3cret");
    listen(settings);
    QTcpSocket idle; // connects and says nothing
    idle.connectToHost(QHostAddress::LocalHost, port);
    ASSERT_TRUE(idle.waitForConnected(3000));
    QElapsedTimer timer;
    timer.start();
    ASSERT_TRUE(waitFor([&] { return idle.state() == QAbstractSocket::UnconnectedState; }, 6000));
    EXPECT_GE(timer.elapsed(), 1500);
    EXPECT_LE(timer.elapsed(), 3500);
    // A WebSocket client without the token never gets a connection.
    QWebSocket noToken;
    bool opened = false;
    QObject::connect(&noToken, &QWebSocket::connected, [&] { opened = true; });
    noToken.open(url());
    QTest::qWait(500);
    EXPECT_FALSE(opened);
    EXPECT_NE(noToken.state(), QAbstractSocket::ConnectedState);
}

TEST_F(LinkHardeningTest, ConnectionsFromOneAddressAreCapped) {
    listen(); // default: 32 per address
    std::vector<std::unique_ptr<QWebSocket>> clients;
    for (int i = 0; i < 200; ++i) {
        clients.push_back(std::make_unique<QWebSocket>());
        clients.back()->open(url());
    }
    const auto connected = [&] {
        return std::count_if(clients.begin(), clients.end(),
                             [](const auto& c) { return c->state() == QAbstractSocket::ConnectedState; });
    };
    const auto settled = [&] {
        return std::all_of(clients.begin(), clients.end(), [](const auto& c) {
            return c->state() == QAbstractSocket::ConnectedState ||
                   c->state() == QAbstractSocket::UnconnectedState;
        });
    };
    ASSERT_TRUE(waitFor(settled, 15000));
    QTest::qWait(200);
    EXPECT_EQ(connected(), 32);
    const auto problems = link.statuses().front()->problems();
    ASSERT_FALSE(problems.isEmpty());
    EXPECT_TRUE(problems.front().message.contains(QStringLiteral("more than 32 connections")));
    // Closed connections free their places, once the server has seen them go (a client refused before
    // that tries again, as LinkClient does).
    clients.clear();
    QWebSocket later;
    bool admitted = false;
    for (int attempt = 0; attempt < 20 && !admitted; ++attempt) {
        later.open(url());
        admitted = waitFor([&] { return later.state() == QAbstractSocket::ConnectedState; }, 500);
    }
    EXPECT_TRUE(admitted);
}

TEST_F(LinkHardeningTest, SixtyMegabytesAreNotHeldForAnyone) {
    LinkServerSettings settings;
    settings.address = QHostAddress::AnyIPv4;
    settings.token = QStringLiteral("s3cret");
    listen(settings);
    const qint64 before = residentKiB();
    constexpr qint64 kFrame = 60ll << 20;
    // Without a handshake: cut at the upgrade request's 4 KiB.
    QTcpSocket garbage;
    garbage.connectToHost(QHostAddress::LocalHost, port);
    ASSERT_TRUE(garbage.waitForConnected(3000));
    EXPECT_LT(pourInto(garbage, kFrame), 16ll << 20);
    // Refused at the upgrade without the token: nothing after it is read.
    RawClient intruder;
    EXPECT_FALSE(intruder.handshake(port, QStringLiteral("/")));
    EXPECT_TRUE(intruder.response.startsWith("HTTP/1.1 401")) << intruder.response.toStdString();
    // With the token: a frame announcing 60 MB is refused on its header (1009).
    RawClient robot;
    ASSERT_TRUE(robot.handshake(port, QStringLiteral("/?token=s3cret")));
    robot.socket.write(wsFrame(0x1, QByteArray(), true, quint64(kFrame)));
    EXPECT_LT(pourInto(robot.socket, kFrame), 16ll << 20);
    EXPECT_EQ(robot.socket.state(), QAbstractSocket::UnconnectedState);
    EXPECT_LT(residentKiB() - before, 30 * 1024) << "KiB grown";
    EXPECT_EQ(fleet.counts().rejected, 1);
}

TEST_F(LinkHardeningTest, ABinaryFrameClosesTheConnection) {
    listen();
    QWebSocket client;
    client.open(url());
    ASSERT_TRUE(waitFor([&] { return client.state() == QAbstractSocket::ConnectedState; }));
    client.sendBinaryMessage(QByteArray("\x01\x02"));
    ASSERT_TRUE(waitFor([&] { return client.state() == QAbstractSocket::UnconnectedState; }));
    EXPECT_EQ(client.closeCode(), QWebSocketProtocol::CloseCodeDatatypeNotSupported);
    EXPECT_EQ(fleet.counts().rejected, 1);
}

TEST_F(LinkHardeningTest, MadeUpSerialNumbersDoNotGrowTheFleet) {
    // Issue 15, fault 3: one connection, 20,000 serial numbers. New robots come at most 2,000 at once,
    // then 20 a second, per connection and per manufacturer; the rest is counted as excess.
    listen();
    const qint64 before = residentKiB();
    QWebSocket flood;
    flood.open(url());
    ASSERT_TRUE(waitFor([&] { return flood.state() == QAbstractSocket::ConnectedState; }));
    QElapsedTimer timer;
    timer.start();
    constexpr int kSerials = 20000;
    for (int i = 0; i < kSerials; ++i)
        flood.sendTextMessage(stateFrame(QStringLiteral("acme"), QStringLiteral("s%1").arg(i)));
    ASSERT_TRUE(waitFor([&] { return fleet.counts().received + fleet.counts().excess == kSerials; }, 60000))
        << fleet.counts().received << " + " << fleet.counts().excess;
    const double seconds = timer.elapsed() / 1000.0;
    EXPECT_GE(fleet.robotCount(), 2000u);
    EXPECT_LE(double(fleet.robotCount()), 2000 + 20 * seconds + 1);
    EXPECT_EQ(fleet.counts().excess, qint64(kSerials - fleet.robotCount()));
    EXPECT_LT(residentKiB() - before, 60 * 1024) << "KiB grown";
    const auto problems = link.statuses().front()->problems();
    EXPECT_TRUE(std::any_of(problems.begin(), problems.end(), [](const LinkStatus::Problem& p) {
        return p.message.contains(QStringLiteral("faster than 20 a second"));
    }));
    // Robots already known are not affected.
    flood.sendTextMessage(stateFrame(QStringLiteral("acme"), QStringLiteral("s0")));
    EXPECT_TRUE(waitFor([&] {
        return fleet.robot({QStringLiteral("acme"), QStringLiteral("s0")})->messages == 2;
    }));
}

TEST_F(LinkHardeningTest, TheFleetSizeIsCappedAcrossConnectionsAndManufacturers) {
    IngestOptions options;
    options.maxRobots = 300;
    options.newRobotBurst = 100000;
    listen({}, options);
    QWebSocket a, b;
    a.open(url());
    b.open(url());
    ASSERT_TRUE(waitFor([&] {
        return a.state() == QAbstractSocket::ConnectedState && b.state() == QAbstractSocket::ConnectedState;
    }));
    for (int i = 0; i < 2000; ++i)
        (i % 2 ? a : b)
            .sendTextMessage(stateFrame(QStringLiteral("m%1").arg(i % 4), QStringLiteral("s%1").arg(i)));
    ASSERT_TRUE(waitFor([&] { return fleet.counts().received + fleet.counts().excess == 2000; }, 30000));
    EXPECT_EQ(fleet.robotCount(), 300u);
    EXPECT_EQ(fleet.counts().excess, 1700);
}
