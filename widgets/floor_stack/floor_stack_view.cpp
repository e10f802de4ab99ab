#include "floor_stack_view.h"

#include "vtk_gl_widget.h"

#include "model/document.h"

#include <QCheckBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QSlider>
#include <QToolButton>
#include <QVBoxLayout>

#include <vtkCellPicker.h>
#include <vtkRenderer.h>

#include <cmath>

namespace waymark {

namespace {

// The slider is logarithmic: position p in 0..100 -> factor 50^(p/100), 1 (true scale) to 50.
constexpr double kMaxExaggeration = 50.0;

int sliderFor(double factor) {
    return int(std::lround(100.0 * std::log(std::clamp(factor, 1.0, kMaxExaggeration)) /
                           std::log(kMaxExaggeration)));
}

double factorFor(int position) {
    return std::pow(kMaxExaggeration, position / 100.0);
}

} // namespace

FloorStackView::FloorStackView(Document* document, QWidget* parent)
    : QWidget(parent)
    , m_document(document)
    , m_gl(new VtkGlWidget(this)) {
    m_gl->renderer()->SetBackground(0.97, 0.97, 0.98);
    m_gl->renderer()->SetBackground2(0.80, 0.85, 0.91);
    m_gl->renderer()->GradientBackgroundOn();
    m_scene = std::make_unique<FloorStackScene>(m_gl->renderer());

    auto* bar = new QHBoxLayout;
    bar->setContentsMargins(4, 4, 4, 0);
    for (CameraPreset preset : {CameraPreset::Isometric, CameraPreset::Side, CameraPreset::Top}) {
        auto* button = new QToolButton(this);
        button->setText(preset == CameraPreset::Isometric ? tr("Iso")
                        : preset == CameraPreset::Side    ? tr("Side")
                                                          : tr("Top"));
        button->setObjectName(QStringLiteral("camera-") + toString(preset));
        button->setToolTip(tr("Look at the whole stack from this side"));
        connect(button, &QToolButton::clicked, this, [this, preset] { setCamera(preset); });
        bar->addWidget(button);
    }
    bar->addSpacing(12);
    bar->addWidget(new QLabel(tr("Vertical scale"), this));
    m_exaggeration = new QSlider(Qt::Horizontal, this);
    m_exaggeration->setRange(0, 100);
    m_exaggeration->setToolTip(tr("1 is true scale"));
    m_exaggeration->setMaximumWidth(160);
    bar->addWidget(m_exaggeration);
    m_exaggerationLabel = new QLabel(this);
    m_exaggerationLabel->setMinimumWidth(44);
    bar->addWidget(m_exaggerationLabel);
    auto* trueScale = new QToolButton(this);
    trueScale->setText(tr("1:1"));
    trueScale->setToolTip(tr("True scale"));
    connect(trueScale, &QToolButton::clicked, this, [this] { setExaggeration(1.0); });
    bar->addWidget(trueScale);
    bar->addSpacing(12);
    bar->addWidget(new QLabel(tr("Opacity"), this));
    m_opacity = new QSlider(Qt::Horizontal, this);
    m_opacity->setRange(10, 100);
    m_opacity->setValue(100);
    m_opacity->setMaximumWidth(100);
    bar->addWidget(m_opacity);
    m_unknownClear = new QCheckBox(tr("Hide unknown"), this);
    m_unknownClear->setChecked(true);
    bar->addWidget(m_unknownClear);
    m_labels = new QCheckBox(tr("Labels"), this);
    m_labels->setChecked(true);
    bar->addWidget(m_labels);
    bar->addStretch(1);

    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    layout->addLayout(bar);
    layout->addWidget(m_gl, 1);

    m_exaggeration->setValue(sliderFor(StackLayout::autoExaggeration(document->project())));
    applyOptions();
    m_scene->applyCamera(m_camera);

    connect(m_exaggeration, &QSlider::valueChanged, this, [this] { applyOptions(); });
    connect(m_opacity, &QSlider::valueChanged, this, [this] { applyOptions(); });
    connect(m_unknownClear, &QCheckBox::toggled, this, [this] { applyOptions(); });
    connect(m_labels, &QCheckBox::toggled, this, [this] { applyOptions(); });
    connect(document, &Document::changed, this, [this](const Change& change) {
        m_scene->apply(m_document->project(), change);
        m_gl->requestRender();
    });
    connect(m_gl, &VtkGlWidget::interactingChanged, this, [this](bool on) { m_scene->setInteracting(on); });
    connect(m_gl, &VtkGlWidget::clicked, this, [this](int x, int y) {
        const QString id = poiAt(x, y);
        if (!id.isEmpty())
            Q_EMIT poiPicked(id);
    });
}

FloorStackView::~FloorStackView() = default;

void FloorStackView::applyOptions() {
    FloorStackOptions o = m_scene->options();
    o.exaggeration = factorFor(m_exaggeration->value());
    o.mapOpacity = m_opacity->value() / 100.0;
    o.unknownTransparent = m_unknownClear->isChecked();
    o.labels = m_labels->isChecked();
    m_exaggerationLabel->setText(
        QStringLiteral("×%1").arg(o.exaggeration, 0, 'f', o.exaggeration < 10 ? 1 : 0));
    m_scene->setOptions(m_document->project(), o);
    m_gl->requestRender();
}

void FloorStackView::setRoute(std::vector<StackRouteLeg> route) {
    m_scene->setRoute(m_document->project(), std::move(route));
    m_gl->requestRender();
}

void FloorStackView::setRobots(std::vector<StackRobot> robots) {
    m_scene->setRobots(std::move(robots));
    m_gl->requestRender();
}

void FloorStackView::setQuantityLayer(const QString& mapId, const QuantityGrid* grid, MapQuantity quantity) {
    m_scene->setQuantityLayer(mapId, grid, quantity);
    m_gl->requestRender();
}

void FloorStackView::setSelectedPoi(const QString& poiId) {
    m_scene->setSelectedPoi(m_document->project(), poiId);
    m_gl->requestRender();
}

void FloorStackView::setCamera(CameraPreset preset) {
    m_camera = preset;
    m_scene->applyCamera(preset);
    m_gl->requestRender();
}

void FloorStackView::setExaggeration(double factor) {
    m_exaggeration->setValue(sliderFor(factor));
}

double FloorStackView::exaggeration() const {
    return m_scene->options().exaggeration;
}

QString FloorStackView::poiAt(int x, int y) const {
    // Ray casting against the pins' geometry (no render needed); map planes are not pickable.
    auto picker = vtkSmartPointer<vtkCellPicker>::New();
    picker->SetTolerance(0.004);
    if (!picker->Pick(x, y, 0, m_gl->renderer()))
        return {};
    return m_scene->poiForPick(picker->GetViewProp(), picker->GetCellId());
}

} // namespace waymark
