#pragma once

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace waymark {

/// What a template prints: Data Matrix or QR doorplates for POIs, or ArUco ceiling markers for
/// switching nodes.
enum class Symbology { DataMatrix, Qr, Aruco };
QString toString(Symbology symbology);
std::optional<Symbology> symbologyFromString(const QString& text);

enum class QrErrorCorrection { Low, Medium, Quartile, High };
QString toString(QrErrorCorrection level); ///< "L", "M", "Q", "H"
std::optional<QrErrorCorrection> qrErrorCorrectionFromString(const QString& text);

/// A Data Matrix ECC 200 symbol size: the smallest square or rectangular symbol the data fits in,
/// or one fixed size.
struct DataMatrixSize {
    enum class Mode { SmallestSquare, SmallestRectangle, Fixed };
    Mode mode = Mode::SmallestSquare;
    int rows = 0; ///< for Fixed
    int cols = 0;

    /// "square", "rectangle" or "24x24", "16x48"
    QString toString() const;
    static std::optional<DataMatrixSize> fromString(const QString& text);
    /// The 30 ECC 200 sizes (24 square 10x10 ... 144x144, 6 rectangular 8x18 ... 16x48), smallest first.
    static const std::vector<DataMatrixSize>& all();

    friend bool operator==(const DataMatrixSize&, const DataMatrixSize&) = default;
};

/// An ArUco dictionary OpenCV predefines: its name ("4x4_50"), bits per side and number of markers.
struct ArucoDictionaryInfo {
    const char* name;
    int bits;
    int markers;
};
/// In the order of OpenCV's PREDEFINED_DICTIONARY_NAME (DICT_4X4_50 = 0 ... DICT_APRILTAG_36h11 = 20).
const std::vector<ArucoDictionaryInfo>& arucoDictionaries();
const ArucoDictionaryInfo* findArucoDictionary(const QString& name);

/// The text a plate can show.
enum class PlateField {
    Organization, ///< the hospital (project name), in the header band
    Room,
    Name,
    Department,
    Phone,
    Email,
    Url,
    Hours,
    Description,
    CodeCaption, ///< "40 mm · Data Matrix 52×52" under the code
};
QString toString(PlateField field);
std::optional<PlateField> plateFieldFromString(const QString& text);
QString displayName(PlateField field);
const std::vector<PlateField>& allPlateFields();

/// What a plate's code carries. The whole contact (what a phone shows), or only the place's name and the
/// Waymark fields: a symbol of about 44 × 44 modules instead of 64 × 64 or more, which a robot's camera
/// reads from a metre where the full one needs half that (see "Maps that annotate themselves").
enum class CodePayload { Full, Compact };
QString toString(CodePayload payload);
std::optional<CodePayload> codePayloadFromString(const QString& text);

/// How a plate looks. All lengths in millimetres, from the plate's top-left corner.
struct DoorplateTemplate {
    QString id;
    QString name;
    double widthMm = 125.0;
    double heightMm = 88.0;
    double marginLeftMm = 6.0;
    double marginTopMm = 6.0;
    double marginRightMm = 6.0;
    double marginBottomMm = 6.0;
    double headerHeightMm = 21.0; ///< the accent-coloured band across the top; 0 for none

    Symbology symbology = Symbology::DataMatrix;
    double codeWidthMm = 40.0; ///< the printed width of the code itself (without quiet zone)
    double codeXMm = 79.0;     ///< the code's top-left corner
    double codeYMm = 28.0;
    int quietZoneModules = 2;
    CodePayload codePayload = CodePayload::Full;
    DataMatrixSize dataMatrixSize;
    QrErrorCorrection qrErrorCorrection = QrErrorCorrection::Medium;
    QString arucoDictionary = QStringLiteral("4x4_50");

    std::vector<PlateField> fields; ///< the fields shown
    QString fontFamily = QStringLiteral("DejaVu Sans");
    double titlePt = 20.0; ///< the name
    double roomPt = 26.0;  ///< the room number (and a marker's tag id)
    double bodyPt = 10.5;  ///< everything else
    QString logoPath;      ///< PNG/JPEG/SVG, relative to the project file; empty for none
    double logoHeightMm = 13.0;
    QString accentColor = QStringLiteral("#005eb8"); ///< #rrggbb, the header band and the title

    bool shows(PlateField field) const;
    /// The code's height for a symbol of rows × cols modules.
    double codeHeightMm(int rows, int cols) const { return codeWidthMm * rows / cols; }

    friend bool operator==(const DoorplateTemplate&, const DoorplateTemplate&) = default;
};

/// The default hospital doorplate: 125 × 88 mm (four to an A4 or Letter sheet), a blue header band with
/// the hospital and the room number, the name, department, phone, e-mail and hours, a 40 mm Data Matrix.
DoorplateTemplate defaultDoorplateTemplate();
/// The default ceiling marker: a 130 mm ArUco 4x4_50 marker on a 180 × 240 mm plate, the tag id below.
DoorplateTemplate defaultCeilingMarkerTemplate();

/// Why a template cannot be printed, whatever the plate says: sizes out of range, margins that leave no
/// room, a code outside the margins (or, when its size is fixed, its quiet zone past the plate's edge or
/// over the header), too little room beside the code for the text. Empty when it can be used. The quiet
/// zone of a code whose size depends on the payload is checked plate by plate.
QStringList templateProblems(const DoorplateTemplate& t);

/// The template with this id, or else with this name; null when there is none.
const DoorplateTemplate* findDoorplateTemplate(const std::vector<DoorplateTemplate>& templates,
                                               const QString& idOrName);

/// The modules across the code when the template fixes them (a fixed Data Matrix size, an ArUco
/// dictionary's bits + 2), else nullopt.
std::optional<int> fixedModuleCount(const DoorplateTemplate& t);
/// The largest height / width a code of this template can have.
double tallestCodeAspect(const DoorplateTemplate& t);

} // namespace waymark
