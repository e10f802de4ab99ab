#include "floor_import_dialog.h"

#include "pressure_plot.h"

#include "io/pressure_log.h"
#include "model/document.h"

#include <QComboBox>
#include <QDateTime>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QTableWidget>
#include <QVBoxLayout>

namespace waymark {

namespace {

enum Column { Order, Mean, Elevation, Time, Target, Name, ColumnCount };

QLineEdit* fileRow(QFormLayout* form, const QString& label, QWidget* parent,
                   const std::function<void(QString)>& load) {
    auto* row = new QHBoxLayout;
    auto* edit = new QLineEdit(parent);
    edit->setPlaceholderText(QObject::tr("type or paste a path, or browse"));
    edit->setClearButtonEnabled(true);
    // A typed or pasted path is read when the user is done with it (Enter or leaving the field).
    QObject::connect(edit, &QLineEdit::editingFinished, parent, [edit, load] {
        if (edit->isModified() && !edit->text().trimmed().isEmpty()) {
            edit->setModified(false);
            load(edit->text().trimmed());
        }
    });
    auto* browse = new QPushButton(QObject::tr("Browse…"), parent);
    QObject::connect(browse, &QPushButton::clicked, parent, [parent, load] {
        const QString path =
            QFileDialog::getOpenFileName(parent, QObject::tr("Pressure log"), QString(),
                                         QObject::tr("CSV files (*.csv *.txt);;All files (*)"));
        if (!path.isEmpty())
            load(path);
    });
    row->addWidget(edit, 1);
    row->addWidget(browse);
    form->addRow(label, row);
    return edit;
}

} // namespace

FloorImportDialog::FloorImportDialog(Document* document, QWidget* parent)
    : QDialog(parent)
    , m_document(document) {
    setWindowTitle(tr("Floors from a pressure log"));
    auto* form = new QFormLayout;
    m_logPath = fileRow(form, tr("Pressure log"), this, [this](const QString& p) { loadLog(p); });
    m_referencePath = fileRow(form, tr("Reference barometer (optional)"), this,
                              [this](const QString& p) { loadReference(p); });
    m_referenceName = new QLineEdit(this);
    m_referenceName->setPlaceholderText(tr("where the reference barometer stands"));
    form->addRow(tr("Reference name"), m_referenceName);

    auto* params = new QHBoxLayout;
    m_method = new QComboBox(this);
    m_method->addItem(tr("Change points (refined boundaries)"), QStringLiteral("changepoint"));
    m_method->addItem(tr("Robust (median/MAD, minimum plateau)"), QStringLiteral("robust"));
    m_method->addItem(tr("Thesis (global μ + kσ)"), QStringLiteral("thesis"));
    params->addWidget(m_method);
    auto spin = [&](const QString& label, double lo, double hi, double step, int decimals,
                    const QString& suffix) {
        params->addWidget(new QLabel(label, this));
        auto* s = new QDoubleSpinBox(this);
        s->setRange(lo, hi);
        s->setSingleStep(step);
        s->setDecimals(decimals);
        s->setSuffix(suffix);
        params->addWidget(s);
        return s;
    };
    m_k = spin(tr("k"), 0.5, 20, 0.5, 1, QString());
    m_sameFloor = spin(tr("same floor within"), 0.01, 2, 0.01, 2, tr(" hPa"));
    m_minPlateau = spin(tr("shortest stay"), 0, 600, 5, 0, tr(" s"));
    params->addStretch(1);
    form->addRow(tr("Method"), params);

    m_plot = new PressurePlot(this);
    m_plot->setMinimumSize(720, 440);
    m_table = new QTableWidget(0, ColumnCount, this);
    m_table->setHorizontalHeaderLabels({tr("Order"), tr("Mean (hPa)"), tr("Elevation (m)"), tr("Time (min)"),
                                        tr("Floor in the project"), tr("Name")});
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->hide();
    m_table->setMinimumHeight(150);
    m_notes = new QLabel(this);
    m_notes->setWordWrap(true);
    m_notes->setTextInteractionFlags(Qt::TextSelectableByMouse);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    m_acceptButton = buttons->button(QDialogButtonBox::Ok);
    m_acceptButton->setText(tr("Create floors"));
    m_acceptButton->setEnabled(false);
    connect(buttons, &QDialogButtonBox::accepted, this, &FloorImportDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &FloorImportDialog::reject);

    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_plot, 3);
    layout->addWidget(m_table, 1);
    layout->addWidget(m_notes);
    layout->addWidget(buttons);

