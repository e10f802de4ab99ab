#include "cli.h"
#include "cli_support.h"
#include "commands.h"
#include "plate_report.h"

#include "io/doorplate_sheet.h"
#include "io/project_file.h"

#include <QFileInfo>

namespace waymark::cli {

namespace {

/// --template, else the project's first Data Matrix / QR template, else the built-in doorplate.
std::optional<DoorplateTemplate> chooseTemplate(const Project& project, const QString& wanted, bool markers) {
    if (!wanted.isEmpty()) {
        const DoorplateTemplate* t = findDoorplateTemplate(project.doorplateTemplates, wanted);
        if (!t)
            return std::nullopt;
        return *t;
    }
    for (const DoorplateTemplate& t : project.doorplateTemplates)
        if ((t.symbology == Symbology::Aruco) == markers)
            return t;
    return markers ? defaultCeilingMarkerTemplate() : defaultDoorplateTemplate();
}

} // namespace

int runPlateCommand(const QStringList& args, bool markers) {
    const char* command = markers ? "markers" : "doorplates";
    QCommandLineParser parser;
    const QCommandLineOption outFile(QStringLiteral("out"), QStringLiteral("The PDF to write."),
                                     QStringLiteral("file.pdf"));
    const QCommandLineOption poi(QStringLiteral("poi"),
                                 QStringLiteral("Only this POI (by name); repeat for more."),
                                 QStringLiteral("name"));
    const QCommandLineOption tag(
        QStringLiteral("tag"), QStringLiteral("Only this switching node (tag id or name); repeat for more."),
        QStringLiteral("tag"));
    const QCommandLineOption floor(QStringLiteral("floor"),
                                   QStringLiteral("Only what is on this floor (id or name)."),
                                   QStringLiteral("floor"));
    const QCommandLineOption symbology(QStringLiteral("symbology"),
                                       QStringLiteral("datamatrix or qr (default: the template's)."),
                                       QStringLiteral("symbology"));
    const QCommandLineOption dictionary(
        QStringLiteral("dictionary"),
        QStringLiteral("The ArUco dictionary (default: the template's, 4x4_50)."), QStringLiteral("name"));
    const QCommandLineOption width(QStringLiteral("width-mm"),
                                   QStringLiteral("The printed width of the code (default: the template's)."),
                                   QStringLiteral("mm"));
    const QCommandLineOption paper(QStringLiteral("paper"), QStringLiteral("a4 or letter."),
                                   QStringLiteral("paper"), QStringLiteral("a4"));
    const QCommandLineOption perPage(
        QStringLiteral("per-page"),
        QStringLiteral("At most this many plates per page (default: as many as fit)."), QStringLiteral("n"),
        QStringLiteral("0"));
    const QCommandLineOption templ(QStringLiteral("template"),
                                   QStringLiteral("A template of the project (id or name)."),
                                   QStringLiteral("template"));
    const QCommandLineOption reader(
        QStringLiteral("reader"),
        QStringLiteral("The decoder that verifies the codes: zxing (default) or libdmtx."),
        QStringLiteral("reader"), QStringLiteral("zxing"));
    const QCommandLineOption force(
        QStringLiteral("force"),
        QStringLiteral("Write the PDF even when codes fail verification (they are marked; "
                       "the exit code stays 1)."));
    const QCommandLineOption dpi = dpiOption();
    parser.addOptions({outFile, markers ? tag : poi, floor, markers ? dictionary : symbology, width, paper,
                       perPage, templ, dpi, force});
    const QCommandLineOption payload(
        QStringLiteral("payload"),
        QStringLiteral("What the code carries: full (the whole contact, default: the template's) or compact "
                       "(the name and the Waymark fields: a smaller symbol robots read from further away)."),
        QStringLiteral("kind"));
    if (!markers)
        parser.addOptions({reader, payload});
    parser.addPositionalArgument(QStringLiteral("project"),
                                 QStringLiteral("A Waymark project file (.waymark)."));
    const QString description =
        markers ? QStringLiteral(
                      "Writes ceiling markers for the project's switching nodes to a PDF: the ArUco "
                      "marker whose id is the node's tag id, the id in plain text below it. Each marker "
                      "is rendered at 300 dpi and detected again first; exit 1 if any is not.")
                : QStringLiteral(
                      "Writes doorplates for the project's POIs to a PDF, several to a page with crop "
                      "marks, at exact size. Each code carries a vCard 3.0 with the POI's details and "
                      "X-WAYMARK-POI, -MAP and -WIDTH-MM; each is rendered at 300 dpi and decoded again "
                      "before the PDF is written; exit 1 if any fails.");
    if (auto code = parseArguments(parser, command, description, args, 1))
        return *code;
    if (!parser.isSet(outFile)) {
        err() << "waymark " << command << ": --out <file.pdf> is required\n";
        return UsageOrIo;
    }
    const auto paperSize = paperFromString(parser.value(paper));
    if (!paperSize) {
        err() << "waymark " << command << ": unknown paper '" << parser.value(paper) << "' (a4, letter)\n";
        return UsageOrIo;
    }
    bool ok = false;
    const int maxPerPage = parser.value(perPage).toInt(&ok);
    if (!ok || maxPerPage < 0) {
        err() << "waymark " << command << ": --per-page must be a whole number >= 0\n";
        return UsageOrIo;
    }
    const auto dots = readDpi(command, parser, dpi);
    const auto codeReader =
        markers ? std::optional<CodeReader>(CodeReader::Zxing) : codeReaderFromString(parser.value(reader));
    if (!dots)
        return UsageOrIo;
    if (!codeReader) {
        err() << "waymark " << command << ": unknown reader '" << parser.value(reader)
              << "' (zxing, libdmtx)\n";
        return UsageOrIo;
    }

    const QString projectPath = parser.positionalArguments().first();
    if (!QFileInfo(projectPath).isFile()) {
        err() << "waymark " << command << ": " << projectPath << ": no such file\n";
        return UsageOrIo;
    }
    // The grids are not needed: a project whose map files are missing still gets its plates.
    const auto read = readProjectFile(projectPath);
    if (!read) {
        printError(command, read.error());
        return exitCodeFor(read.error());
    }
    const Project& project = read.value();

    auto chosen = chooseTemplate(project, parser.value(templ), markers);
    if (!chosen) {
        err() << "waymark " << command << ": the project has no template “" << parser.value(templ) << "”\n";
        return UsageOrIo;
    }
    DoorplateTemplate t = *chosen;
    if (!markers && parser.isSet(payload)) {
        const auto p = codePayloadFromString(parser.value(payload));
        if (!p) {
            err() << "waymark " << command << ": --payload must be full or compact\n";
            return UsageOrIo;
        }
        t.codePayload = *p;
    }
    if (!markers && parser.isSet(symbology)) {
        const auto s = symbologyFromString(parser.value(symbology));
        if (!s || *s == Symbology::Aruco) {
            err() << "waymark " << command << ": unknown symbology '" << parser.value(symbology)
                  << "' (datamatrix, qr; ceiling markers: waymark markers)\n";
            return UsageOrIo;
        }
        t.symbology = *s;
    }
    if (markers && parser.isSet(dictionary))
        t.arucoDictionary = parser.value(dictionary);
    if (parser.isSet(width)) {
        t.codeWidthMm = parser.value(width).toDouble(&ok);
        if (!ok) {
            err() << "waymark " << command << ": --width-mm must be a number\n";
            return UsageOrIo;
        }
    }

    const auto selected = markers ? selectSwitchingNodes(project, parser.values(tag), parser.value(floor))
                                  : selectPois(project, parser.values(poi), parser.value(floor));
    if (!selected) {
        printError(command, selected.error());
        return Failed;
    }
    if (selected.value().isEmpty()) {
        err() << "waymark " << command << ": nothing to print (no " << (markers ? "switching nodes" : "POIs")
              << " selected)\n";
        return Failed;
    }

    const auto layout = sheetLayout(QSizeF(t.widthMm, t.heightMm), *paperSize, maxPerPage);
    DoorplateBatch batch = markers ? layoutCeilingMarkers(project, projectPath, t, selected.value())
                                   : layoutDoorplates(project, projectPath, t, selected.value());
    if (!reportBatch(command, batch, t.name))
        return Failed;
    if (!layout) {
        printError(command, layout.error());
        return Failed;
    }
    VerifyOptions options;
    options.reader = *codeReader;
    const int bad = verifyAndReport(command, batch.plates, options,
                                    markers ? QStringLiteral("switching node") : QStringLiteral("POI"));
    out() << "reading distances: " << options.camera.widthPx << "×" << options.camera.heightPx << " camera, "
          << options.camera.horizontalFovDeg
          << "° field of view; nearest: the code and its quiet zone fill the "
          << "image's height; farthest: " << options.camera.minPixelsPerModule << " px per module\n";
    if (bad > 0 && !parser.isSet(force)) {
        err() << "waymark " << command << ": " << bad << " of " << batch.plates.size()
              << " plate(s) failed; nothing written (--force writes them marked)\n";
        return Failed;
    }
    std::vector<const Doorplate*> printable;
    for (const Doorplate& plate : batch.plates)
        if (plate.printable())
            printable.push_back(&plate);
    if (printable.empty()) {
        err() << "waymark " << command << ": no plate can be printed; nothing written\n";
        return Failed;
    }
    const QString title = QStringLiteral("%1 – %2").arg(
        project.name, markers ? QStringLiteral("ceiling markers") : QStringLiteral("doorplates"));
    if (Status s = writeDoorplatePdf(parser.value(outFile), printable, layout.value(), *dots, title)) {
        printError(command, *s);
        return UsageOrIo;
    }
    out() << "wrote " << parser.value(outFile) << ": " << printable.size() << " plate(s) on "
          << layout.value().pageCount(int(printable.size())) << " " << toString(*paperSize).toUpper()
          << " page(s), " << layout.value().perPage << " to a page ("
          << (layout.value().landscape ? "landscape" : "portrait") << "), modules on a " << *dots
          << " dpi dot grid\n";
    return bad > 0 ? Failed : Success;
}

int runDoorplates(const QStringList& args) {
    return runPlateCommand(args, false);
}

} // namespace waymark::cli
