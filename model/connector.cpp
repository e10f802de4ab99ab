#include "connector.h"

namespace waymark {

QString toString(ConnectorKind kind) {
    switch (kind) {
    case ConnectorKind::Elevator:
        return QStringLiteral("elevator");
    case ConnectorKind::Stairs:
        return QStringLiteral("stairs");
    case ConnectorKind::Ramp:
        return QStringLiteral("ramp");
    }
    return QStringLiteral("elevator");
}

std::optional<ConnectorKind> connectorKindFromString(const QString& text) {
    for (ConnectorKind k : {ConnectorKind::Elevator, ConnectorKind::Stairs, ConnectorKind::Ramp})
        if (toString(k) == text)
            return k;
    return std::nullopt;
}

} // namespace waymark