    setParameters({});
    auto reanalyse = [this] {
        m_parameters.method = *thresholdMethodFromString(m_method->currentData().toString());
        m_parameters.k = m_k->value();
        m_parameters.sameFloorHpa = m_sameFloor->value();
        m_parameters.minPlateauS = m_minPlateau->value();
        analyse();
    };
    connect(m_method, &QComboBox::currentIndexChanged, this, [this, reanalyse] {
        // A method brings its own k and minimum plateau.
        const ThresholdMethod method = *thresholdMethodFromString(m_method->currentData().toString());
        const QSignalBlocker b1(m_k), b2(m_minPlateau);
        m_k->setValue(defaultK(method));
        m_minPlateau->setValue(defaultMinPlateauS(method));
        reanalyse();
    });
    for (QDoubleSpinBox* s : {m_k, m_sameFloor, m_minPlateau})
        connect(s, &QDoubleSpinBox::valueChanged, this, reanalyse);
}

void FloorImportDialog::setParameters(const SegmentationParameters& parameters) {
    m_parameters = parameters;
    const QSignalBlocker b0(m_method), b1(m_k), b2(m_sameFloor), b3(m_minPlateau);
    m_method->setCurrentIndex(m_method->findData(toString(parameters.method)));
    m_k->setValue(parameters.k.value_or(defaultK(parameters.method)));
    m_sameFloor->setValue(parameters.sameFloorHpa);
    m_minPlateau->setValue(parameters.minPlateauS.value_or(defaultMinPlateauS(parameters.method)));
    analyse();
}

bool FloorImportDialog::loadLog(const QString& path) {
    auto log = readPressureLog(path);
    m_logPath->setText(path);
    if (!log) {
        m_log.reset();
        m_segmentation.reset();
        m_notes->setText(tr("Cannot read the log: %1").arg(log.error().toString()));
        fillTable();
        return false;
    }
    m_log = std::move(log.value().series);
    analyse();
    if (!log.value().notes.isEmpty())
        m_notes->setText(m_notes->text() + QLatin1Char('\n') + log.value().notes.join(QLatin1Char('\n')));
    return true;
}

bool FloorImportDialog::loadReference(const QString& path) {
    auto log = readPressureLog(path);
    m_referencePath->setText(path);
    if (!log) {
        m_reference.reset();
        m_notes->setText(tr("Cannot read the reference: %1").arg(log.error().toString()));
        return false;
    }
    m_reference = std::move(log.value().series);
    analyse();
    return true;
}

QString FloorImportDialog::problem() const {
    return m_segmentation ? QString() : m_notes->text();
}

void FloorImportDialog::analyse() {
    m_drift.reset();
    m_segmentation.reset();
    if (!m_log) {
        fillTable();
        return;
    }
    QStringList notes;
    const PressureSeries* series = &*m_log;
    if (m_reference) {
        auto drift = correctDrift(*m_log, *m_reference);
        if (drift) {
            m_drift = std::move(drift).value();
            series = &m_drift->corrected;
            notes << m_drift->notes;
        } else {
            notes << tr("Reference not used: %1").arg(drift.error().message);
        }
    }
    auto result = segmentPressure(*series, m_parameters);
    if (result) {
        m_segmentation = std::move(result).value();
        notes << m_segmentation->notes;
        m_plot->setData(*series, *m_segmentation);
        notes.prepend(tr("%1 transition(s), %2 floor(s); threshold %3 Pa per sample")
                          .arg(m_segmentation->transitions.size())
                          .arg(m_segmentation->floors.size())
                          .arg(m_segmentation->threshold * 100, 0, 'f', 2));
    } else {
        m_plot->clear();
        notes.prepend(tr("No floors: %1").arg(result.error().message));
    }
    m_notes->setText(notes.join(QLatin1Char('\n')));
    fillTable();
}

