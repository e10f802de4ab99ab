#pragma once

#include "project.h"
#include "result.h"

#include <QString>

namespace waymark {

/// What a doorplate's code carries (DESIGN.md §4 "Doorplate payload"): a vCard 3.0 a phone shows as a
/// contact, with the X-WAYMARK- fields a robot needs.
///
///   FN, N          name                     ORG    organization;department
///   ADR;TYPE=WORK  ;room;;;;;  (the room as the extended address)
///   TEL;TYPE=WORK,VOICE  phone    EMAIL;TYPE=INTERNET  email    URL  url    NOTE  note
///   X-WAYMARK-POI  poi id    X-WAYMARK-MAP  local map id    X-WAYMARK-WIDTH-MM  printed code width
///
/// Empty fields are left out, so that the code stays as small as it can.
struct DoorplatePayload {
    QString name;
    QString organization; ///< the hospital: the project's name
    QString department;
    QString room;
    QString phone;
    QString email;
    QString url;
    QString note; ///< opening hours and the description, one per line
    QString poiId;
    QString mapId;
    double widthMm = 0.0;

    friend bool operator==(const DoorplatePayload&, const DoorplatePayload&) = default;
};

/// The payload of a POI's plate whose code is printed `codeWidthMm` wide: the whole contact, or (compact)
/// only the name and the X-WAYMARK- fields.
DoorplatePayload payloadForPoi(const Project& project, const Poi& poi, double codeWidthMm,
                               CodePayload kind = CodePayload::Full);

/// The vCard text (UTF-8 when encoded into a code).
QString doorplatePayloadText(const DoorplatePayload& payload);

/// Reads a payload back from a vCard; it must carry X-WAYMARK-POI and a positive X-WAYMARK-WIDTH-MM.
Result<DoorplatePayload> parseDoorplatePayload(const QString& text);

/// A width as the payload and the plate print it: at most two decimals, no trailing zeros ("40", "37.5").
QString formatWidthMm(double widthMm);

} // namespace waymark
