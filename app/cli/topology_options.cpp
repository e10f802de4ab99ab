#include "topology_options.h"

#include "cli.h"

#include <cmath>

namespace waymark::cli {

void TopologyOptions::addTo(QCommandLineParser& parser) const {
    parser.addOptions({m_radius, m_allowUnknown, m_speed});
}

std::optional<std::pair<TraversalRules, RouterOptions>>
TopologyOptions::read(const QCommandLineParser& parser, const char* command) const {
    bool radiusOk = false, speedOk = false;
    const double radius = parser.value(m_radius).toDouble(&radiusOk);
    const double speed = parser.value(m_speed).toDouble(&speedOk);
    if (!radiusOk || !std::isfinite(radius) || radius < 0 || radius > 10) {
        err() << "waymark " << command << ": --robot-radius: expected metres between 0 and 10, got '"
              << parser.value(m_radius) << "'\n";
        return std::nullopt;
    }
    if (!speedOk || !std::isfinite(speed) || speed <= 0 || speed > 20) {
        err() << "waymark " << command << ": --speed: expected a speed in m/s above 0 (and at most 20), got '"
              << parser.value(m_speed) << "'\n";
        return std::nullopt;
    }
    TraversalRules rules;
    rules.robotRadiusM = radius;
    rules.unknownIsFree = parser.isSet(m_allowUnknown);
    RouterOptions routing;
    routing.speedMps = speed;
    return std::make_pair(rules, routing);
}

} // namespace waymark::cli
