#pragma once

#include "model/geometry.h"

#include <QWidget>

class QDoubleSpinBox;

namespace waymark {

/// x and y in metres and a heading in degrees; emits `edited` when the user finishes changing one.
class PoseEditor : public QWidget {
    Q_OBJECT

public:
    explicit PoseEditor(QWidget* parent = nullptr);

    void setPose(const Pose2D& pose);
    Pose2D pose() const;

Q_SIGNALS:
    void edited(const waymark::Pose2D& pose);

private:
    QDoubleSpinBox* m_x;
    QDoubleSpinBox* m_y;
    QDoubleSpinBox* m_thetaDeg;
    Pose2D m_pose;
};

} // namespace waymark
