#include "doorplate_payload.h"

#include "vcard.h"

#include <cmath>

namespace waymark {

namespace {
const QString kPoi = QStringLiteral("X-WAYMARK-POI");
const QString kMap = QStringLiteral("X-WAYMARK-MAP");
const QString kWidth = QStringLiteral("X-WAYMARK-WIDTH-MM");
} // namespace

QString formatWidthMm(double widthMm) {
    QString text = QString::number(widthMm, 'f', 2);
    while (text.endsWith(QLatin1Char('0')))
        text.chop(1);
    if (text.endsWith(QLatin1Char('.')))
        text.chop(1);
    return text;
}

DoorplatePayload payloadForPoi(const Project& project, const Poi& poi, double codeWidthMm, CodePayload kind) {
    DoorplatePayload p;
    p.name = poi.name;
    p.poiId = poi.id;
    p.mapId = poi.mapId;
    p.widthMm = codeWidthMm;
    if (kind == CodePayload::Compact)
        return p;
    p.organization = project.name;
    p.department = poi.department;
    p.room = poi.room;
    p.phone = poi.phone;
    p.email = poi.email;
    p.url = poi.url;
    QStringList note;
    if (!poi.hours.isEmpty())
        note << QStringLiteral("Hours: %1").arg(poi.hours);
    if (!poi.description.isEmpty())
        note << poi.description;
    p.note = note.join(QLatin1Char('\n'));
    p.poiId = poi.id;
    p.mapId = poi.mapId;
    p.widthMm = codeWidthMm;
    return p;
}

QString doorplatePayloadText(const DoorplatePayload& p) {
    VCard card;
    // N is mandatory in vCard 3.0; the place's name as the family name makes phones file it by name.
    card.add(QStringLiteral("N"), {p.name, {}, {}, {}, {}});
    card.add(QStringLiteral("FN"), {p.name});
    if (!p.organization.isEmpty() || !p.department.isEmpty())
        card.add(QStringLiteral("ORG"), p.department.isEmpty() ? QStringList{p.organization}
                                                               : QStringList{p.organization, p.department});
    if (!p.room.isEmpty())
        card.add(QStringLiteral("ADR"), {{}, p.room, {}, {}, {}, {}, {}},
                 {{QStringLiteral("TYPE"), {QStringLiteral("WORK")}}});
    if (!p.phone.isEmpty())
        card.add(QStringLiteral("TEL"), {p.phone},
                 {{QStringLiteral("TYPE"), {QStringLiteral("WORK"), QStringLiteral("VOICE")}}});
    if (!p.email.isEmpty())
        card.add(QStringLiteral("EMAIL"), {p.email},
                 {{QStringLiteral("TYPE"), {QStringLiteral("INTERNET")}}});
    if (!p.url.isEmpty())
        card.add(QStringLiteral("URL"), {p.url});
    if (!p.note.isEmpty())
        card.add(QStringLiteral("NOTE"), {p.note});
    card.add(kPoi, {p.poiId});
    if (!p.mapId.isEmpty())
        card.add(kMap, {p.mapId});
    card.add(kWidth, {formatWidthMm(p.widthMm)});
    return toVCardText(card);
}

Result<DoorplatePayload> parseDoorplatePayload(const QString& text) {
    auto parsed = parseVCard(text);
    if (!parsed)
        return parsed.error();
    const VCard& card = parsed.value();
    auto text0 = [&](const char* name) {
        const VCardProperty* p = card.find(QLatin1String(name));
        return p ? p->value() : QString();
    };
    DoorplatePayload p;
    p.name = text0("FN");
    if (const VCardProperty* org = card.find(QStringLiteral("ORG"))) {
        p.organization = org->values.value(0);
        p.department = org->values.value(1);
    }
    if (const VCardProperty* adr = card.find(QStringLiteral("ADR")))
        p.room = adr->values.value(1);
    p.phone = text0("TEL");
    p.email = text0("EMAIL");
    p.url = text0("URL");
    p.note = text0("NOTE");
    p.poiId = text0("X-WAYMARK-POI");
    p.mapId = text0("X-WAYMARK-MAP");
    if (p.poiId.isEmpty())
        return Error{{}, kPoi, QStringLiteral("missing: not a Waymark doorplate"), {}};
    const VCardProperty* width = card.find(kWidth);
    bool ok = false;
    p.widthMm = width ? width->value().toDouble(&ok) : 0.0;
    if (!ok || !std::isfinite(p.widthMm) || p.widthMm <= 0)
        return Error{{}, kWidth, QStringLiteral("expected the printed code width in millimetres"), {}};
    return p;
}

} // namespace waymark
