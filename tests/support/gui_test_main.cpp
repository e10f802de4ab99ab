// Test main for the model, io and command-line tests: a QGuiApplication on the offscreen platform,
// so QFont and QPainter work with no display, as they must for `waymark export` in CI.
#include <QGuiApplication>

#include <gtest/gtest.h>

int main(int argc, char** argv) {
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QGuiApplication app(argc, argv);
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
