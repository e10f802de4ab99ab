#include "pressure_layer_dialog.h"

#include "map_scene.h"

#include "io/pressure_log.h"
#include "io/tum_trajectory.h"
#include "model/document.h"
#include "model/elevator_plan.h"
#include "model/floor_segmentation.h"
#include "model/pressure_drift.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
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
    connect(m_opacity, &QSlider::valueChanged, this, [this](int value) {
        m_scene->setQuantityLayerOpacity(value / 100.0);
        if (m_layer)
            Q_EMIT layerChanged(m_scene->mapId());
    });
    m_status = new QLabel(this);
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_candidates = new QListWidget(this);
    m_candidates->setAccessibleName(tr("Elevator candidates"));
    m_candidates->setMaximumHeight(fontMetrics().height() * 6);
    m_makeElevator = new QPushButton(tr("Make Elevator Connector"), this);
    m_makeElevator->setToolTip(tr("An elevator connector with a switching node on each floor the rides "
                                  "joined, at the candidate's place (one undo step)"));
    m_makeElevator->setEnabled(false);
    connect(m_candidates, &QListWidget::currentRowChanged, this,
            [this](int row) { m_makeElevator->setEnabled(row >= 0); });
    connect(m_makeElevator, &QPushButton::clicked, this,
            [this] { makeElevator(m_candidates->currentRow()); });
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
    layout->addWidget(new QLabel(tr("Elevator candidates (transitions while the robot stood still):"), this));
    layout->addWidget(m_candidates);
    layout->addWidget(m_makeElevator, 0, Qt::AlignRight);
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
    auto path = readTumTrajectory(trajectoryPath);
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
    m_segmentation = std::move(segmentation).value();
    m_layerQuantity = quantity;
    m_scene->setQuantityLayer(*m_layer, quantity);
    m_scene->setQuantityLayerOpacity(m_opacity->value() / 100.0);
    m_status->setText(tr("%1 of %2 samples on the path, %3 cells, %4 elevator candidate(s)")
                          .arg(m_layer->samplesUsed)
                          .arg(series.size())
                          .arg(m_layer->grid.cellsWithValue)
                          .arg(m_layer->candidates.size()));
    showCandidates();
    Q_EMIT layerChanged(m_scene->mapId());
    return std::nullopt;
}

double PressureLayerDialog::opacity() const {
    return m_opacity->value() / 100.0;
}

void PressureLayerDialog::showCandidates() {
    m_candidates->clear();
    if (!m_layer)
        return;
    for (const ElevatorCandidate& c : m_layer->candidates) {
        QStringList floors;
        for (const auto& [from, to] : c.floorsJoined)
            floors << QStringLiteral("%1→%2").arg(from).arg(to);
        m_candidates->addItem(tr("(%1, %2) m: %3 ride(s), floors %4")
                                  .arg(c.x, 0, 'f', 1)
                                  .arg(c.y, 0, 'f', 1)
                                  .arg(c.rides.size())
                                  .arg(floors.join(QStringLiteral(", "))));
    }
    m_makeElevator->setEnabled(false);
}

Status PressureLayerDialog::makeElevator(int index) {
    if (!m_layer || index < 0 || index >= int(m_layer->candidates.size()))
        return Error{{}, {}, tr("no elevator candidate %1").arg(index), {}};
    Document* document = m_scene->document();
    auto plan = planElevatorFromCandidate(document->project(), m_scene->mapId(),
                                          m_layer->candidates[std::size_t(index)], m_segmentation,
                                          m_layer->floorOrder);
    if (!plan) {
        m_status->setText(tr("No elevator made: %1").arg(plan.error().message));
        return plan.error();
    }
    const QString notes = plan.value().notes.join(QStringLiteral("; "));
    if (!applyElevatorPlan(*document, plan.value())) {
        m_status->setText(tr("Nothing to add: %1").arg(notes));
        return std::nullopt;
    }
    int nodes = 0;
    for (const ElevatorStop& s : plan.value().stops)
        nodes += s.newNode ? 1 : 0;
    m_status->setText(tr("%1 %2 with %3 new switching node(s) (Edit → Undo takes it back)%4")
                          .arg(plan.value().newConnector ? tr("Added") : tr("Extended"), plan.value().name)
                          .arg(nodes)
                          .arg(notes.isEmpty() ? QString() : QStringLiteral(". ") + notes));
    return std::nullopt;
}

} // namespace waymark
