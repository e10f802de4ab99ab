#include "cli.h"
#include "cli_support.h"
#include "commands.h"

#include "io/code_detector.h"
#include "model/doorplate_template.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <opencv2/core.hpp>

namespace waymark::cli {

namespace {

QJsonArray cornersToJson(const CodeCorners& corners) {
    QJsonArray a;
    for (const Eigen::Vector2d& p : corners)
        a.append(QJsonArray{p.x(), p.y()});
    return a;
}

} // namespace

int runDecode(const QStringList& args) {
    QCommandLineParser parser;
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("Print the result as JSON."));
    const QCommandLineOption dictionary(QStringLiteral("dictionary"),
                                        QStringLiteral("The ArUco dictionary of markers to look for (default "
                                                       "4x4_50; 'none' for no markers)."),
                                        QStringLiteral("name"), QStringLiteral("4x4_50"));
    parser.addOptions({json, dictionary});
    parser.addPositionalArgument(QStringLiteral("image"), QStringLiteral("PNG or JPEG images."),
                                 QStringLiteral("<image>..."));
    if (auto code = parseArguments(
            parser, "decode",
            QStringLiteral(
                "Prints every Data Matrix, QR code and ArUco marker in each image: its text (or "
                "marker id), its symbology and its four corners refined to sub-pixel accuracy "
                "(top-left, top-right, bottom-right, bottom-left of the symbol as printed, in image "
                "pixels with pixel centres at whole numbers). Exit 1 when an image shows no code."),
            args, -1))
        return *code;
    const QStringList images = parser.positionalArguments();
    if (images.isEmpty()) {
        err() << "waymark decode: name at least one image\n";
        return UsageOrIo;
    }
    DetectorOptions options;
    options.prefilter = false; // a photograph: search everywhere, and try harder
    options.retryHarder = true;
    options.arucoDictionary =
        parser.value(dictionary) == QLatin1String("none") ? QString() : parser.value(dictionary);
    if (!options.arucoDictionary.isEmpty() && !findArucoDictionary(options.arucoDictionary)) {
        err() << "waymark decode: unknown ArUco dictionary " << options.arucoDictionary << '\n';
        return UsageOrIo;
    }
    const CodeDetector detector(options);

    int exitCode = Success;
    QJsonArray results;
    for (const QString& path : images) {
        QString problem;
        const cv::Mat grey = readGreyImage(path, problem);
        if (grey.empty()) {
            err() << "waymark decode: " << path << ": " << problem << '\n';
            exitCode = UsageOrIo;
            continue;
        }
        const std::vector<DetectedCode> codes = detector.detect(grey);
        if (codes.empty() && exitCode == Success)
            exitCode = Failed;
        QJsonArray found;
        for (const DetectedCode& c : codes) {
            QJsonObject o{{QStringLiteral("symbology"), toString(c.symbology)},
                          {QStringLiteral("corners"), cornersToJson(c.corners)},
                          {QStringLiteral("decoder_corners"), cornersToJson(c.decoderCorners)},
                          {QStringLiteral("refined"), c.refined}};
            if (c.symbology == CodeSymbology::Aruco)
                o.insert(QStringLiteral("id"), c.markerId);
            else
                o.insert(QStringLiteral("text"), QString::fromUtf8(c.text));
            found.append(o);
            if (!parser.isSet(json)) {
                out() << path << ": " << toString(c.symbology) << ' '
                      << (c.symbology == CodeSymbology::Aruco
                              ? QStringLiteral("id %1").arg(c.markerId)
                              : QString::fromUtf8(c.text).replace(QLatin1String("\r\n"),
                                                                  QLatin1String(" | ")))
                      << '\n';
                out() << "  corners";
                for (const Eigen::Vector2d& p : c.corners)
                    out() << QStringLiteral(" (%1, %2)").arg(p.x(), 0, 'f', 2).arg(p.y(), 0, 'f', 2);
                out() << (c.refined ? "" : " (not refined: weak edges)") << '\n';
            }
        }
        if (!parser.isSet(json) && codes.empty())
            out() << path << ": no code found\n";
        results.append(QJsonObject{{QStringLiteral("file"), path},
                                   {QStringLiteral("width"), grey.cols},
                                   {QStringLiteral("height"), grey.rows},
                                   {QStringLiteral("codes"), found}});
    }
    if (parser.isSet(json))
        out() << QJsonDocument(QJsonObject{{QStringLiteral("images"), results}})
                     .toJson(QJsonDocument::Indented);
    out().flush();
    return exitCode;
}

} // namespace waymark::cli
