#pragma once

#include "model/router.h"
#include "model/traversability_mask.h"

#include <QCommandLineOption>
#include <QCommandLineParser>

#include <optional>

namespace waymark::cli {

/// The options `route` and `topology` share: --robot-radius, --allow-unknown, --speed.
class TopologyOptions {
public:
    void addTo(QCommandLineParser& parser) const;
    /// The rules and speed, or nullopt after printing what is wrong with them.
    std::optional<std::pair<TraversalRules, RouterOptions>> read(const QCommandLineParser& parser,
                                                                 const char* command) const;

private:
    QCommandLineOption m_radius{
        QStringLiteral("robot-radius"),
        QStringLiteral("Robot radius in metres: obstacles are inflated by it (default 0.3)."),
        QStringLiteral("m"), QStringLiteral("0.3")};
    QCommandLineOption m_allowUnknown{QStringLiteral("allow-unknown"),
                                      QStringLiteral("Let paths cross unknown cells (blocked by default).")};
    QCommandLineOption m_speed{QStringLiteral("speed"),
                               QStringLiteral("Robot speed in m/s for expected times (default 1)."),
                               QStringLiteral("m/s"), QStringLiteral("1")};
};

} // namespace waymark::cli
