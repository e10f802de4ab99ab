#include "pressure_plot.h"

#include <QAreaSeries>
#include <QChart>
#include <QChartView>
#include <QLegendMarker>
#include <QLineSeries>
#include <QPen>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

namespace waymark {

namespace {

const QColor kFloorColors[] = {QColor(31, 119, 180),  QColor(255, 127, 14),  QColor(44, 160, 44),
                               QColor(214, 39, 40),   QColor(148, 103, 189), QColor(140, 86, 75),
                               QColor(227, 119, 194), QColor(127, 127, 127)};

/// The points of y(t) reduced to the min and max of each bucket (in time order within the bucket).
QList<QPointF> reduced(const std::vector<double>& t, const std::vector<double>& y, double yScale) {
    QList<QPointF> points;
    const std::size_t n = t.size();
    const std::size_t buckets = PressurePlot::kMaxPoints / 2;
    if (n <= PressurePlot::kMaxPoints) {
        for (std::size_t i = 0; i < n; ++i)
            points.append(QPointF(t[i] / 60.0, y[i] * yScale));
        return points;
    }
    for (std::size_t b = 0; b < buckets; ++b) {
        const std::size_t from = b * n / buckets;
        const std::size_t to = std::max(from + 1, (b + 1) * n / buckets);
        std::size_t lo = from, hi = from;
        for (std::size_t i = from; i < to; ++i) {
            if (y[i] < y[lo])
                lo = i;
            if (y[i] > y[hi])
                hi = i;
        }
        const std::size_t first = std::min(lo, hi), second = std::max(lo, hi);
        points.append(QPointF(t[first] / 60.0, y[first] * yScale));
        if (second != first)
            points.append(QPointF(t[second] / 60.0, y[second] * yScale));
    }
    return points;
}

QLineSeries* line(const QString& name, const QList<QPointF>& points, const QPen& pen) {
    auto* s = new QLineSeries;
    s->setName(name);
    s->replace(points);
    s->setPen(pen);
    return s;
}

void attach(QChart* chart, QAbstractSeries* series, QValueAxis* x, QValueAxis* y) {
    chart->addSeries(series);
    series->attachAxis(x);
    series->attachAxis(y);
}

/// Shaded bands over the transitions, one legend entry for all.
void shadeTransitions(QChart* chart, const Segmentation& s, double lo, double hi, QValueAxis* x,
                      QValueAxis* y) {
    bool first = true;
    for (const Transition& t : s.transitions) {
        auto* upper = new QLineSeries;
        auto* lower = new QLineSeries;
        const double a = t.startS / 60.0, b = std::max(t.endS, t.startS + 1.0) / 60.0;
        upper->append(a, hi);
        upper->append(b, hi);
        lower->append(a, lo);
        lower->append(b, lo);
        auto* band = new QAreaSeries(upper, lower);
        upper->setParent(band); // an area series does not own its boundary lines
        lower->setParent(band);
        band->setName(QObject::tr("transitions"));
        band->setColor(QColor(255, 160, 0, 70));
        band->setBorderColor(QColor(255, 160, 0, 140));
        attach(chart, band, x, y);
        if (!first)
            for (QLegendMarker* m : chart->legend()->markers(band))
                m->setVisible(false);
        first = false;
    }
}

QChart* makeChart(const QString& title) {
    auto* chart = new QChart;
    chart->setTitle(title);
    chart->legend()->setAlignment(Qt::AlignBottom);
    chart->setMargins(QMargins(4, 4, 4, 4));
    return chart;
}

} // namespace

PressurePlot::PressurePlot(QWidget* parent)
    : QWidget(parent)
    , m_pressure(makeChart(tr("Pressure")))
    , m_delta(makeChart(tr("ΔP of the smoothed pressure, and the threshold (dashed)")))
    , m_pressureView(new QChartView(m_pressure, this))
    , m_deltaView(new QChartView(m_delta, this)) {
    m_pressureView->setRenderHint(QPainter::Antialiasing);
    m_deltaView->setRenderHint(QPainter::Antialiasing);
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    // Equal heights: the ΔP chart's axis titles and labels need as much room as the pressure's.
    layout->addWidget(m_pressureView, 1);
    layout->addWidget(m_deltaView, 1);
    m_delta->legend()->hide(); // its title says what is drawn: the legend would take the plot's height
}

QColor PressurePlot::floorColor(int order) {
    return kFloorColors[std::size_t(order) % std::size(kFloorColors)];
}

void PressurePlot::clear() {
    for (QChart* c : {m_pressure, m_delta}) {
        c->removeAllSeries();
        for (QAbstractAxis* a : c->axes()) {
            c->removeAxis(a); // gives the axis back to us
            delete a;
        }
    }
}

void PressurePlot::setData(const PressureSeries& series, const Segmentation& s) {
    clear();
    if (series.empty())
        return;
    const double minutes = series.timeS.back() / 60.0;

    // Pressure, smoothed pressure, floor means.
    auto* x = new QValueAxis;
    x->setTitleText(tr("time (min)"));
    x->setRange(0, std::max(minutes, 1e-3));
    auto* y = new QValueAxis;
    y->setTitleText(tr("hPa"));
    y->setTickCount(4);
    const auto [lo, hi] = std::minmax_element(series.pressureHpa.begin(), series.pressureHpa.end());
    const double pad = std::max(0.05, (*hi - *lo) * 0.05);
    y->setRange(*lo - pad, *hi + pad);
    m_pressure->addAxis(x, Qt::AlignBottom);
    m_pressure->addAxis(y, Qt::AlignLeft);
    shadeTransitions(m_pressure, s, *lo - pad, *hi + pad, x, y);
    attach(m_pressure,
           line(tr("raw"), reduced(series.timeS, series.pressureHpa, 1.0), QPen(QColor(150, 150, 150), 1)), x,
           y);
    const std::vector<double> signal = segmentationSignal(series, s);
    if (signal.size() == series.size())
        attach(m_pressure,
               line(s.smoothedHpa.empty() ? tr("fitted") : tr("smoothed"), reduced(series.timeS, signal, 1.0),
                    QPen(QColor(20, 20, 20), 1.5)),
               x, y);
    for (const DetectedFloor& f : s.floors) {
        const QColor color = kFloorColors[std::size_t(f.order) % std::size(kFloorColors)];
        for (const auto& [start, end] : f.spans) {
            auto* mean =
                line(QStringLiteral("floor %1 · %2 m").arg(f.order).arg(f.elevationM, 0, 'f', 1),
                     {QPointF(start / 60.0, f.meanHpa), QPointF(end / 60.0, f.meanHpa)}, QPen(color, 4));
            attach(m_pressure, mean, x, y);
            // The floors' colours are explained by the import table; one legend entry each would be
            // cut to "floor 0 · 0.0…" in a dialog of ordinary width.
            for (QLegendMarker* m : m_pressure->legend()->markers(mean))
                m->setVisible(false);
        }
    }

    // ΔP in Pa per sample, and its threshold.
    auto* dx = new QValueAxis;
    dx->setTitleText(tr("time (min)"));
    dx->setRange(0, std::max(minutes, 1e-3));
    auto* dy = new QValueAxis;
    dy->setTitleText(tr("Pa per sample"));
    dy->setTickCount(4);
    const std::vector<double> delta = signalChanges(signal);
    double top = s.threshold * 100 * 3;
    for (double d : delta)
        top = std::max(top, d * 100);
    dy->setRange(0, top * 1.05);
    m_delta->addAxis(dx, Qt::AlignBottom);
    m_delta->addAxis(dy, Qt::AlignLeft);
    shadeTransitions(m_delta, s, 0, top * 1.05, dx, dy);
    if (delta.size() == series.size())
        attach(m_delta, line(tr("ΔP"), reduced(series.timeS, delta, 100.0), QPen(QColor(31, 119, 180), 1)),
               dx, dy);
    QPen dashed(QColor(214, 39, 40), 1.5, Qt::DashLine);
    attach(m_delta,
           line(tr("threshold (%1, k = %2)").arg(toString(s.parameters.method)).arg(s.k),
                {QPointF(0, s.threshold * 100), QPointF(minutes, s.threshold * 100)}, dashed),
           dx, dy);
}

} // namespace waymark
