// Test main for widget tests: a QApplication on the display ctest runs under (Xvfb in CI, see
// scripts/test). Without a display (listing the tests at build time, say) it uses the offscreen
// platform, which is enough for widgets that draw with QPainter only.
#include <QApplication>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
