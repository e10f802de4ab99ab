// The map view's scale bar (issue 14, "the scale bar's “10 m” wraps"): at every zoom from 200 m down to
// 50 cm, in the window sizes facility PCs have and with large system fonts, the label stays inside its box.
// The label's extent is measured by the font's own metrics and by the pixels painted beside the box.
#include "widgets/map_editor/map_scene.h"
#include "widgets/map_editor/map_view.h"
#include "widgets/map_editor/scale_bar.h"

#include <QFontMetricsF>
#include <QTest>

#include <gtest/gtest.h>

#include <set>

using namespace waymark;

namespace {

/// Dark pixels (text, the bar) in a region of the grab: the map under it is a free (white) room.
int darkPixels(const QImage& image, const QRect& region) {
    int dark = 0;
    const QRect r = region & image.rect();
    for (int y = r.top(); y <= r.bottom(); ++y)
        for (int x = r.left(); x <= r.right(); ++x)
            dark += qGray(image.pixel(x, y)) < 128;
    return dark;
}

class ScaleBarTest : public ::testing::TestWithParam<std::tuple<QSize, int>> {
protected:
    void SetUp() override { applicationFont = QApplication::font(); }
    void TearDown() override { QApplication::setFont(applicationFont); }
    QFont applicationFont;
};

} // namespace

TEST_P(ScaleBarTest, TheLabelFitsItsBoxAtEveryZoom) {
    const auto [size, pointSize] = GetParam();
    if (pointSize > 0) {
        QFont font = applicationFont;
        font.setPointSize(pointSize);
        QApplication::setFont(font);
    }
    // 500 m × 500 m at 0.1 m a cell: fitted, the bar reads 100 m or more; at the closest zoom, centimetres.
    auto grid = std::make_shared<OccupancyGrid>(5000, 5000, 0.1, Pose2D{}, OccupancyGrid::Free);
    Project project;
    project.maps = {
        LocalMap{QStringLiteral("site"), QStringLiteral("Site"), {}, QStringLiteral("site.yaml"), grid, {}}};
    Document document(std::move(project), QString());
    SelectionModel selection;
    selection.setDocument(&document);
    MapScene scene(&document, &selection, QStringLiteral("site"));
    MapView view;
    view.setBackgroundBrush(Qt::white); // around the map too, so that any dark pixel is the bar's
    view.resize(size);
    view.setMapScene(&scene);
    view.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&view));
    view.centerOnMapPoint({250, 250});

    std::set<QString> labels;
    for (int step = 0; step < 40; ++step) {
        QApplication::processEvents();
        const ScaleBar bar = view.scaleBar();
        const std::string where = bar.label.toStdString() + " at " + std::to_string(view.pixelsPerCell()) +
                                  " px/cell, font " + std::to_string(pointSize);
        labels.insert(bar.label);
        const QFontMetricsF metrics(view.font());
        EXPECT_EQ(bar.font, view.font()) << "the label follows the user's font";
        const QRectF ink = metrics.boundingRect(bar.label).translated(bar.labelBaseline);
        const QRectF line = metrics.boundingRect(QStringLiteral("Åg")).translated(bar.labelBaseline);
        EXPECT_TRUE(bar.box.contains(ink)) << where;
        EXPECT_TRUE(bar.box.contains(line)) << where << ": accents and descenders";
        EXPECT_GE(bar.bar.length(), 20.0) << where;
        EXPECT_TRUE(bar.box.contains(bar.bar.p1()) && bar.box.contains(bar.bar.p2())) << where;
        EXPECT_LE(bar.box.right(), view.viewport()->width()) << where;
        // Nothing of the label is painted outside its box.
        const QImage image = view.viewport()->grab().toImage();
        const QRect box = bar.box.toAlignedRect();
        EXPECT_GT(darkPixels(image, box), 0) << where;
        EXPECT_EQ(darkPixels(image, QRect(box.right() + 2, box.top() - 30, 60, box.height() + 60)), 0)
            << where;
        EXPECT_EQ(darkPixels(image, QRect(box.left(), box.top() - 30, box.width(), 28)), 0) << where;
        if (view.pixelsPerCell() >= MapView::kMaxPixelsPerCell)
            break;
        view.zoomBy(1.37, view.viewport()->rect().center());
    }
    for (const char* expected : {"100 m", "10 m", "1 m"})
        EXPECT_TRUE(labels.count(QString::fromLatin1(expected))) << expected;
    EXPECT_TRUE(labels.count(QStringLiteral("20 cm")) || labels.count(QStringLiteral("50 cm")));
}

INSTANTIATE_TEST_SUITE_P(ScreensAndFonts, ScaleBarTest,
                         ::testing::Combine(::testing::Values(QSize(1366, 768), QSize(1920, 1080),
                                                              QSize(700, 500)),
                                            ::testing::Values(0, 14, 16)),
                         [](const auto& info) {
                             const QSize s = std::get<0>(info.param);
                             return std::to_string(s.width()) + "x" + std::to_string(s.height()) + "_font" +
                                    std::to_string(std::get<1>(info.param));
                         });
