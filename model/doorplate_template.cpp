#include "doorplate_template.h"

#include <QRegularExpression>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

namespace waymark {

namespace {

constexpr std::array<std::pair<Symbology, const char*>, 3> kSymbologies{{
    {Symbology::DataMatrix, "datamatrix"},
    {Symbology::Qr, "qr"},
    {Symbology::Aruco, "aruco"},
}};

constexpr std::array<std::pair<PlateField, const char*>, 10> kFields{{
    {PlateField::Organization, "organization"},
    {PlateField::Room, "room"},
    {PlateField::Name, "name"},
    {PlateField::Department, "department"},
    {PlateField::Phone, "phone"},
    {PlateField::Email, "email"},
    {PlateField::Url, "url"},
    {PlateField::Hours, "hours"},
    {PlateField::Description, "description"},
    {PlateField::CodeCaption, "code_caption"},
}};

// The smallest text area beside the code that still holds a readable name.
constexpr double kMinTextWidthMm = 20.0;
constexpr double kMinCodeWidthMm = 5.0;
constexpr double kMinPlateMm = 20.0;
constexpr double kMaxPlateMm = 1000.0;

QString mm(double v) {
    return QString::number(v, 'f', 1) + QStringLiteral(" mm");
}

} // namespace

QString toString(Symbology symbology) {
    for (const auto& [s, name] : kSymbologies)
        if (s == symbology)
            return QString::fromLatin1(name);
    return {};
}

std::optional<Symbology> symbologyFromString(const QString& text) {
    for (const auto& [s, name] : kSymbologies)
        if (text.compare(QLatin1String(name), Qt::CaseInsensitive) == 0)
            return s;
    return std::nullopt;
}

QString toString(QrErrorCorrection level) {
    switch (level) {
    case QrErrorCorrection::Low:
        return QStringLiteral("L");
    case QrErrorCorrection::Medium:
        return QStringLiteral("M");
    case QrErrorCorrection::Quartile:
        return QStringLiteral("Q");
    case QrErrorCorrection::High:
        return QStringLiteral("H");
    }
    return {};
}

std::optional<QrErrorCorrection> qrErrorCorrectionFromString(const QString& text) {
    for (QrErrorCorrection l : {QrErrorCorrection::Low, QrErrorCorrection::Medium,
                                QrErrorCorrection::Quartile, QrErrorCorrection::High})
        if (text.compare(toString(l), Qt::CaseInsensitive) == 0)
            return l;
    return std::nullopt;
}

QString DataMatrixSize::toString() const {
    switch (mode) {
    case Mode::SmallestSquare:
        return QStringLiteral("square");
    case Mode::SmallestRectangle:
        return QStringLiteral("rectangle");
    case Mode::Fixed:
        return QStringLiteral("%1x%2").arg(rows).arg(cols);
    }
    return {};
}

std::optional<DataMatrixSize> DataMatrixSize::fromString(const QString& text) {
    if (text == QLatin1String("square"))
        return DataMatrixSize{};
    if (text == QLatin1String("rectangle"))
        return DataMatrixSize{Mode::SmallestRectangle, 0, 0};
    static const QRegularExpression fixed(QStringLiteral("^(\\d+)x(\\d+)$"));
    const auto match = fixed.match(text);
    if (!match.hasMatch())
        return std::nullopt;
    const DataMatrixSize size{Mode::Fixed, match.captured(1).toInt(), match.captured(2).toInt()};
    const auto& sizes = all();
    if (std::find(sizes.begin(), sizes.end(), size) == sizes.end())
        return std::nullopt;
    return size;
}

const std::vector<DataMatrixSize>& DataMatrixSize::all() {
    static const std::vector<DataMatrixSize> sizes = [] {
        std::vector<DataMatrixSize> s;
        for (int n : {10, 12, 14, 16, 18, 20, 22, 24, 26,  32,  36,  40,
                      44, 48, 52, 64, 72, 80, 88, 96, 104, 120, 132, 144})
            s.push_back({Mode::Fixed, n, n});
        for (auto [r, c] : {std::pair{8, 18}, {8, 32}, {12, 26}, {12, 36}, {16, 36}, {16, 48}})
            s.push_back({Mode::Fixed, r, c});
        return s;
    }();
    return sizes;
}

const std::vector<ArucoDictionaryInfo>& arucoDictionaries() {
    static const std::vector<ArucoDictionaryInfo> list{
        {"4x4_50", 4, 50},        {"4x4_100", 4, 100},         {"4x4_250", 4, 250},
        {"4x4_1000", 4, 1000},    {"5x5_50", 5, 50},           {"5x5_100", 5, 100},
        {"5x5_250", 5, 250},      {"5x5_1000", 5, 1000},       {"6x6_50", 6, 50},
        {"6x6_100", 6, 100},      {"6x6_250", 6, 250},         {"6x6_1000", 6, 1000},
        {"7x7_50", 7, 50},        {"7x7_100", 7, 100},         {"7x7_250", 7, 250},
        {"7x7_1000", 7, 1000},    {"original", 5, 1024},       {"apriltag_16h5", 4, 30},
        {"apriltag_25h9", 5, 35}, {"apriltag_36h10", 6, 2320}, {"apriltag_36h11", 6, 587},
    };
    return list;
}

const ArucoDictionaryInfo* findArucoDictionary(const QString& name) {
    for (const ArucoDictionaryInfo& d : arucoDictionaries())
        if (name.compare(QLatin1String(d.name), Qt::CaseInsensitive) == 0)
            return &d;
    return nullptr;
}

QString toString(PlateField field) {
    for (const auto& [f, name] : kFields)
        if (f == field)
            return QString::fromLatin1(name);
    return {};
}

std::optional<PlateField> plateFieldFromString(const QString& text) {
    for (const auto& [f, name] : kFields)
        if (text == QLatin1String(name))
            return f;
    return std::nullopt;
}

QString displayName(PlateField field) {
    switch (field) {
    case PlateField::Organization:
        return QStringLiteral("Hospital");
    case PlateField::Room:
        return QStringLiteral("Room");
    case PlateField::Name:
        return QStringLiteral("Name");
    case PlateField::Department:
        return QStringLiteral("Department");
    case PlateField::Phone:
        return QStringLiteral("Phone");
    case PlateField::Email:
        return QStringLiteral("E-mail");
    case PlateField::Url:
        return QStringLiteral("Web address");
    case PlateField::Hours:
        return QStringLiteral("Opening hours");
    case PlateField::Description:
        return QStringLiteral("Description");
    case PlateField::CodeCaption:
        return QStringLiteral("Code width caption");
    }
    return {};
}

const std::vector<PlateField>& allPlateFields() {
    static const std::vector<PlateField> fields = [] {
        std::vector<PlateField> f;
        for (const auto& entry : kFields)
            f.push_back(entry.first);
        return f;
    }();
    return fields;
}

bool DoorplateTemplate::shows(PlateField field) const {
    return std::find(fields.begin(), fields.end(), field) != fields.end();
}

DoorplateTemplate defaultDoorplateTemplate() {
    DoorplateTemplate t;
    t.id = QStringLiteral("doorplate");
    t.name = QStringLiteral("Hospital doorplate 125 × 88 mm");
    t.fields = {PlateField::Organization, PlateField::Room,  PlateField::Name,  PlateField::Department,
                PlateField::Phone,        PlateField::Email, PlateField::Hours, PlateField::CodeCaption};
    return t;
}

DoorplateTemplate defaultCeilingMarkerTemplate() {
    DoorplateTemplate t;
    t.id = QStringLiteral("ceiling-marker");
    t.name = QStringLiteral("Ceiling marker 180 × 240 mm");
    t.symbology = Symbology::Aruco;
    t.widthMm = 180.0;
    t.heightMm = 240.0;
    t.marginLeftMm = t.marginTopMm = t.marginRightMm = t.marginBottomMm = 10.0;
    t.headerHeightMm = 0.0;
    // 130 mm of black square: 4x4 bits plus the border are 6 modules of 21.7 mm, and the white border
    // OpenCV's detector needs around it (one module) still lies on the plate.
    t.codeWidthMm = 130.0;
    t.codeXMm = 25.0;
    t.codeYMm = 22.0;
    t.quietZoneModules = 1;
    t.roomPt = 48.0;
    t.bodyPt = 14.0;
    t.fields = {PlateField::Room, PlateField::Name, PlateField::CodeCaption};
    return t;
}

const DoorplateTemplate* findDoorplateTemplate(const std::vector<DoorplateTemplate>& templates,
                                               const QString& idOrName) {
    for (const DoorplateTemplate& t : templates)
        if (t.id == idOrName)
            return &t;
    for (const DoorplateTemplate& t : templates)
        if (t.name == idOrName)
            return &t;
    return nullptr;
}

std::optional<int> fixedModuleCount(const DoorplateTemplate& t) {
    if (t.symbology == Symbology::DataMatrix && t.dataMatrixSize.mode == DataMatrixSize::Mode::Fixed)
        return t.dataMatrixSize.cols;
    if (t.symbology == Symbology::Aruco)
        if (const ArucoDictionaryInfo* d = findArucoDictionary(t.arucoDictionary))
            return d->bits + 2;
    return std::nullopt;
}

double tallestCodeAspect(const DoorplateTemplate& t) {
    if (t.symbology != Symbology::DataMatrix)
        return 1.0;
    switch (t.dataMatrixSize.mode) {
    case DataMatrixSize::Mode::SmallestSquare:
        return 1.0;
    case DataMatrixSize::Mode::SmallestRectangle:
        return 12.0 / 26.0;
    case DataMatrixSize::Mode::Fixed:
        return double(t.dataMatrixSize.rows) / t.dataMatrixSize.cols;
    }
    return 1.0;
}

QStringList templateProblems(const DoorplateTemplate& t) {
    QStringList problems;
    const double values[] = {t.widthMm,       t.heightMm,       t.marginLeftMm,   t.marginTopMm,
                             t.marginRightMm, t.marginBottomMm, t.headerHeightMm, t.codeWidthMm,
                             t.codeXMm,       t.codeYMm,        t.titlePt,        t.roomPt,
                             t.bodyPt,        t.logoHeightMm};
    for (double v : values)
        if (!std::isfinite(v)) {
            problems << QStringLiteral("a size is not a number");
            return problems;
        }
    if (t.widthMm < kMinPlateMm || t.heightMm < kMinPlateMm || t.widthMm > kMaxPlateMm ||
        t.heightMm > kMaxPlateMm)
        problems << QStringLiteral("the plate is %1 × %2; it must be %3 to %4 mm on each side")
                        .arg(mm(t.widthMm), mm(t.heightMm))
                        .arg(kMinPlateMm)
                        .arg(kMaxPlateMm);
    if (std::min({t.marginLeftMm, t.marginTopMm, t.marginRightMm, t.marginBottomMm}) < 0)
        problems << QStringLiteral("a margin is negative");
    const double innerW = t.widthMm - t.marginLeftMm - t.marginRightMm;
    const double innerH = t.heightMm - t.marginTopMm - t.marginBottomMm;
    if (innerW <= 0 || innerH <= 0)
        problems << QStringLiteral(
                        "the margins (%1 + %2 across, %3 + %4 down) leave nothing of a %5 × %6 plate")
                        .arg(mm(t.marginLeftMm), mm(t.marginRightMm), mm(t.marginTopMm), mm(t.marginBottomMm),
                             mm(t.widthMm), mm(t.heightMm));
    if (t.headerHeightMm < 0 || t.headerHeightMm > t.heightMm / 2)
        problems << QStringLiteral("the header band (%1) must be between 0 and half the plate's height (%2)")
                        .arg(mm(t.headerHeightMm), mm(t.heightMm / 2));
    if (t.quietZoneModules < (t.symbology == Symbology::Aruco ? 1 : 2) || t.quietZoneModules > 10)
        problems << QStringLiteral("the quiet zone is %1 module(s); it must be %2 to 10")
                        .arg(t.quietZoneModules)
                        .arg(t.symbology == Symbology::Aruco ? 1 : 2);
    if (t.symbology == Symbology::Aruco && !findArucoDictionary(t.arucoDictionary))
        problems << QStringLiteral("unknown ArUco dictionary “%1”").arg(t.arucoDictionary);
    for (double pt : {t.titlePt, t.roomPt, t.bodyPt})
        if (pt < 4 || pt > 200) {
            problems << QStringLiteral("font sizes must be 4 to 200 pt (got %1 pt)").arg(pt);
            break;
        }
    if (!t.logoPath.isEmpty() && (t.logoHeightMm <= 0 || t.logoHeightMm > t.heightMm))
        problems << QStringLiteral("the logo height (%1) must be positive and at most the plate's height")
                        .arg(mm(t.logoHeightMm));
    static const QRegularExpression rgb(QStringLiteral("^#[0-9a-fA-F]{6}$"));
    if (!rgb.match(t.accentColor).hasMatch())
        problems << QStringLiteral("the accent colour “%1” is not #rrggbb").arg(t.accentColor);
    if (!problems.isEmpty())
        return problems;

    if (t.codeWidthMm < kMinCodeWidthMm)
        problems << QStringLiteral("the code is %1 wide; at least %2 mm are needed")
                        .arg(mm(t.codeWidthMm))
                        .arg(kMinCodeWidthMm);
    // The code must lie inside the margins, its quiet zone inside the plate and clear of the header.
    const double codeH = t.codeWidthMm * tallestCodeAspect(t);
    // The quiet zone's size is known here only when the symbol size is; otherwise each plate checks it.
    const std::optional<int> modules = fixedModuleCount(t);
    const double quiet = modules ? t.quietZoneModules * t.codeWidthMm / *modules : 0.0;
    const double left = t.codeXMm, top = t.codeYMm, right = t.codeXMm + t.codeWidthMm,
                 bottom = t.codeYMm + codeH;
    if (left < t.marginLeftMm || top < t.marginTopMm || right > t.widthMm - t.marginRightMm ||
        bottom > t.heightMm - t.marginBottomMm)
        problems << QStringLiteral(
                        "the code (%1 × %2 at %3, %4) does not fit inside the margins of the %5 × %6 "
                        "plate")
                        .arg(mm(t.codeWidthMm), mm(codeH), mm(left), mm(top), mm(t.widthMm), mm(t.heightMm));
    else if (left - quiet < 0 || top - quiet < 0 || right + quiet > t.widthMm || bottom + quiet > t.heightMm)
        problems << QStringLiteral("the code's quiet zone (%1 modules, %2) reaches past the plate's edge")
                        .arg(t.quietZoneModules)
                        .arg(mm(quiet));
    else if (t.headerHeightMm > 0 && top - quiet < t.headerHeightMm)
        problems << QStringLiteral("the code's quiet zone (%1) overlaps the %2 header band")
                        .arg(mm(quiet), mm(t.headerHeightMm));
    if (!problems.isEmpty())
        return problems;

    // Text beside the code (DataMatrix/QR plates put the text on the wider side of the code).
    if (t.symbology != Symbology::Aruco) {
        const double besideLeft = left - quiet - t.marginLeftMm;
        const double besideRight = t.widthMm - t.marginRightMm - (right + quiet);
        const double below = t.heightMm - t.marginBottomMm - (bottom + quiet);
        const bool textFields = t.shows(PlateField::Name) || t.shows(PlateField::Department) ||
                                t.shows(PlateField::Phone) || t.shows(PlateField::Email) ||
                                t.shows(PlateField::Url) || t.shows(PlateField::Hours) ||
                                t.shows(PlateField::Description);
        if (textFields && std::max({besideLeft, besideRight}) < kMinTextWidthMm && below < 10.0)
            problems << QStringLiteral("the code leaves %1 beside it for the text; at least %2 mm are needed")
                            .arg(mm(std::max(besideLeft, besideRight)))
                            .arg(kMinTextWidthMm);
        const double titleMm = t.titlePt * 25.4 / 72.0 * 1.2;
        if (t.shows(PlateField::Name) && titleMm > innerH - t.headerHeightMm)
            problems << QStringLiteral("a %1 pt name is taller than the %2 left below the header")
                            .arg(t.titlePt)
                            .arg(mm(innerH - t.headerHeightMm));
    }
    const double roomMm = t.roomPt * 25.4 / 72.0;
    if (t.shows(PlateField::Room) && t.symbology != Symbology::Aruco && t.headerHeightMm > 0 &&
        roomMm > t.headerHeightMm)
        problems << QStringLiteral("a %1 pt room number does not fit the %2 header band")
                        .arg(t.roomPt)
                        .arg(mm(t.headerHeightMm));
    return problems;
}

QString toString(CodePayload payload) {
    return payload == CodePayload::Compact ? QStringLiteral("compact") : QStringLiteral("full");
}

std::optional<CodePayload> codePayloadFromString(const QString& text) {
    for (CodePayload p : {CodePayload::Full, CodePayload::Compact})
        if (text == toString(p))
            return p;
    return std::nullopt;
}

} // namespace waymark
