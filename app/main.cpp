#include "cli/cli.h"
#include "gui/gui_main.h"

#include <QDir>
#include <QFile>
#include <QGuiApplication>

#include <unistd.h>

#include <cstdio>
#include <exception>

int main(int argc, char** argv) {
    QStringList arguments;
    for (int i = 0; i < argc; ++i)
        arguments << QString::fromLocal8Bit(argv[i]);

    if (waymark::cli::wantsCommandLine(arguments)) {
        // Commands never need a display: fonts and painting work on the offscreen platform.
        qputenv("QT_QPA_PLATFORM", "offscreen");
        if (qEnvironmentVariableIsEmpty("XDG_RUNTIME_DIR")) {
            // What Qt would pick itself, minus the warning on every run in CI shells.
            const QString dir = QDir::tempPath() + QStringLiteral("/runtime-%1").arg(getuid());
            QDir().mkpath(dir);
            QFile::setPermissions(dir, QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
            qputenv("XDG_RUNTIME_DIR", dir.toLocal8Bit());
        }
        QGuiApplication app(argc, argv);
        QGuiApplication::setApplicationName(QStringLiteral("Waymark"));
        try {
            return waymark::cli::run(arguments);
        } catch (const std::bad_alloc&) {
            std::fputs("waymark: out of memory (is the input far larger than expected?)\n", stderr);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "waymark: internal error: %s\n", e.what());
        }
        return waymark::cli::UsageOrIo;
    }
    return waymark::runGui(argc, argv);
}
