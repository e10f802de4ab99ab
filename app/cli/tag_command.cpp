#include "cli.h"
#include "cli_support.h"
#include "commands.h"
#include "plate_report.h"

#include "io/doorplate_renderer.h"
#include "io/doorplate_sheet.h"

namespace waymark::cli {

int runTag(const QStringList& args) {
    QCommandLineParser parser;
    const QCommandLineOption outFile(QStringLiteral("out"),
                                     QStringLiteral("The file to write: .png, .svg or .pdf."),
                                     QStringLiteral("file"));
    const QCommandLineOption width(QStringLiteral("width-mm"),
                                   QStringLiteral("The printed width of the code, without its quiet zone."),
                                   QStringLiteral("mm"));
    const QCommandLineOption symbology(QStringLiteral("symbology"),
                                       QStringLiteral("datamatrix (default) or qr."),
                                       QStringLiteral("symbology"), QStringLiteral("datamatrix"));
    const QCommandLineOption size(
        QStringLiteral("size"),
        QStringLiteral("Data Matrix size: square (the smallest that fits, default), "
                       "rectangle, or a fixed size such as 24x24 or 16x48."),
        QStringLiteral("size"), QStringLiteral("square"));
    const QCommandLineOption level(QStringLiteral("ec"),
                                   QStringLiteral("QR error correction: L, M (default), Q or H."),
                                   QStringLiteral("level"), QStringLiteral("M"));
    const QCommandLineOption quiet(QStringLiteral("quiet-zone"),
                                   QStringLiteral("Quiet zone in modules, 2 to 10 (default 2)."),
                                   QStringLiteral("n"), QStringLiteral("2"));
    const QCommandLineOption force(QStringLiteral("force"),
                                   QStringLiteral("Write the file even when the code fails verification."));
    const QCommandLineOption dpi = dpiOption();
    parser.addOptions({outFile, width, symbology, size, level, quiet, dpi, force});
    parser.addPositionalArgument(QStringLiteral("text"), QStringLiteral("The text to encode (as UTF-8)."));
    if (auto code =
            parseArguments(parser, "tag",
                           QStringLiteral("Writes one Data Matrix or QR code at exact size with its quiet "
                                          "zone, after rendering it at 300 dpi and decoding it again; exit 1 "
                                          "if it does not read back."),
                           args, 1))
        return *code;
    if (!parser.isSet(outFile) || !parser.isSet(width)) {
        err() << "waymark tag: --out <file> and --width-mm <mm> are required\n";
        return UsageOrIo;
    }
    const QString path = parser.value(outFile);
    const QString suffix = path.section(QLatin1Char('.'), -1).toLower();
    if (suffix != QLatin1String("png") && suffix != QLatin1String("svg") && suffix != QLatin1String("pdf")) {
        err() << "waymark tag: --out must end in .png, .svg or .pdf\n";
        return UsageOrIo;
    }
    DoorplateTemplate t;
    bool ok = false;
    const double widthMm = parser.value(width).toDouble(&ok);
    if (!ok || widthMm < 5 || widthMm > 1000) {
        err() << "waymark tag: --width-mm must be a number from 5 to 1000\n";
        return UsageOrIo;
    }
    const auto s = symbologyFromString(parser.value(symbology));
    const auto dm = DataMatrixSize::fromString(parser.value(size));
    const auto ec = qrErrorCorrectionFromString(parser.value(level));
    t.quietZoneModules = parser.value(quiet).toInt(&ok);
    if (!s || *s == Symbology::Aruco || !dm || !ec || !ok || t.quietZoneModules < 2 ||
        t.quietZoneModules > 10) {
        err() << "waymark tag: bad --symbology, --size, --ec or --quiet-zone (see waymark tag --help)\n";
        return UsageOrIo;
    }
    const auto dots = readDpi("tag", parser, dpi);
    if (!dots)
        return UsageOrIo;
    t.symbology = *s;
    t.dataMatrixSize = *dm;
    t.qrErrorCorrection = *ec;

    std::vector<Doorplate> plates{layoutTag(parser.positionalArguments().first().toUtf8(), widthMm, t)};
    Doorplate& plate = plates.front();
    if (!plate.printable()) {
        err() << "waymark tag: " << plate.errors.join(QStringLiteral("; ")) << '\n';
        return Failed;
    }
    const int bad = verifyAndReport("tag", plates, VerifyOptions{}, QStringLiteral("tag"));
    if (bad > 0 && !parser.isSet(force)) {
        err() << "waymark tag: the code does not read back; nothing written (--force writes it anyway)\n";
        return Failed;
    }
    const Status written = suffix == QLatin1String("png")   ? writePlatePng(path, plate, *dots)
                           : suffix == QLatin1String("svg") ? writePlateSvg(path, plate, *dots)
                                                            : writePlatePdf(path, plate, *dots);
    if (written) {
        printError("tag", *written);
        return UsageOrIo;
    }
    out() << "wrote " << path << ": " << plate.symbol.description << ", " << widthMm << " mm wide, "
          << plate.sizeMm.width() << " × " << plate.sizeMm.height() << " mm with the quiet zone\n";
    return bad > 0 ? Failed : Success;
}

} // namespace waymark::cli
