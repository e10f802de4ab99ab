// Test main for widget tests: a real QApplication on the X server ctest runs under (Xvfb in CI, see
// scripts/test); without a display (listing the tests, say) the offscreen platform, which is enough for
// widgets that draw with QPainter only. Settings and data folders are QStandardPaths' test locations,
// so tests never touch a user's configuration.
#include <QApplication>
#include <QSettings>
#include <QStandardPaths>
#include <QSurfaceFormat>

#include "widgets/floor_stack/vtk_gl_widget.h"

#include <gtest/gtest.h>

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QStandardPaths::setTestModeEnabled(true);
    QSurfaceFormat::setDefaultFormat(waymark::VtkGlWidget::defaultFormat()); // as the app: VTK's floor stack
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("WaymarkTests"));
    QApplication::setApplicationName(QStringLiteral("WaymarkTests"));
    // Every window a test opens listens for the live link on a port of its own.
    QSettings().setValue(QStringLiteral("live/linkPort"), 0);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
