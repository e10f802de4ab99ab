#include "pose_editor.h"

#include <QDoubleSpinBox>
#include <QHBoxLayout>

#include <cmath>

namespace waymark {

namespace {
QDoubleSpinBox* spinBox(const QString& suffix, double range, int decimals, QWidget* parent) {
    auto* box = new QDoubleSpinBox(parent);
    box->setRange(-range, range);
    box->setDecimals(decimals);
    // Room for a value such as "-123.456°" and the arrows: a third field is never cut.
    box->setMinimumWidth(box->fontMetrics().horizontalAdvance(QStringLiteral("-123.456°")) + 30);
    box->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Fixed);
    box->setSuffix(suffix);
    box->setKeyboardTracking(false);
    box->setAccelerated(true);
    return box;
}
} // namespace

PoseEditor::PoseEditor(QWidget* parent)
    : QWidget(parent)
    , m_x(spinBox(QString(), 99999, 3, this))
    , m_y(spinBox(QString(), 99999, 3, this))
    , m_thetaDeg(spinBox(QStringLiteral("°"), 180, 1, this)) {
    m_x->setObjectName(QStringLiteral("x"));
    m_y->setObjectName(QStringLiteral("y"));
    m_thetaDeg->setObjectName(QStringLiteral("theta"));
    m_thetaDeg->setWrapping(true);
    m_x->setSingleStep(0.1);
    m_y->setSingleStep(0.1);
    m_thetaDeg->setSingleStep(5);
    auto* layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_x);
    layout->addWidget(m_y);
    layout->addWidget(m_thetaDeg);
    // Only the component the user changed is taken from its box: the others keep their full precision.
    connect(m_x, &QDoubleSpinBox::editingFinished, this, [this] {
        if (m_x->value() != m_x->valueFromText(m_x->textFromValue(m_pose.x))) {
            m_pose.x = m_x->value();
            Q_EMIT edited(m_pose);
        }
    });
    connect(m_y, &QDoubleSpinBox::editingFinished, this, [this] {
        if (m_y->value() != m_y->valueFromText(m_y->textFromValue(m_pose.y))) {
            m_pose.y = m_y->value();
            Q_EMIT edited(m_pose);
        }
    });
    connect(m_thetaDeg, &QDoubleSpinBox::editingFinished, this, [this] {
        const double shown =
            m_thetaDeg->valueFromText(m_thetaDeg->textFromValue(m_pose.theta * 180.0 / std::numbers::pi));
        if (m_thetaDeg->value() != shown) {
            m_pose.theta = normalizeAngle(m_thetaDeg->value() * std::numbers::pi / 180.0);
            Q_EMIT edited(m_pose);
        }
    });
}

void PoseEditor::setPose(const Pose2D& pose) {
    m_pose = pose;
    for (QDoubleSpinBox* box : {m_x, m_y, m_thetaDeg})
        box->blockSignals(true);
    m_x->setValue(pose.x);
    m_y->setValue(pose.y);
    m_thetaDeg->setValue(pose.theta * 180.0 / std::numbers::pi);
    for (QDoubleSpinBox* box : {m_x, m_y, m_thetaDeg})
        box->blockSignals(false);
}

Pose2D PoseEditor::pose() const {
    return m_pose;
}

} // namespace waymark
