// Test main for the floor stack widgets: a QApplication on the display ctest runs under (xvfb-run), with
// the OpenGL format VTK needs set before it. Listing the tests (gtest_discover_tests at build time)
// needs no display, so no application is made for that.
#include "widgets/floor_stack/vtk_gl_widget.h"

#include <QApplication>
#include <QSurfaceFormat>

#include <gtest/gtest.h>

#include <cstring>

int main(int argc, char** argv) {
    bool listing = false;
    for (int i = 1; i < argc; ++i)
        listing |= std::strcmp(argv[i], "--gtest_list_tests") == 0;
    ::testing::InitGoogleTest(&argc, argv);
    if (listing)
        return RUN_ALL_TESTS();
    QSurfaceFormat::setDefaultFormat(waymark::VtkGlWidget::defaultFormat());
    QApplication app(argc, argv);
    return RUN_ALL_TESTS();
}
