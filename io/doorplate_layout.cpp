#include "doorplate.h"

#include "aruco_marker.h"

#include "model/doorplate_payload.h"

#include <QDir>
#include <QFileInfo>
#include <QFont>
#include <QFontDatabase>
#include <QFontMetricsF>
#include <QImage>
#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>
#include <cmath>

namespace waymark {

namespace {

constexpr double kGapMm = 3.0; // between the code's quiet zone and the text
const QString kInk = QStringLiteral("#1a1a1a");
const QString kGrey = QStringLiteral("#4a4a4a");
const QString kWhite = QStringLiteral("#ffffff");

QString mm(double v) {
    return QString::number(v, 'f', 1) + QStringLiteral(" mm");
}

/// Text metrics in millimetres for plateFont, the same on every device.
class TextMeasure {
public:
    explicit TextMeasure(QString family)
        : m_family(std::move(family)) {}

    const QString& family() const { return m_family; }
    QFontMetricsF metrics(double pt, bool bold) const { return QFontMetricsF(plateFont(m_family, pt, bold)); }
    static double toMm(double units) { return units / kTextUnitsPerMm; }
    static double toUnits(double mm) { return mm * kTextUnitsPerMm; }

    double width(const QString& text, double pt, bool bold) const {
        return toMm(metrics(pt, bold).horizontalAdvance(text));
    }
    double ascent(double pt, bool bold) const { return toMm(metrics(pt, bold).ascent()); }
    double capHeight(double pt, bool bold) const { return toMm(metrics(pt, bold).capHeight()); }
    double lineHeight(double pt, bool bold) const { return toMm(metrics(pt, bold).lineSpacing()); }
    QString elided(const QString& text, double pt, bool bold, double widthMm) const {
        return metrics(pt, bold).elidedText(text, Qt::ElideRight, toUnits(widthMm));
    }

