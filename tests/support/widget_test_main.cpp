// Test main for widget tests: a real QApplication on the X server (Xvfb in CI), settings and data
// folders in QStandardPaths' test locations so tests never touch a user's configuration.
#include <QApplication>
#include <QStandardPaths>

#include <gtest/gtest.h>

#include <cstdio>

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        std::fputs("widget tests need a display: run them under xvfb-run -a (as scripts/test does)\n",
                   stderr);
        return 1;
    }
    QStandardPaths::setTestModeEnabled(true);
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("WaymarkTests"));
    QApplication::setApplicationName(QStringLiteral("WaymarkTests"));
    ::testing::InitGoogleTest(&argc, argv);
    return RUN_ALL_TESTS();
}
