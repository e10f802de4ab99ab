#include "vda5050_writer.h"

#include "io/live/vda5050_codec.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>

namespace waymark::sim {

namespace {

void appendKey(QByteArray& out, const char* key) {
    out += '"';
    out += key;
    out += "\":";
}

void appendBool(QByteArray& out, bool value) {
    out += value ? "true" : "false";
}

qint64 epochMsOf(const QDateTime& time) {
    return time.isValid() ? time.toMSecsSinceEpoch() : QDateTime::currentMSecsSinceEpoch();
}

void appendHeader(QByteArray& out, const MessageHeader& h) {
    out += "{\"headerId\":";
    appendJsonInteger(out, h.headerId);
    out += ",\"timestamp\":\"";
    appendTimestamp(out, epochMsOf(h.timestamp));
    out += "\",\"version\":";
    appendJsonString(out, h.version);
    out += ",\"manufacturer\":";
    appendJsonString(out, h.robot.manufacturer);
    out += ",\"serialNumber\":";
    appendJsonString(out, h.robot.serialNumber);
}

void appendPosition(QByteArray& out, const AgvPosition& p) {
    out += ",\"agvPosition\":{\"x\":";
    appendJsonNumber(out, p.x);
    out += ",\"y\":";
    appendJsonNumber(out, p.y);
    out += ",\"theta\":";
    appendJsonNumber(out, p.theta);
    out += ",\"mapId\":";
    appendJsonString(out, p.mapId);
    out += ",\"positionInitialized\":";
    appendBool(out, p.positionInitialized);
    out += '}';
}

void appendVelocity(QByteArray& out, const Velocity& v) {
    out += ",\"velocity\":{\"vx\":";
    appendJsonNumber(out, v.vx);
    out += ",\"vy\":";
    appendJsonNumber(out, v.vy);
    out += ",\"omega\":";
    appendJsonNumber(out, v.omega);
    out += '}';
}

// Days since 1970-01-01 to a civil date (H. Hinnant's algorithm; proleptic Gregorian).
void civilFromDays(qint64 z, int& year, int& month, int& day) {
    z += 719468;
    const qint64 era = (z >= 0 ? z : z - 146096) / 146097;
    const qint64 doe = z - era * 146097;
    const qint64 yoe = (doe - doe / 1460 + doe / 36524 - doe / 146096) / 365;
    const qint64 doy = doe - (365 * yoe + yoe / 4 - yoe / 100);
    const qint64 mp = (5 * doy + 2) / 153;
    day = int(doy - (153 * mp + 2) / 5 + 1);
    month = int(mp < 10 ? mp + 3 : mp - 9);
    year = int(yoe + era * 400 + (month <= 2 ? 1 : 0));
}

} // namespace

void appendJsonString(QByteArray& out, const QString& text) {
    const QByteArray utf8 = text.toUtf8();
    out += '"';
    for (const char c : utf8) {
        const auto u = static_cast<unsigned char>(c);
        if (c == '"' || c == '\\') {
            out += '\\';
            out += c;
        } else if (u < 0x20) {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\u%04x", unsigned(u));
            out += escaped;
        } else {
            out += c;
        }
    }
    out += '"';
}

void appendJsonNumber(QByteArray& out, double value) {
    if (!std::isfinite(value))
        value = 0.0;
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, result.ptr - buffer);
}

void appendJsonInteger(QByteArray& out, qint64 value) {
    char buffer[24];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out.append(buffer, result.ptr - buffer);
}

