#pragma once

#include "geometry.h"

#include <QString>
#include <QStringList>

#include <optional>

namespace waymark {

enum class PoiCategory {
    Ward,
    Office,
    Storage,
    Lab,
    ElevatorLobby,
    Charger,
    Entrance,
    Reception,
    WaitingArea,
    Other
};

QString toString(PoiCategory category);
std::optional<PoiCategory> poiCategoryFromString(const QString& text);
/// The categories in display order with their identifiers ("ward", "office", ...).
QStringList poiCategoryNames();

/// A named destination on one local map, with the details a doorplate shows.
struct Poi {
    QString id;
    QString name; ///< unique in the project
    QString mapId;
    Pose2D pose; ///< in the map's frame; theta is the heading a robot takes on arrival
    PoiCategory category = PoiCategory::Other;
    QString department;
    QString room;
    QString phone;
    QString email;
    QString url;
    QString hours;
    QString description;

    friend bool operator==(const Poi&, const Poi&) = default;
};

} // namespace waymark
