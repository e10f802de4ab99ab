// The pressure plot a user checks before accepting floors.
#include "screenshot.h"

#include "widgets/floor_stack/pressure_plot.h"

#include "sim/pressure_simulator.h"

#include <QAreaSeries>
#include <QChart>
#include <QLineSeries>
#include <QTest>

#include <gtest/gtest.h>

using namespace waymark;

namespace {

int countLines(QChart* chart) {
    int n = 0;
    for (QAbstractSeries* s : chart->series())
        n += s->type() == QAbstractSeries::SeriesTypeLine;
    return n;
}

} // namespace

TEST(PressurePlot, ShowsRawSmoothedDeltaThresholdTransitionsAndFloors) {
    sim::PressureSimOptions o;
    o.seed = 4;
    const sim::SimulatedRun run = sim::simulateSteinmanHall(o);
    auto s = segmentPressure(run.log);
    ASSERT_TRUE(s);
    PressurePlot plot;
    plot.resize(1100, 700);
    plot.setData(run.log, s.value());
    plot.show();
    ASSERT_TRUE(QTest::qWaitForWindowExposed(&plot));

    int bands = 0;
    for (QAbstractSeries* series : plot.pressureChart()->series())
        bands += series->type() == QAbstractSeries::SeriesTypeArea;
    EXPECT_EQ(bands, 5); // five transitions
    // raw + smoothed + one line per floor visit (six floors, six visits).
    EXPECT_EQ(countLines(plot.pressureChart()), 2 + 6);
    // ΔP and its threshold.
    EXPECT_EQ(countLines(plot.deltaChart()), 2);
    const auto* threshold = static_cast<QLineSeries*>(plot.deltaChart()->series().back());
    EXPECT_NEAR(threshold->at(0).y(), s.value().threshold * 100, 1e-9);

    const QImage image = plot.grab().toImage();
    const QString path = test::saveScreenshot(image, QStringLiteral("pressure_plot_steinman.png"));
    EXPECT_GT(test::distinctColors(image), 30) << path.toStdString();
}

TEST(PressurePlot, ReducesLongLogsButKeepsTheirSpikes) {
    sim::PressureSimOptions o;
    o.rateHz = 10;
    const sim::SimulatedRun run = sim::simulateSteinmanHall(o);
    PressureSeries log = run.log;
    log.pressureHpa[log.size() / 3] += 5.0; // one wild sample
    auto s = segmentPressure(log);
    ASSERT_TRUE(s);
    PressurePlot plot;
    plot.setData(log, s.value());
    const QLineSeries* raw = nullptr;
    for (QAbstractSeries* series : plot.pressureChart()->series())
        if (series->name() == QStringLiteral("raw"))
            raw = static_cast<QLineSeries*>(series);
    ASSERT_TRUE(raw);
    EXPECT_LE(raw->count(), PressurePlot::kMaxPoints);
    double top = 0;
    for (const QPointF& p : raw->points())
        top = std::max(top, p.y());
    EXPECT_DOUBLE_EQ(top, *std::max_element(log.pressureHpa.begin(), log.pressureHpa.end()));
}
