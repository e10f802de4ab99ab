// Headless rendering of the floor stack (what `waymark render-stack` writes), under Xvfb.
#include "screenshot.h"

#include "widgets/floor_stack/stack_image.h"

#include "io/project_file.h"

#include "support/test_files.h"

#include <gtest/gtest.h>

using namespace waymark;

TEST(StackImage, RendersTheDemoHospitalFromEachPreset) {
    ASSERT_TRUE(xDisplayAvailable()) << "run under xvfb-run";
    const QString path = test::sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark"));
    auto p = readProjectFile(path);
    ASSERT_TRUE(p);
    Project project = std::move(p).value();
    ASSERT_TRUE(loadProjectMaps(project, path).empty());
    for (CameraPreset preset : {CameraPreset::Isometric, CameraPreset::Side, CameraPreset::Top}) {
        StackImageOptions o;
        o.size = QSize(900, 600);
        o.camera = preset;
        o.scene.exaggeration = StackLayout::autoExaggeration(project);
        o.scene.unknownTransparent = true;
        auto image = renderFloorStackImage(project, o);
        ASSERT_TRUE(image) << image.error().toString().toStdString();
        EXPECT_EQ(image.value().size(), QSize(900, 600));
        const QString shot =
            test::saveScreenshot(image.value(), QStringLiteral("stack_image_%1.png").arg(toString(preset)));
        EXPECT_GT(test::distinctColors(image.value()), 50) << shot.toStdString();
        EXPECT_LT(test::blackShare(image.value()), 0.2) << shot.toStdString();
    }
    StackImageOptions tiny;
    tiny.size = QSize(4, 4);
    EXPECT_FALSE(renderFloorStackImage(project, tiny));
}
