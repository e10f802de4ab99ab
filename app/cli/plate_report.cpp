#include "plate_report.h"

#include "cli.h"

namespace waymark::cli {

bool reportBatch(const char* command, const DoorplateBatch& batch, const QString& templateName) {
    for (const QString& w : batch.warnings)
        err() << "waymark " << command << ": warning: " << w << '\n';
    if (batch.errors.isEmpty())
        return true;
    err() << "waymark " << command << ": the template “" << templateName << "” does not fit the plate:\n";
    for (const QString& e : batch.errors)
        err() << "  " << e << '\n';
    return false;
}

int verifyAndReport(const char* command, std::vector<Doorplate>& plates, const VerifyOptions& options,
                    const QString& itemKind) {
    verifyPlates(plates, options);
    int bad = 0;
    for (const Doorplate& plate : plates) {
        for (const QString& w : plate.warnings)
            err() << "waymark " << command << ": warning: " << itemKind << " “" << plate.label << "”: " << w
                  << '\n';
        if (!plate.printable()) {
            ++bad;
            for (const QString& e : plate.errors)
                err() << "waymark " << command << ": " << itemKind << " “" << plate.label << "” ("
                      << plate.itemId << "): " << e << '\n';
            continue;
        }
        const bool passed = plate.verification.status == PlateVerification::Status::Passed;
        if (!passed)
            ++bad;
        out() << (passed ? "verified  " : "FAILED    ") << plate.label << ": " << plate.symbol.description
              << ", " << plate.codeMm.width() << " mm, " << describeReadingDistance(plate, options.camera)
              << "; " << plate.verification.message << '\n';
    }
    return bad;
}

QCommandLineOption dpiOption() {
    return QCommandLineOption(
        QStringLiteral("dpi"),
        QStringLiteral("The printer resolution whose dot grid the code's modules are drawn on "
                       "(default 600; PNG: the image's resolution)."),
        QStringLiteral("dpi"), QStringLiteral("600"));
}

std::optional<double> readDpi(const char* command, const QCommandLineParser& parser,
                              const QCommandLineOption& dpi) {
    bool ok = false;
    const double value = parser.value(dpi).toDouble(&ok);
    if (!ok || value < 72 || value > 4800) {
        err() << "waymark " << command << ": --dpi must be a number from 72 to 4800 (got '"
              << parser.value(dpi) << "')\n";
        return std::nullopt;
    }
    return value;
}

} // namespace waymark::cli