void appendTimestamp(QByteArray& out, qint64 epochMs) {
    // The date and time of day change once a second; each thread keeps its last second written.
    thread_local qint64 cachedSecond = std::numeric_limits<qint64>::min();
    thread_local char cached[19];
    const auto digits = [](char* at, int value, int count) {
        for (int i = count - 1; i >= 0; --i, value /= 10)
            at[i] = char('0' + value % 10);
    };
    const qint64 second = epochMs >= 0 ? epochMs / 1000 : (epochMs - 999) / 1000;
    if (second != cachedSecond) {
        const qint64 days = second >= 0 ? second / 86400 : (second - 86399) / 86400;
        const int inDay = int(second - days * 86400);
        int year = 0, month = 0, day = 0;
        civilFromDays(days, year, month, day);
        digits(cached, year, 4);
        digits(cached + 5, month, 2);
        digits(cached + 8, day, 2);
        digits(cached + 11, inDay / 3600, 2);
        digits(cached + 14, inDay / 60 % 60, 2);
        digits(cached + 17, inDay % 60, 2);
        cached[4] = cached[7] = '-';
        cached[10] = 'T';
        cached[13] = cached[16] = ':';
        cachedSecond = second;
    }
    char millis[5] = {'.', '0', '0', '0', 'Z'};
    digits(millis + 1, int(epochMs - second * 1000), 3);
    out.append(cached, 19);
    out.append(millis, 5);
}

QByteArray writeConnection(const ConnectionReport& report) {
    QByteArray out;
    out.reserve(200);
    appendHeader(out, report.header);
    out += ",\"connectionState\":";
    appendJsonString(out, toString(report.state));
    out += '}';
    return out;
}

QByteArray writeVisualization(const VisualizationReport& v) {
    QByteArray out;
    out.reserve(320);
    appendHeader(out, v.header);
    if (v.position)
        appendPosition(out, *v.position);
    if (v.velocity)
        appendVelocity(out, *v.velocity);
    out += '}';
    return out;
}

QByteArray writeState(const StateReport& s) {
    QByteArray out;
    out.reserve(900);
    appendHeader(out, s.header);
    out += ",\"orderId\":";
    appendJsonString(out, s.orderId);
    out += ",\"orderUpdateId\":";
    appendJsonInteger(out, s.orderUpdateId);
    out += ",\"lastNodeId\":";
    appendJsonString(out, s.lastNodeId);
    out += ",\"lastNodeSequenceId\":";
    appendJsonInteger(out, s.lastNodeSequenceId);
    out += ",\"nodeStates\":[";
    for (int i = 0; i < s.nodeStates.size(); ++i) {
        const NodeStateReport& n = s.nodeStates[i];
        out += i ? ",{\"nodeId\":" : "{\"nodeId\":";
        appendJsonString(out, n.nodeId);
        out += ",\"sequenceId\":";
        appendJsonInteger(out, n.sequenceId);
        out += ",\"released\":";
        appendBool(out, n.released);
        out += '}';
    }
    out += "],\"edgeStates\":[],\"actionStates\":[],\"driving\":";
    appendBool(out, s.driving);
    out += ",\"paused\":";
    appendBool(out, s.paused);
    out += ",\"operatingMode\":";
    appendJsonString(out, s.operatingMode);
    if (s.position)
        appendPosition(out, *s.position);
    if (s.velocity)
        appendVelocity(out, *s.velocity);
    out += ",\"batteryState\":{\"batteryCharge\":";
    appendJsonNumber(out, s.batteryCharge);
    out += ",\"charging\":";
    appendBool(out, s.charging);
    out += "},\"errors\":[";
    for (int i = 0; i < s.errors.size(); ++i) {
        const RobotError& e = s.errors[i];
        out += i ? ",{" : "{";
        appendKey(out, "errorType");
        appendJsonString(out, e.type);
        out += ",\"errorLevel\":";
        out += e.level == ErrorLevel::Fatal ? "\"FATAL\"" : "\"WARNING\"";
        if (!e.description.isEmpty()) {
            out += ",\"errorDescription\":";
            appendJsonString(out, e.description);
        }
        out += '}';
    }
    out += "],\"information\":[";
    if (s.pressureHpa) {
        out += "{\"infoType\":\"BAROMETRIC_PRESSURE\",\"infoLevel\":\"INFO\",\"infoDescription\":";
        appendJsonString(out, QString::number(*s.pressureHpa, 'f', 2));
        out += '}';
    }
    out += "],\"safetyState\":{\"eStop\":";
    appendJsonString(out, s.eStop);
    out += ",\"fieldViolation\":";
    appendBool(out, s.fieldViolation);
    out += "}}";
    return out;
}

} // namespace waymark::sim
