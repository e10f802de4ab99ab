#pragma once

#include "model/floor_segmentation.h"
#include "model/pressure_series.h"

#include <QWidget>

class QChart;
class QColor;
class QChartView;

namespace waymark {

/// The picture a user checks before accepting floors from a pressure log: on top the raw and the
/// smoothed pressure with each floor's mean over its visits, below ΔP with its threshold; detected
/// transitions shaded in both. Time in minutes from the log's start. Long logs are reduced to the
/// minimum and maximum of each of a few thousand buckets, so every spike stays visible.
class PressurePlot : public QWidget {
    Q_OBJECT

public:
    explicit PressurePlot(QWidget* parent = nullptr);

    void setData(const PressureSeries& series, const Segmentation& segmentation);
    void clear();

    QChart* pressureChart() const { return m_pressure; }
    QChart* deltaChart() const { return m_delta; }

    /// Points per line after reduction.
    static constexpr int kMaxPoints = 4000;
    /// The colour floor `order` is drawn in (the import dialog's table uses it too).
    static QColor floorColor(int order);

private:
    QChart* m_pressure;
    QChart* m_delta;
    QChartView* m_pressureView;
    QChartView* m_deltaView;
};

} // namespace waymark
