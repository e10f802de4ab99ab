#include "doorplate_template_json.h"

#include <algorithm>

namespace waymark {

namespace {

DoorplateTemplate readTemplate(JsonFields& f) {
    DoorplateTemplate t = defaultDoorplateTemplate();
    t.id = f.string("id");
    t.name = f.string("name");
    auto number = [&](const char* key, double& value) { value = f.optionalNumber(key).value_or(value); };
    number("width_mm", t.widthMm);
    number("height_mm", t.heightMm);
    const QJsonArray margins = f.optionalArray("margins_mm");
    if (!margins.isEmpty()) {
        if (margins.size() != 4 ||
            !std::all_of(margins.begin(), margins.end(), [](const QJsonValue& v) { return v.isDouble(); }))
            f.fail(QStringLiteral("margins_mm: expected [left, top, right, bottom] in millimetres"));
        else {
            t.marginLeftMm = margins.at(0).toDouble();
            t.marginTopMm = margins.at(1).toDouble();
            t.marginRightMm = margins.at(2).toDouble();
            t.marginBottomMm = margins.at(3).toDouble();
        }
    }
    number("header_height_mm", t.headerHeightMm);
    const QString symbology = f.optionalString("symbology", toString(t.symbology));
    if (const auto s = symbologyFromString(symbology))
        t.symbology = *s;
    else if (!f.failed())
        f.fail(QStringLiteral("symbology: unknown “%1” (expected datamatrix, qr or aruco)").arg(symbology));
    number("code_width_mm", t.codeWidthMm);
    number("code_x_mm", t.codeXMm);
    number("code_y_mm", t.codeYMm);
    t.quietZoneModules = f.optionalInteger("quiet_zone_modules").value_or(t.quietZoneModules);
    const QString payload = f.optionalString("code_payload", toString(t.codePayload));
    if (const auto p = codePayloadFromString(payload))
        t.codePayload = *p;
    else if (!f.failed())
        f.fail(QStringLiteral("code_payload: unknown “%1” (expected full or compact)").arg(payload));
    const QString size = f.optionalString("datamatrix_size", t.dataMatrixSize.toString());
    if (const auto s = DataMatrixSize::fromString(size))
        t.dataMatrixSize = *s;
    else if (!f.failed())
        f.fail(
            QStringLiteral("datamatrix_size: “%1” is not square, rectangle or an ECC 200 size such as 24x24")
                .arg(size));
    const QString level = f.optionalString("qr_error_correction", toString(t.qrErrorCorrection));
    if (const auto l = qrErrorCorrectionFromString(level))
        t.qrErrorCorrection = *l;
    else if (!f.failed())
        f.fail(QStringLiteral("qr_error_correction: “%1” is not L, M, Q or H").arg(level));
    t.arucoDictionary = f.optionalString("aruco_dictionary", t.arucoDictionary);
    if (!f.failed() && !findArucoDictionary(t.arucoDictionary))
        f.fail(QStringLiteral("aruco_dictionary: unknown “%1”").arg(t.arucoDictionary));
    if (f.failed())
        return t;
    const QJsonArray fields = f.optionalArray("fields");
    if (f.has("fields"))
        t.fields.clear(); // an empty list shows no text at all
    for (int i = 0; i < fields.size(); ++i) {
        const auto field = plateFieldFromString(fields.at(i).toString());
        if (!fields.at(i).isString() || !field) {
            QStringList names;
            for (PlateField p : allPlateFields())
                names << toString(p);
            f.fail(QStringLiteral("fields[%1]: expected one of %2")
                       .arg(i)
                       .arg(names.join(QStringLiteral(", "))));
            return t;
        }
        if (!t.shows(*field))
            t.fields.push_back(*field);
    }
    t.fontFamily = f.optionalString("font_family", t.fontFamily);
    number("title_pt", t.titlePt);
    number("room_pt", t.roomPt);
    number("body_pt", t.bodyPt);
    t.logoPath = f.optionalString("logo_path");
    number("logo_height_mm", t.logoHeightMm);
    t.accentColor = f.optionalString("accent_color", t.accentColor);
    return t;
}

} // namespace

void readDoorplateTemplates(JsonFields& root, std::vector<DoorplateTemplate>& out) {
    root.forEachObject(
        root.optionalArray("doorplate_templates"), "doorplate_templates", [&](JsonFields& item) {
            DoorplateTemplate t = readTemplate(item);
            if (!item.failed() &&
                std::any_of(out.begin(), out.end(), [&](const DoorplateTemplate& o) { return o.id == t.id; }))
                item.fail(QStringLiteral("id: “%1” is used by another template").arg(t.id));
            out.push_back(std::move(t));
        });
}

QJsonObject doorplateTemplateToJson(const DoorplateTemplate& t) {
    QJsonArray fields;
    for (PlateField f : t.fields)
        fields.append(toString(f));
    QJsonObject o{
        {QStringLiteral("id"), t.id},
        {QStringLiteral("name"), t.name},
        {QStringLiteral("width_mm"), t.widthMm},
        {QStringLiteral("height_mm"), t.heightMm},
        {QStringLiteral("margins_mm"),
         QJsonArray{t.marginLeftMm, t.marginTopMm, t.marginRightMm, t.marginBottomMm}},
        {QStringLiteral("header_height_mm"), t.headerHeightMm},
        {QStringLiteral("symbology"), toString(t.symbology)},
        {QStringLiteral("code_width_mm"), t.codeWidthMm},
        {QStringLiteral("code_x_mm"), t.codeXMm},
        {QStringLiteral("code_y_mm"), t.codeYMm},
        {QStringLiteral("quiet_zone_modules"), t.quietZoneModules},
        {QStringLiteral("code_payload"), toString(t.codePayload)},
        {QStringLiteral("datamatrix_size"), t.dataMatrixSize.toString()},
        {QStringLiteral("qr_error_correction"), toString(t.qrErrorCorrection)},
        {QStringLiteral("aruco_dictionary"), t.arucoDictionary},
        {QStringLiteral("fields"), fields},
        {QStringLiteral("font_family"), t.fontFamily},
        {QStringLiteral("title_pt"), t.titlePt},
        {QStringLiteral("room_pt"), t.roomPt},
        {QStringLiteral("body_pt"), t.bodyPt},
        {QStringLiteral("logo_height_mm"), t.logoHeightMm},
        {QStringLiteral("accent_color"), t.accentColor},
    };
    if (!t.logoPath.isEmpty())
        o.insert(QStringLiteral("logo_path"), t.logoPath);
    return o;
}

QJsonArray doorplateTemplatesToJson(const std::vector<DoorplateTemplate>& templates) {
    QJsonArray a;
    for (const DoorplateTemplate& t : templates)
        a.append(doorplateTemplateToJson(t));
    return a;
}

} // namespace waymark
