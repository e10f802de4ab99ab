#pragma once

#include "model/robot_report.h"

#include <QByteArray>
#include <QString>

namespace waymark::sim {

/// Compact JSON text of the messages a robot sends, written straight into bytes with no QJsonObject in
/// between: the simulator sends thousands a second. Read back, each message equals what
/// encodeConnection / encodeState / encodeVisualization build (numbers in their shortest exact form).
QByteArray writeConnection(const ConnectionReport& report);
QByteArray writeState(const StateReport& report);
QByteArray writeVisualization(const VisualizationReport& report);

/// `text` as a JSON string, quotes included.
void appendJsonString(QByteArray& out, const QString& text);
/// A number in the shortest form that reads back exactly (0 for a value that is not finite).
void appendJsonNumber(QByteArray& out, double value);
void appendJsonInteger(QByteArray& out, qint64 value);
/// "2024-05-01T12:00:00.123Z", as vda5050Timestamp() writes it, from milliseconds since the epoch.
void appendTimestamp(QByteArray& out, qint64 epochMs);

} // namespace waymark::sim
