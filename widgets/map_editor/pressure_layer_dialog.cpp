#include "pressure_layer_dialog.h"

#include "map_scene.h"

#include "io/pressure_log.h"
#include "io/pressure_trajectory.h"
#include "model/floor_segmentation.h"
#include "model/pressure_drift.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSlider>

namespace waymark {

namespace {

QLineEdit* fileRow(QFormLayout* form, const QString& label, const QString& filter, QWidget* parent) {
    auto* row = new QHBoxLayout;
    auto* edit = new QLineEdit(parent);
    auto* browse = new QPushButton(QObject::tr("Browse…"), parent);
    QObject::connect(browse, &QPushButton::clicked, parent, [edit, parent, label, filter] {
        const QString path = QFileDialog::getOpenFileName(parent, label, edit->text(), filter);
        if (!path.isEmpty())
            edit->setText(path);
    });
    row->addWidget(edit, 1);
    row->addWidget(browse);
    form->addRow(label, row);
    return edit;
}

} // namespace

PressureLayerDialog::PressureLayerDialog(MapScene* scene, QWidget* parent)
    : QDialog(parent)
    , m_scene(scene) {
    setWindowTitle(tr("Pressure Map"));
    auto* form = new QFormLayout;
    m_log = fileRow(form, tr("Pressure log"), tr("Pressure logs (*.csv *.txt);;All files (*)"), this);
    m_trajectory =
        fileRow(form, tr("Robot's path (TUM)"), tr("Trajectories (*.txt *.tum);;All files (*)"), this);
    m_reference = fileRow(form, tr("Reference barometer (optional)"),
                          tr("Pressure logs (*.csv *.txt);;All files (*)"), this);
    m_quantity = new QComboBox(this);
    m_quantity->addItem(tr("Pressure"), int(MapQuantity::Pressure));
    m_quantity->addItem(tr("Temperature"), int(MapQuantity::Temperature));
    form->addRow(tr("Quantity"), m_quantity);
    m_opacity = new QSlider(Qt::Horizontal, this);
    m_opacity->setRange(0, 100);
    m_opacity->setValue(80);
    form->addRow(tr("Opacity"), m_opacity);
    connect(m_opacity, &QSlider::valueChanged, this,
            [this](int value) { m_scene->setQuantityLayerOpacity(value / 100.0); });
    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Close, this);
    QPushButton* show = buttons->addButton(tr("Show on the map"), QDialogButtonBox::ApplyRole);
    connect(show, &QPushButton::clicked, this, [this] {
        load(m_log->text(), m_trajectory->text(), m_reference->text(),
             MapQuantity(m_quantity->currentData().toInt()));
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_status);
    layout->addWidget(buttons);
}

Status PressureLayerDialog::load(const QString& logPath, const QString& trajectoryPath,
                                 const QString& referencePath, MapQuantity quantity) {
    auto fail = [this](const Error& e) -> Status {
        m_status->setText(e.toString());
        return e;
    };
    auto log = readPressureLog(logPath);
    if (!log)
        return fail(log.error());
    PressureSeries series = log.value().series;
    if (!referencePath.isEmpty()) {
        auto reference = readPressureLog(referencePath);
        if (!reference)
            return fail(reference.error());
        auto corrected = correctDrift(series, reference.value().series);
        if (!corrected)
            return fail(corrected.error());
        series = std::move(corrected.value().corrected);
    }
    auto path = readPressureTrajectory(trajectoryPath);
    if (!path)
        return fail(path.error());
    auto segmentation = segmentPressure(series);
    if (!segmentation) {
        Error e = segmentation.error();
        e.file = logPath;
        return fail(e);
    }
    PressureMapParameters parameters;
    parameters.quantity = quantity;
    auto built = buildPressureMap(series, path.value(), segmentation.value(), parameters);
    if (!built) {
        Error e = built.error();
        e.file = logPath;
        return fail(e);
    }
    m_layer = std::move(built).value();
    m_scene->setQuantityLayer(*m_layer, quantity);
    m_scene->setQuantityLayerOpacity(m_opacity->value() / 100.0);
    m_status->setText(tr("%1 of %2 samples on the path, %3 cells, %4 elevator candidate(s)")
                          .arg(m_layer->samplesUsed)
                          .arg(series.size())
                          .arg(m_layer->grid.cellsWithValue)
                          .arg(m_layer->candidates.size()));
    return std::nullopt;
}

} // namespace waymark
