#include "link_connection.h"

#include <QCryptographicHash>
#include <QStringDecoder>
#include <QTcpSocket>
#include <QTimer>

namespace waymark {

namespace {

constexpr quint8 kContinuation = 0x0, kText = 0x1, kBinary = 0x2, kClose = 0x8, kPing = 0x9, kPong = 0xA;
constexpr quint16 kNormal = 1000, kProtocolError = 1002, kUnsupportedData = 1003, kInvalidPayload = 1007,
                  kTooBig = 1009;
// The GUID of RFC 6455 §1.3 that turns the client's key into the accept value.
constexpr char kAcceptGuid[] = "258EAFA5-E914-47DA-95CA-C5AB0DC85B11";
// What Qt may buffer from the kernel beyond what was parsed: a frame is refused on its header.
constexpr qint64 kSocketReadBuffer = qint64(256) << 10;
// A client that does not answer our close frame is cut after this.
constexpr int kCloseGraceMs = 1000;

/// The value of a header (name in lower case) in a request head, trimmed; empty when absent.
QByteArray headerValue(const QList<QByteArray>& lines, const QByteArray& name) {
    for (qsizetype i = 1; i < lines.size(); ++i) {
        const qsizetype colon = lines[i].indexOf(':');
        if (colon > 0 && lines[i].left(colon).trimmed().toLower() == name)
            return lines[i].mid(colon + 1).trimmed();
    }
    return {};
}

bool hasToken(const QByteArray& headerList, const QByteArray& token) {
    for (const QByteArray& item : headerList.split(','))
        if (item.trimmed().toLower() == token)
            return true;
    return false;
}

} // namespace

LinkConnection::LinkConnection(QTcpSocket* socket, LinkConnectionLimits limits, Authorizer authorize,
                               QObject* parent)
    : QObject(parent)
    , m_socket(socket)
    , m_limits(limits)
    , m_authorize(std::move(authorize))
    , m_peer(socket->peerAddress())
    , m_deadline(new QTimer(this)) {
    m_socket->setParent(this);
    m_socket->setReadBufferSize(kSocketReadBuffer);
    m_deadline->setSingleShot(true);
    connect(m_deadline, &QTimer::timeout, this, [this] {
        if (m_state == State::Handshake) {
            Q_EMIT refused(
                0,
                QStringLiteral("no complete upgrade request within %1 ms").arg(m_limits.handshakeTimeoutMs));
            abort();
        } else if (m_state == State::Closing) {
            abort();
        }
    });
    m_deadline->start(m_limits.handshakeTimeoutMs);
    connect(m_socket, &QTcpSocket::readyRead, this, &LinkConnection::onReadyRead);
    connect(m_socket, &QTcpSocket::disconnected, this, &LinkConnection::onDisconnected);
    if (m_socket->bytesAvailable() > 0)
        QMetaObject::invokeMethod(this, &LinkConnection::onReadyRead, Qt::QueuedConnection);
}

LinkConnection::~LinkConnection() = default;

void LinkConnection::onReadyRead() {
    if (m_state == State::Done)
        return;
    if (m_state == State::Closing) {
        m_socket->readAll(); // what a client sends after our close frame is not looked at
        return;
    }
    m_in += m_socket->readAll();
    if (m_state == State::Handshake)
        readHandshake();
    if (m_state == State::Open)
        readFrames();
}

void LinkConnection::readHandshake() {
    const qsizetype end = m_in.indexOf("\r\n\r\n");
    if (end < 0) {
        if (m_in.size() > m_limits.maxHandshakeBytes)
            answerAndDrop(
                "431 Request Header Fields Too Large",
                QStringLiteral("an upgrade request of more than %1 bytes").arg(m_limits.maxHandshakeBytes));
        return;
    }
    if (end > m_limits.maxHandshakeBytes) {
        answerAndDrop(
            "431 Request Header Fields Too Large",
            QStringLiteral("an upgrade request of more than %1 bytes").arg(m_limits.maxHandshakeBytes));
        return;
    }
    const QList<QByteArray> lines = m_in.left(end).split('\n');
    const QList<QByteArray> request = lines.front().trimmed().split(' ');
    const QByteArray key = headerValue(lines, "sec-websocket-key");
    if (request.size() != 3 || request[0] != "GET" || !request[2].startsWith("HTTP/1.1") ||
        !hasToken(headerValue(lines, "upgrade"), "websocket") ||
        !hasToken(headerValue(lines, "connection"), "upgrade") || QByteArray::fromBase64(key).size() != 16) {
        answerAndDrop("400 Bad Request", QStringLiteral("not a WebSocket upgrade request"));
        return;
    }
    if (headerValue(lines, "sec-websocket-version") != "13") {
        answerAndDrop("426 Upgrade Required\r\nSec-WebSocket-Version: 13",
                      QStringLiteral("an unsupported WebSocket version"));
        return;
    }
    if (!m_authorize(request[1], headerValue(lines, "authorization"))) {
        answerAndDrop("401 Unauthorized", QStringLiteral("no valid link token"));
        return;
    }
    const QByteArray accept =
        QCryptographicHash::hash(key + kAcceptGuid, QCryptographicHash::Sha1).toBase64();
    m_socket->write("HTTP/1.1 101 Switching Protocols\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                    "Sec-WebSocket-Accept: " +
                    accept + "\r\n\r\n");
    m_in.remove(0, end + 4);
    m_deadline->stop();
    m_state = State::Open;
    Q_EMIT opened();
}

void LinkConnection::readFrames() {
    while (m_state == State::Open) {
        const auto* p = reinterpret_cast<const quint8*>(m_in.constData());
        const qint64 have = m_in.size();
        if (have < 2)
            return;
        const bool fin = p[0] & 0x80;
        const quint8 opcode = p[0] & 0x0F;
        if (p[0] & 0x70)
            return fail(kProtocolError, QStringLiteral("a frame with reserved bits set"));
        if (!(p[1] & 0x80))
            return fail(kProtocolError, QStringLiteral("an unmasked frame (RFC 6455 §5.1)"));
        qint64 header = 2;
        quint64 length = p[1] & 0x7F;
        if (length == 126) {
            if (have < 4)
                return;
            length = quint64(p[2]) << 8 | p[3];
            header = 4;
        } else if (length == 127) {
            if (have < 10)
                return;
            length = 0;
            for (int i = 0; i < 8; ++i)
                length = length << 8 | p[2 + i];
            header = 10;
        }
        const bool control = opcode >= kClose;
        if (control && (!fin || length > 125))
            return fail(kProtocolError, QStringLiteral("a fragmented or long control frame"));
        if (opcode == kBinary)
            return fail(kUnsupportedData, QStringLiteral("a binary frame; frames are JSON text"));
        if (opcode != kContinuation && opcode != kText && !control)
            return fail(kProtocolError, QStringLiteral("a frame with the reserved opcode %1").arg(opcode));
        if ((opcode == kContinuation) != m_inMessage && !control)
            return fail(kProtocolError, QStringLiteral("fragments out of order"));
        // Refused on its header: the payload of an oversized frame is never held.
        if (length > quint64(m_limits.maxMessageBytes - m_message.size()))
            return fail(kTooBig,
                        QStringLiteral("a message of more than %1 bytes").arg(m_limits.maxMessageBytes));
        if (have < header + 4 + qint64(length))
            return;
        const quint8* mask = p + header;
        QByteArray payload = m_in.mid(header + 4, qsizetype(length));
        for (qsizetype i = 0; i < payload.size(); ++i)
            payload[i] = char(quint8(payload[i]) ^ mask[i % 4]);
        m_in.remove(0, qsizetype(header + 4 + qint64(length)));

        if (opcode == kPing) {
            sendFrame(kPong, payload);
        } else if (opcode == kClose) {
            const quint16 code =
                payload.size() >= 2 ? quint16(quint8(payload[0]) << 8 | quint8(payload[1])) : kNormal;
            close(code, QString());
        } else if (opcode == kText || opcode == kContinuation) {
            m_message += payload;
            m_inMessage = !fin;
            if (fin) {
                QStringDecoder utf8(QStringDecoder::Utf8, QStringDecoder::Flag::Stateless);
                (void)utf8.decode(m_message);
                if (utf8.hasError())
                    return fail(kInvalidPayload, QStringLiteral("a text message that is not UTF-8"));
                const QByteArray message = std::exchange(m_message, {});
                Q_EMIT textReceived(message);
            }
        }
    }
}

void LinkConnection::answerAndDrop(const QByteArray& status, const QString& why) {
    m_state = State::Closing;
    m_deadline->start(kCloseGraceMs);
    Q_EMIT refused(0, why);
    m_socket->write("HTTP/1.1 " + status + "\r\nContent-Length: 0\r\nConnection: close\r\n\r\n");
    m_socket->disconnectFromHost();
}

void LinkConnection::fail(quint16 code, const QString& why) {
    Q_EMIT refused(code, why);
    close(code, why);
}

void LinkConnection::sendText(const QByteArray& utf8) {
    if (m_state == State::Open)
        sendFrame(kText, utf8);
}

void LinkConnection::sendFrame(quint8 opcode, const QByteArray& payload) {
    QByteArray frame;
    frame.reserve(payload.size() + 10);
    frame.append(char(0x80 | opcode));
    const quint64 n = quint64(payload.size());
    if (n < 126) {
        frame.append(char(n));
    } else if (n <= 0xFFFF) {
        frame.append(char(126)).append(char(n >> 8)).append(char(n & 0xFF));
    } else {
        frame.append(char(127));
        for (int shift = 56; shift >= 0; shift -= 8)
            frame.append(char((n >> shift) & 0xFF));
    }
    m_socket->write(frame + payload);
}

void LinkConnection::close(quint16 code, const QString& reason) {
    if (m_state != State::Open)
        return;
    QByteArray payload;
    payload.append(char(code >> 8)).append(char(code & 0xFF));
    payload += reason.toUtf8().left(123);
    sendFrame(kClose, payload);
    m_state = State::Closing;
    m_in.clear();
    m_message.clear();
    m_deadline->start(kCloseGraceMs);
    m_socket->disconnectFromHost();
}

void LinkConnection::abort() {
    m_socket->abort();
    onDisconnected();
}

void LinkConnection::onDisconnected() {
    if (m_state == State::Done)
        return;
    m_state = State::Done;
    m_deadline->stop();
    Q_EMIT finished();
}

} // namespace waymark
