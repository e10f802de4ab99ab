#pragma once

#include "geometry.h"

#include <QMetaType>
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

/// Where a POI's doorplate code hangs on its map, as measured from an exploration run: the code's
/// centre (z above the floor) and the direction its face looks into the room. A robot that reads the
/// plate later knows from it where it is.
struct PlatePose {
    double x = 0.0;
    double y = 0.0;
    double z = 0.0;
    double theta = 0.0;

    friend bool operator==(const PlatePose&, const PlatePose&) = default;
};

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
    std::optional<PlatePose> plate{}; ///< set by annotation from an exploration run

    friend bool operator==(const Poi&, const Poi&) = default;
};

} // namespace waymark

Q_DECLARE_METATYPE(waymark::PlatePose)