void FloorImportDialog::fillTable() {
    m_table->setRowCount(0);
    m_acceptButton->setEnabled(m_segmentation.has_value());
    if (!m_segmentation)
        return;
    const FloorImport defaults = planFloorImport(m_document->project(), *m_segmentation);
    const auto existing = m_document->project().floorsByOrder();
    m_table->setRowCount(int(m_segmentation->floors.size()));
    for (int row = 0; row < m_table->rowCount(); ++row) {
        // Highest floor on top, as in a building.
        const DetectedFloor& f = m_segmentation->floors[m_segmentation->floors.size() - 1 - std::size_t(row)];
        const FloorImportEntry& e = defaults.floors[std::size_t(f.order)];
        auto cell = [&](int column, const QString& text) {
            auto* item = new QTableWidgetItem(text);
            item->setFlags(item->flags() & ~Qt::ItemIsEditable);
            m_table->setItem(row, column, item);
        };
        cell(Order, QString::number(f.order));
        m_table->item(row, Order)->setBackground(PressurePlot::floorColor(f.order).lighter(170));
        m_table->item(row, Order)->setToolTip(tr("The floor's colour in the plot"));
        cell(Mean, QString::number(f.meanHpa, 'f', 3));
        cell(Elevation, QString::number(f.elevationM, 'f', 2));
        cell(Time, QString::number(f.durationS / 60.0, 'f', 1));
        auto* target = new QComboBox(m_table);
        target->addItem(tr("New floor"), QString());
        for (const Floor* floor : existing)
            target->addItem(QStringLiteral("%1 (%2 m)").arg(floor->name).arg(floor->elevationM, 0, 'f', 1),
                            floor->id);
        target->setCurrentIndex(std::max(0, target->findData(e.existingFloorId)));
        m_table->setCellWidget(row, Target, target);
        m_table->setItem(row, Name, new QTableWidgetItem(e.name));
        // Updating a project floor keeps its name (the user may still type another); a new one is numbered.
        connect(target, &QComboBox::activated, this, [this, row, target, order = f.order] {
            const Floor* floor = m_document->project().find<Floor>(target->currentData().toString());
            m_table->item(row, Name)->setText(floor ? floor->name : QStringLiteral("Level %1").arg(order));
        });
    }
    m_table->resizeColumnsToContents();
}

FloorImport FloorImportDialog::plan() const {
    if (!m_segmentation)
        return {};
    std::optional<PressureReference> reference;
    if (m_drift) {
        PressureReference r;
        r.name = m_referenceName->text().trimmed();
        r.baselineHpa = m_drift->baselineHpa;
        if (m_log->startEpochS)
            r.recordedAt =
                QDateTime::fromSecsSinceEpoch(qint64(*m_log->startEpochS), Qt::UTC).toString(Qt::ISODate);
        reference = r;
    }
    FloorImport plan = planFloorImport(m_document->project(), *m_segmentation, reference);
    for (int row = 0; row < m_table->rowCount(); ++row) {
        const int order = m_table->item(row, Order)->text().toInt();
        FloorImportEntry& e = plan.floors[std::size_t(order)];
        const auto* target = qobject_cast<QComboBox*>(m_table->cellWidget(row, Target));
        const QString id = target->currentData().toString();
        if (id != e.existingFloorId) {
            e.existingFloorId = id;
            if (!id.isEmpty())
                e.order = m_document->project().find<Floor>(id)->order;
        }
        e.name = m_table->item(row, Name)->text().trimmed();
    }
    return plan;
}

void FloorImportDialog::accept() {
    if (!m_segmentation)
        return;
    if (!applyFloorImport(*m_document, plan())) {
        m_notes->setText(tr("Each project floor can take one detected floor only."));
        return;
    }
    QDialog::accept();
}

} // namespace waymark
