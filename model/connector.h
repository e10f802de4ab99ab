#pragma once

#include <QString>
#include <QStringList>

#include <optional>

namespace waymark {

enum class ConnectorKind { Elevator, Stairs, Ramp };

QString toString(ConnectorKind kind);
std::optional<ConnectorKind> connectorKindFromString(const QString& text);

/// A link between switching nodes on different floors: an elevator, stairs or a ramp. Any two of its
/// nodes are joined, at `travelTimeS` seconds.
struct Connector {
    QString id;
    QString name;
    ConnectorKind kind = ConnectorKind::Elevator;
    QStringList nodeIds; ///< switching node ids, one per floor served
    double travelTimeS = 60.0;
    // The braces keep brace-initialised Connectors that stop before this member free of warnings.
    QString scheduleId{}; ///< edge-cost schedule of the travel time; empty = none

    friend bool operator==(const Connector&, const Connector&) = default;
};

} // namespace waymark
