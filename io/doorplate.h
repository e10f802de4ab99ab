#pragma once

#include "code_symbol.h"
#include "plate_logo.h"

#include "model/doorplate_template.h"
#include "model/project.h"
#include "model/scan_range.h"

#include <QFont>
#include <QPointF>
#include <QRectF>
#include <QSizeF>
#include <QString>
#include <QStringList>

#include <memory>
#include <vector>

namespace waymark {

/// Plate text is set in units of 1/100 mm (kTextUnitsPerMm), with the font's size in those units: a
/// pixel size does not depend on the device's resolution, and at this scale rounding it changes a
/// 10 pt line by less than 0.2 %. Layout measures with this font and the renderer draws with it, so a
/// line is as wide on the screen as in the PDF.
constexpr double kTextUnitsPerMm = 100.0;
QFont plateFont(const QString& family, double pt, bool bold);

/// One line of text on a plate, already laid out: its baseline's left end in millimetres from the
/// plate's top-left corner, shortened to fit.
struct PlateText {
    QPointF baselineMm;
    QString text;
    QString family;
    double pt = 10.0;
    bool bold = false;
    QString color; ///< #rrggbb
};

/// Whether a plate's code, rendered and decoded again, gave back what it should.
struct PlateVerification {
    enum class Status { Unchecked, Passed, Failed };
    Status status = Status::Unchecked;
    QString message; ///< what was read, or why nothing was
    double decodeMs = 0.0;
    ScanRange range; ///< for the reference camera (model/scan_range.h)
};

/// A plate laid out and ready to draw: the designer's preview, the printout, the PDF and the image the
/// verification decodes all draw this, through the one renderer (doorplate_renderer.h).
struct Doorplate {
    QString itemId; ///< the POI, or for a ceiling marker the switching node
    QString label;  ///< its name, for messages
    Symbology symbology = Symbology::DataMatrix;
    QSizeF sizeMm;
    QByteArray payload;         ///< the bytes in the code (a UTF-8 vCard); empty for an ArUco marker
    bool doorplateCard = false; ///< the payload is a doorplate vCard (not a `waymark tag`'s free text)
    int markerId = -1;          ///< for an ArUco marker
    QString arucoDictionary;
    SymbolMatrix symbol;
    QRectF codeMm; ///< the modules, without the quiet zone
    int quietZoneModules = 2;
    QRectF headerMm; ///< empty for none
    QString accentColor;
    std::vector<PlateText> texts;
    std::shared_ptr<const PlateLogo> logo;
    QRectF logoMm;
    QStringList warnings; ///< printed anyway: text shortened or left out
    QStringList errors;   ///< cannot be printed: the payload does not fit, the quiet zone is not free
    PlateVerification verification;

    bool printable() const { return errors.isEmpty() && !symbol.isNull(); }
    double moduleMm() const { return symbol.isNull() ? 0.0 : codeMm.width() / symbol.cols; }
    /// The code with its quiet zone.
    QRectF quietZoneMm() const;
};

/// Plates laid out with one template.
struct DoorplateBatch {
    std::vector<Doorplate> plates;
    QStringList warnings; ///< about the whole batch: a font or logo that is missing and was replaced
    QStringList errors;   ///< the template cannot be used (templateProblems); then there are no plates

    bool printable() const;
};

/// Plates for these POIs (ids; unknown ids are skipped) with a Data Matrix or QR template. Fonts and
/// the logo (relative to the project file) are looked up once; what is missing is replaced, with a warning.
DoorplateBatch layoutDoorplates(const Project& project, const QString& projectPath,
                                const DoorplateTemplate& t, const QStringList& poiIds);

/// Ceiling markers for these switching nodes (ids) with an ArUco template: the marker whose id is the
/// node's tag id, the id in plain text below it, the node's name.
DoorplateBatch layoutCeilingMarkers(const Project& project, const QString& projectPath,
                                    const DoorplateTemplate& t, const QStringList& nodeIds);

/// `waymark tag`: a code alone, `widthMm` wide, on a plate that is just the code and its quiet zone.
Doorplate layoutTag(const QByteArray& data, double widthMm, const DoorplateTemplate& t);

/// The POIs a template prints: `names` (POI names; an unknown name is an error naming it), else those on
/// maps of `floor` (floor id or name), else all; in project order.
Result<QStringList> selectPois(const Project& project, const QStringList& names, const QString& floor);
/// The switching nodes to print markers for: `tags` (tag ids or names), else those placed on a map of
/// `floor`, else all.
Result<QStringList> selectSwitchingNodes(const Project& project, const QStringList& tags,
                                         const QString& floor);

} // namespace waymark
