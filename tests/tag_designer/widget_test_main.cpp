// Test main for the designer's widget tests: a QApplication on the X server ctest runs under (xvfb-run);
// without a display, Qt's offscreen platform (the designer needs no OpenGL).
#include <QApplication>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
