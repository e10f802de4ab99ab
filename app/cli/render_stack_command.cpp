#include "cli.h"
#include "cli_support.h"
#include "commands.h"
#include "private_x_server.h"

#include "widgets/floor_stack/stack_image.h"

#include <QRegularExpression>
#include <QSaveFile>

namespace waymark::cli {

namespace {
constexpr const char* kCommand = "render-stack";
}

int runRenderStack(const QStringList& args) {
    QCommandLineParser parser;
    const QCommandLineOption outFile(QStringLiteral("out"), QStringLiteral("The PNG to write."),
                                     QStringLiteral("file"));
    const QCommandLineOption size(QStringLiteral("size"), QStringLiteral("Image size (default 1600x1000)."),
                                  QStringLiteral("WxH"), QStringLiteral("1600x1000"));
    const QCommandLineOption camera(QStringLiteral("camera"), QStringLiteral("iso (default), side or top."),
                                    QStringLiteral("preset"), QStringLiteral("iso"));
    const QCommandLineOption exaggeration(
        QStringLiteral("exaggeration"),
        QStringLiteral("Vertical scale: 1 is true scale; auto (the default) makes "
                       "the stack about a third as tall as it is wide."),
        QStringLiteral("factor"), QStringLiteral("auto"));
    const QCommandLineOption opacity(QStringLiteral("opacity"),
                                     QStringLiteral("Opacity of the map planes, 0–1 (default 1)."),
                                     QStringLiteral("alpha"), QStringLiteral("1"));
    const QCommandLineOption noLabels(QStringLiteral("no-labels"), QStringLiteral("Leave out the names."));
    const QCommandLineOption showUnknown(
        QStringLiteral("show-unknown"),
        QStringLiteral("Draw unknown cells (grey) instead of leaving them clear."));
    parser.addOptions({outFile, size, camera, exaggeration, opacity, noLabels, showUnknown});
    parser.addPositionalArgument(QStringLiteral("project"),
                                 QStringLiteral("A Waymark project file (.waymark)."));
    if (auto code = parseArguments(
            parser, kCommand,
            QStringLiteral(
                "Renders the project's floor stack — each floor's maps as planes at the floor's "
                "elevation, POIs, switching nodes and connectors — to a PNG with VTK, offscreen. With "
                "no X display it starts a private Xvfb for the render."),
            args, 1))
        return *code;
    if (!parser.isSet(outFile)) {
        err() << "waymark render-stack: --out <file.png> is required\n";
        return UsageOrIo;
    }
    StackImageOptions options;
    const auto m = QRegularExpression(QStringLiteral("^(\\d+)x(\\d+)$")).match(parser.value(size));
    if (!m.hasMatch()) {
        err() << "waymark render-stack: --size takes WxH, e.g. 1600x1000, not '" << parser.value(size)
              << "'\n";
        return UsageOrIo;
    }
    options.size = QSize(m.captured(1).toInt(), m.captured(2).toInt());
    const auto preset = cameraPresetFromString(parser.value(camera));
    if (!preset) {
        err() << "waymark render-stack: unknown camera '" << parser.value(camera) << "' (iso, side, top)\n";
        return UsageOrIo;
    }
    options.camera = *preset;
    bool ok = parser.value(exaggeration) == QLatin1String("auto");
    if (!ok)
        options.scene.exaggeration = parser.value(exaggeration).toDouble(&ok);
    bool ok2 = false;
    options.scene.mapOpacity = parser.value(opacity).toDouble(&ok2);
    if (!ok || !(options.scene.exaggeration > 0) || options.scene.exaggeration > 100 || !ok2 ||
        !(options.scene.mapOpacity >= 0 && options.scene.mapOpacity <= 1)) {
        err() << "waymark render-stack: --exaggeration takes auto or a number in (0, 100], --opacity one in "
                 "[0, 1]\n";
        return UsageOrIo;
    }
    options.scene.labels = !parser.isSet(noLabels);
    options.scene.unknownTransparent = !parser.isSet(showUnknown);

    int exitCode = Success;
    auto loaded = loadProject(kCommand, parser.positionalArguments().first(), exitCode);
    if (!loaded)
        return exitCode;
    for (const Error& e : loaded->mapErrors) {
        printError(kCommand, e);
        exitCode = Failed;
    }

    if (parser.value(exaggeration) == QLatin1String("auto"))
        options.scene.exaggeration = StackLayout::autoExaggeration(loaded->project);

    std::unique_ptr<PrivateXServer> xserver;
    if (!xDisplayAvailable()) {
        QString error;
        xserver = PrivateXServer::start(&error);
        if (!xserver) {
            err() << "waymark render-stack: " << error << '\n';
            return UsageOrIo;
        }
        err() << "waymark render-stack: no X display; started a private Xvfb on " << xserver->display()
              << '\n';
        err().flush();
    }
    auto image = renderFloorStackImage(loaded->project, options);
    if (!image) {
        printError(kCommand, image.error());
        return UsageOrIo;
    }
    QSaveFile file(parser.value(outFile));
    if (!file.open(QIODevice::WriteOnly) || !image.value().save(&file, "PNG") || !file.commit()) {
        err() << "waymark render-stack: cannot write " << parser.value(outFile) << '\n';
        return UsageOrIo;
    }
    out() << "wrote " << parser.value(outFile) << " (" << options.size.width() << "x" << options.size.height()
          << ", " << loaded->project.floors.size() << " floor(s), " << loaded->project.maps.size()
          << " map(s))\n";
    return exitCode;
}

} // namespace waymark::cli