    /// Greedy word wrap into at most `maxLines` lines; false when the text needed more, or a word alone
    /// is wider than the column (then the last line is elided).
    bool wrap(const QString& text, double pt, bool bold, double widthMm, int maxLines,
              QStringList& lines) const {
        lines.clear();
        const QStringList words = text.simplified().split(QLatin1Char(' '), Qt::SkipEmptyParts);
        QString line;
        bool fits = true;
        for (const QString& word : words) {
            const QString candidate = line.isEmpty() ? word : line + QLatin1Char(' ') + word;
            if (width(candidate, pt, bold) <= widthMm || line.isEmpty()) {
                line = candidate;
                continue;
            }
            lines << line;
            line = word;
        }
        if (!line.isEmpty())
            lines << line;
        for (const QString& l : lines)
            fits = fits && width(l, pt, bold) <= widthMm;
        if (lines.size() > maxLines) {
            fits = false;
            const QString rest = QStringList(lines.mid(maxLines - 1)).join(QLatin1Char(' '));
            lines = lines.mid(0, maxLines - 1);
            lines << rest;
        }
        if (!fits && !lines.isEmpty())
            lines.back() = elided(lines.back(), pt, bold, widthMm);
        return fits;
    }

private:
    QString m_family;
};

/// What a batch shares: the font actually used and the logo.
struct BatchResources {
    QString family;
    std::shared_ptr<const PlateLogo> logo;
    QStringList warnings;
};

BatchResources loadResources(const DoorplateTemplate& t, const QString& projectPath) {
    BatchResources r;
    r.family = t.fontFamily;
    if (!QFontDatabase::families().contains(t.fontFamily, Qt::CaseInsensitive)) {
        const QString fallback = QFontDatabase::families().contains(QStringLiteral("DejaVu Sans"))
                                     ? QStringLiteral("DejaVu Sans")
                                     : QFontDatabase::systemFont(QFontDatabase::GeneralFont).family();
        r.warnings << QStringLiteral("font “%1” is not installed; using “%2”").arg(t.fontFamily, fallback);
        r.family = fallback;
    }
    if (!t.logoPath.isEmpty()) {
        const QString path =
            QDir::isAbsolutePath(t.logoPath) || projectPath.isEmpty()
                ? t.logoPath
                : QFileInfo(QFileInfo(projectPath).absoluteDir(), t.logoPath).absoluteFilePath();
        QString error;
        r.logo = PlateLogo::load(path, &error);
        if (!r.logo)
            r.warnings << QStringLiteral("logo left out: %1").arg(error);
    }
    return r;
}

Result<SymbolMatrix> encodeFor(const DoorplateTemplate& t, const QByteArray& data) {
    if (t.symbology == Symbology::Qr)
        return encodeQr(data, t.qrErrorCorrection);
    return encodeDataMatrix(data, t.dataMatrixSize);
}

void placeCode(Doorplate& plate, const DoorplateTemplate& t) {
    plate.codeMm =
        QRectF(t.codeXMm, t.codeYMm, t.codeWidthMm, t.codeHeightMm(plate.symbol.rows, plate.symbol.cols));
    const QRectF quiet = plate.quietZoneMm();
    const QRectF sheet(QPointF(0, 0), plate.sizeMm);
    const QString quietText = QStringLiteral("%1 modules, %2")
                                  .arg(plate.quietZoneModules)
                                  .arg(mm(plate.quietZoneModules * plate.moduleMm()));
    if (!sheet.contains(quiet))
        plate.errors << QStringLiteral(
                            "the quiet zone of its %1 code (%2) reaches past the plate's edge; move the "
                            "code or make it smaller")
                            .arg(plate.symbol.description, quietText);
    else if (!plate.headerMm.isEmpty() && quiet.top() < plate.headerMm.bottom())
        plate.errors << QStringLiteral(
                            "the quiet zone of its %1 code (%2) overlaps the header band; move the code "
                            "down")
                            .arg(plate.symbol.description, quietText);
}

QString captionFor(const Doorplate& plate, double widthMm) {
    return QStringLiteral("%1 mm · %2").arg(formatWidthMm(widthMm), plate.symbol.description);
}

void addCaption(Doorplate& plate, const DoorplateTemplate& t, const TextMeasure& m, const QString& text) {
    const double pt = t.bodyPt * 0.75;
    const QRectF quiet = plate.quietZoneMm();
    const double baseline = quiet.bottom() + 0.5 + m.ascent(pt, false);
    if (baseline + 0.5 > plate.sizeMm.height()) {
        plate.warnings << QStringLiteral("the code caption does not fit below the code; left out");
        return;
    }
    const QString shown = m.elided(text, pt, false, plate.sizeMm.width() - 2.0);
    const double w = m.width(shown, pt, false);
    const double x = std::clamp(plate.codeMm.center().x() - w / 2, 1.0, plate.sizeMm.width() - 1.0 - w);
    plate.texts.push_back({QPointF(x, baseline), shown, m.family(), pt, false, kGrey});
}

/// Lays a line out at (x, top of line); a line too long is set smaller (down to 80 %) and then cut to
/// `widthMm`. Returns the line's height at the template's size, so that lines keep their spacing.
double addLine(Doorplate& plate, const TextMeasure& m, const QString& text, double x, double top,
               double widthMm, double pt, bool bold, const QString& color, const QString& what) {
    const double lineHeight = m.lineHeight(pt, bold);
    const double minPt = pt * 0.8;
    pt = std::max(minPt, std::min(pt, pt * widthMm / std::max(m.width(text, pt, bold), 1e-6)));
    QString shown = m.elided(text, pt, bold, widthMm);
    if (shown != text)
        plate.warnings << QStringLiteral("%1 shortened to fit: “%2”").arg(what, shown);
    plate.texts.push_back({QPointF(x, top + m.ascent(pt, bold)), shown, m.family(), pt, bold, color});
    return lineHeight;
}

void layoutHeader(Doorplate& plate, const DoorplateTemplate& t, const Project& project, const Poi& poi,
                  const BatchResources& res, const TextMeasure& m) {
    const double h = t.headerHeightMm;
    const double left = t.marginLeftMm, right = t.widthMm - t.marginRightMm;
    double x = left;
    if (res.logo) {
        const double lh = std::min(t.logoHeightMm, h - 4.0);
        const double lw = lh * res.logo->aspectRatio();
        plate.logo = res.logo;
        plate.logoMm = QRectF(left, (h - lh) / 2, lw, lh);
        x += lw + 3.0;
    }
    double roomLeft = right;
    if (t.shows(PlateField::Room) && !poi.room.isEmpty()) {
        const double w = std::min(m.width(poi.room, t.roomPt, true), right - x);
        const QString room = m.elided(poi.room, t.roomPt, true, right - x);
        roomLeft = right - w;
        plate.texts.push_back({QPointF(roomLeft, (h + m.capHeight(t.roomPt, true)) / 2), room, m.family(),
                               t.roomPt, true, kWhite});
    }
    if (t.shows(PlateField::Organization) && !project.name.isEmpty()) {
        const double pt = t.bodyPt * 1.1;
        const double width = roomLeft - 4.0 - x;
        if (width > 5.0) {
            QStringList lines;
            m.wrap(project.name, pt, true, width, 2, lines);
            const double lineH = m.lineHeight(pt, true);
            double baseline = (h - lineH * lines.size()) / 2 + m.ascent(pt, true);
            for (const QString& line : lines) {
                plate.texts.push_back({QPointF(x, baseline), line, m.family(), pt, true, kWhite});
                baseline += lineH;
            }
        }
    }
}

void layoutBody(Doorplate& plate, const DoorplateTemplate& t, const Project& project, const Poi& poi,
                const TextMeasure& m) {
    const QRectF quiet = plate.quietZoneMm();
    const bool codeOnRight = plate.codeMm.center().x() > t.widthMm / 2;
    const double colLeft = codeOnRight ? t.marginLeftMm : quiet.right() + kGapMm;
    const double colRight = codeOnRight ? quiet.left() - kGapMm : t.widthMm - t.marginRightMm;
    const double colWidth = colRight - colLeft;
    double top = plate.headerMm.isEmpty() ? t.marginTopMm : plate.headerMm.bottom() + t.marginTopMm;
    const double bottom = t.heightMm - t.marginBottomMm;
    if (colWidth < 10.0) {
        plate.errors << QStringLiteral("its %1 code leaves %2 beside it for the text")
                            .arg(plate.symbol.description, mm(colWidth));
        return;
    }

    if (plate.headerMm.isEmpty()) {
        if (t.shows(PlateField::Organization) && !project.name.isEmpty())
            top += addLine(plate, m, project.name, colLeft, top, colWidth, t.bodyPt, true, t.accentColor,
                           QStringLiteral("the hospital's name"));
        if (t.shows(PlateField::Room) && !poi.room.isEmpty())
            top += addLine(plate, m, poi.room, colLeft, top, colWidth, t.roomPt, true, t.accentColor,
                           QStringLiteral("the room"));
    }
    if (t.shows(PlateField::Name)) {
        // Two lines at the template's size; a long name is set smaller (down to 70 %) before it is cut.
        QStringList lines;
        double pt = t.titlePt;
        bool fits = m.wrap(poi.name, pt, true, colWidth, 2, lines);
        while (!fits && pt > t.titlePt * 0.7) {
            pt = std::max(t.titlePt * 0.7, pt * 0.95);
            fits = m.wrap(poi.name, pt, true, colWidth, 2, lines);
        }
        if (!fits)
            plate.warnings
                << QStringLiteral("the name shortened to fit: “%1”").arg(lines.join(QLatin1Char(' ')));
        for (const QString& line : lines) {
            plate.texts.push_back(
                {QPointF(colLeft, top + m.ascent(pt, true)), line, m.family(), pt, true, kInk});
            top += m.lineHeight(pt, true);
        }
    }
    if (t.shows(PlateField::Department) && !poi.department.isEmpty())
        top += addLine(plate, m, poi.department, colLeft, top, colWidth, t.bodyPt * 1.2, false, kGrey,
                       QStringLiteral("the department"));

    // Contact lines sit at the bottom of the column, the description above them.
    struct Line {
        QString text;
        QString what;
    };
    std::vector<Line> lines;
    if (t.shows(PlateField::Description) && !poi.description.isEmpty())
        lines.push_back({poi.description, QStringLiteral("the description")});
    if (t.shows(PlateField::Phone) && !poi.phone.isEmpty())
        lines.push_back({QStringLiteral("Tel. %1").arg(poi.phone), QStringLiteral("the phone number")});
    if (t.shows(PlateField::Email) && !poi.email.isEmpty())
        lines.push_back({poi.email, QStringLiteral("the e-mail address")});
    if (t.shows(PlateField::Url) && !poi.url.isEmpty())
        lines.push_back({poi.url, QStringLiteral("the web address")});
    if (t.shows(PlateField::Hours) && !poi.hours.isEmpty())
        lines.push_back({QStringLiteral("Open %1").arg(poi.hours), QStringLiteral("the opening hours")});
    const double lineH = m.lineHeight(t.bodyPt, false);
    const double room = bottom - (top + 2.0);
    const auto fitting = std::size_t(std::max(0.0, room / lineH));
    if (fitting < lines.size()) {
        QStringList dropped;
        for (std::size_t i = 0; i < lines.size() - fitting; ++i)
            dropped << lines[i].what;
        plate.warnings << QStringLiteral("no room for %1; left out").arg(dropped.join(QStringLiteral(", ")));
        lines.erase(lines.begin(), lines.begin() + std::ptrdiff_t(lines.size() - fitting));
    }
    // A line entirely below the code and its caption may use the plate's width up to the margin.
    const double codeColumnBottom =
        quiet.bottom() +
        (t.shows(PlateField::CodeCaption) ? 0.5 + m.lineHeight(t.bodyPt * 0.75, false) : 0.0);
    const double wideRight = codeOnRight ? t.widthMm - t.marginRightMm : colRight;
    double y = bottom - lineH * double(lines.size());
    for (const Line& line : lines) {
        const double width = y >= codeColumnBottom + 0.5 ? wideRight - colLeft : colWidth;
        y += addLine(plate, m, line.text, colLeft, y, width, t.bodyPt, false, kInk, line.what);
    }
}

Doorplate layoutPoiPlate(const Project& project, const Poi& poi, const DoorplateTemplate& t,
                         const BatchResources& res) {
    const TextMeasure m(res.family);
    Doorplate plate;
    plate.itemId = poi.id;
    plate.label = poi.name;
    plate.symbology = t.symbology;
    plate.sizeMm = QSizeF(t.widthMm, t.heightMm);
    plate.quietZoneModules = t.quietZoneModules;
    plate.accentColor = t.accentColor;
    if (t.headerHeightMm > 0)
        plate.headerMm = QRectF(0, 0, t.widthMm, t.headerHeightMm);
    plate.payload = doorplatePayloadText(payloadForPoi(project, poi, t.codeWidthMm, t.codePayload)).toUtf8();
    plate.doorplateCard = true;
    auto symbol = encodeFor(t, plate.payload);
    if (!symbol) {
        plate.errors << QStringLiteral("its payload is too large: %1").arg(symbol.error().message);
        return plate;
    }
    plate.symbol = std::move(symbol).value();
    placeCode(plate, t);
    if (!plate.headerMm.isEmpty()) {
        layoutHeader(plate, t, project, poi, res, m);
    } else if (res.logo) {
        const double lw = t.logoHeightMm * res.logo->aspectRatio();
        plate.logo = res.logo;
        plate.logoMm = QRectF(t.widthMm - t.marginRightMm - lw, t.marginTopMm, lw, t.logoHeightMm);
    }
    layoutBody(plate, t, project, poi, m);
    if (t.shows(PlateField::CodeCaption))
        addCaption(plate, t, m, captionFor(plate, t.codeWidthMm));
    return plate;
}

} // namespace

QFont plateFont(const QString& family, double pt, bool bold) {
    QFont font(family);
    font.setPixelSize(int(std::lround(pt * 25.4 / 72.0 * kTextUnitsPerMm)));
    font.setBold(bold);
    font.setHintingPreference(QFont::PreferNoHinting);
    return font;
}

QRectF Doorplate::quietZoneMm() const {
    const double q = quietZoneModules * moduleMm();
    return codeMm.adjusted(-q, -q, q, q);
}

bool DoorplateBatch::printable() const {
    return errors.isEmpty() && !plates.empty() &&
           std::all_of(plates.begin(), plates.end(), [](const Doorplate& p) { return p.printable(); });
}

DoorplateBatch layoutDoorplates(const Project& project, const QString& projectPath,
                                const DoorplateTemplate& t, const QStringList& poiIds) {
    DoorplateBatch batch;
    batch.errors = templateProblems(t);
    if (t.symbology == Symbology::Aruco)
        batch.errors << QStringLiteral(
            "an ArUco template prints ceiling markers for switching nodes, not POIs");
    if (!batch.errors.isEmpty())
        return batch;
    const BatchResources res = loadResources(t, projectPath);
    batch.warnings = res.warnings;
    std::vector<const Poi*> pois;
    for (const QString& id : poiIds)
        if (const Poi* poi = project.find<Poi>(id))
            pois.push_back(poi);
    // Plates are independent, and encoding a few hundred bytes with libdmtx's best encodation takes
    // milliseconds: lay them out on all cores.
    batch.plates = QtConcurrent::blockingMapped<std::vector<Doorplate>>(
        pois, [&](const Poi* poi) { return layoutPoiPlate(project, *poi, t, res); });
    return batch;
}

DoorplateBatch layoutCeilingMarkers(const Project& project, const QString& projectPath,
                                    const DoorplateTemplate& t, const QStringList& nodeIds) {
    DoorplateBatch batch;
    batch.errors = templateProblems(t);
    if (t.symbology != Symbology::Aruco)
        batch.errors << QStringLiteral("ceiling markers need an ArUco template");
    if (!batch.errors.isEmpty())
        return batch;
    const BatchResources res = loadResources(t, projectPath);
    batch.warnings = res.warnings;
    const TextMeasure m(res.family);

    for (const QString& id : nodeIds) {
        const SwitchingNode* node = project.find<SwitchingNode>(id);
        if (!node)
            continue;
        Doorplate plate;
        plate.itemId = node->id;
        plate.label = node->name.isEmpty() ? QStringLiteral("tag %1").arg(node->tagId) : node->name;
        plate.symbology = Symbology::Aruco;
        plate.sizeMm = QSizeF(t.widthMm, t.heightMm);
        plate.quietZoneModules = t.quietZoneModules;
        plate.accentColor = t.accentColor;
        plate.markerId = node->tagId;
        plate.arucoDictionary = t.arucoDictionary;
        auto symbol = encodeArucoMarker(t.arucoDictionary, node->tagId);
        if (!symbol) {
            plate.errors << symbol.error().message;
            batch.plates.push_back(std::move(plate));
            continue;
        }
        plate.symbol = std::move(symbol).value();
        placeCode(plate, t);
        // Below the marker: the id in plain text, large, then the node's name.
        const double innerW = t.widthMm - t.marginLeftMm - t.marginRightMm;
        double top = plate.quietZoneMm().bottom() + 2.0;
        auto centred = [&](const QString& text, double pt, bool bold, const QString& color,
                           const QString& what) {
            const QString shown = m.elided(text, pt, bold, innerW);
            if (shown != text)
                plate.warnings << QStringLiteral("%1 shortened to fit: “%2”").arg(what, shown);
            const double w = m.width(shown, pt, bold);
            plate.texts.push_back({QPointF(plate.codeMm.center().x() - w / 2, top + m.ascent(pt, bold)),
                                   shown, m.family(), pt, bold, color});
            top += m.lineHeight(pt, bold);
        };
        if (t.shows(PlateField::Room))
            centred(QString::number(node->tagId), t.roomPt, true, kInk, QStringLiteral("the tag id"));
        if (t.shows(PlateField::Name) && !node->name.isEmpty())
            centred(node->name, t.bodyPt, false, kGrey, QStringLiteral("the name"));
        if (top > t.heightMm - t.marginBottomMm)
            plate.warnings << QStringLiteral("the text below the marker runs into the bottom margin");
        if (t.shows(PlateField::CodeCaption))
            plate.texts.push_back({QPointF(t.marginLeftMm, t.heightMm - t.marginBottomMm / 2),
                                   captionFor(plate, t.codeWidthMm) + QStringLiteral(" · ceiling marker"),
                                   m.family(), t.bodyPt * 0.75, false, kGrey});
        if (res.logo) {
            const double lh = std::min(t.logoHeightMm, t.marginBottomMm * 2);
            plate.logo = res.logo;
            plate.logoMm = QRectF(t.widthMm - t.marginRightMm - lh * res.logo->aspectRatio(),
                                  t.heightMm - t.marginBottomMm - lh, lh * res.logo->aspectRatio(), lh);
        }
        batch.plates.push_back(std::move(plate));
    }
    return batch;
}

Doorplate layoutTag(const QByteArray& data, double widthMm, const DoorplateTemplate& t) {
    Doorplate plate;
    plate.itemId = QStringLiteral("tag");
    plate.label = QStringLiteral("the tag");
    plate.symbology = t.symbology;
    plate.payload = data;
    plate.quietZoneModules = t.quietZoneModules;
    auto symbol = encodeFor(t, data);
    if (!symbol) {
        plate.errors << symbol.error().message;
        return plate;
    }
    plate.symbol = std::move(symbol).value();
    const double module = widthMm / plate.symbol.cols;
    const double q = t.quietZoneModules * module;
    plate.codeMm = QRectF(q, q, widthMm, widthMm * plate.symbol.rows / plate.symbol.cols);
    plate.sizeMm = QSizeF(widthMm + 2 * q, plate.codeMm.height() + 2 * q);
    return plate;
}

Result<QStringList> selectSwitchingNodes(const Project& project, const QStringList& tags,
                                         const QString& floor) {
    QStringList ids;
    if (!tags.isEmpty()) {
        for (const QString& tag : tags) {
            const auto it = std::find_if(
                project.switchingNodes.begin(), project.switchingNodes.end(), [&](const SwitchingNode& s) {
                    return QString::number(s.tagId) == tag || s.name == tag || s.id == tag;
                });
            if (it == project.switchingNodes.end())
                return Error{
                    {}, {}, QStringLiteral("no switching node with tag id or name “%1”").arg(tag), {}};
            ids << it->id;
        }
        return ids;
    }
    QString floorId;
    if (!floor.isEmpty()) {
        for (const Floor& f : project.floors)
            if (f.id == floor || f.name == floor)
                floorId = f.id;
        if (floorId.isEmpty())
            return Error{{}, {}, QStringLiteral("no floor “%1”").arg(floor), {}};
    }
    for (const SwitchingNode& node : project.switchingNodes) {
        bool onFloor = floorId.isEmpty();
        for (auto it = node.placements.begin(); it != node.placements.end() && !onFloor; ++it)
            if (const LocalMap* map = project.find<LocalMap>(it.key()))
                onFloor = map->floorId == floorId;
        if (onFloor)
            ids << node.id;
    }
    return ids;
}

Result<QStringList> selectPois(const Project& project, const QStringList& names, const QString& floor) {
    QStringList ids;
    if (!names.isEmpty()) {
        for (const QString& name : names) {
            const Poi* poi = project.poiByName(name);
            if (!poi)
                return Error{{}, {}, QStringLiteral("no POI named “%1”").arg(name), {}};
            ids << poi->id;
        }
        return ids;
    }
    QString floorId;
    if (!floor.isEmpty()) {
        for (const Floor& f : project.floors)
            if (f.id == floor || f.name == floor)
                floorId = f.id;
        if (floorId.isEmpty())
            return Error{{}, {}, QStringLiteral("no floor “%1”").arg(floor), {}};
    }
    for (const Poi& poi : project.pois) {
        const LocalMap* map = project.find<LocalMap>(poi.mapId);
        if (floorId.isEmpty() || (map && map->floorId == floorId))
            ids << poi.id;
    }
    return ids;
}

} // namespace waymark
