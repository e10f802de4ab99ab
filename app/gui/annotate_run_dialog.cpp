#include "annotate_run_dialog.h"

#include "main_window.h"

#include "widgets/map_editor/exploration_overlay_item.h"
#include "widgets/map_editor/map_scene.h"
#include "widgets/map_editor/map_view.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QProgressBar>
#include <QPushButton>
#include <QTableWidget>
#include <QThread>
#include <QTimer>
#include <QVBoxLayout>

#include <numbers>

namespace waymark {

namespace {

enum Column { Use, Code, Action, Object, Sightings, Spread, Note, ColumnCount };

} // namespace

AnnotateRunDialog::AnnotateRunDialog(MainWindow* window)
    : QDialog(window)
    , m_window(window) {
    setWindowTitle(QStringLiteral("Annotate from exploration run"));
    auto* layout = new QVBoxLayout(this);
    auto* form = new QFormLayout;
    auto* folderRow = new QHBoxLayout;
    m_folder = new QLineEdit;
    m_folder->setPlaceholderText(
        QStringLiteral("folder with camera.yaml, rig.yaml, trajectory.txt, images.txt"));
    auto* browse = new QPushButton(QStringLiteral("Browse…"));
    folderRow->addWidget(m_folder, 1);
    folderRow->addWidget(browse);
    form->addRow(QStringLiteral("Run:"), folderRow);
    m_map = new QComboBox;
    const Project& project = window->document()->project();
    for (const LocalMap& m : project.maps)
        m_map->addItem(QStringLiteral("%1 (%2)").arg(m.name, m.id), m.id);
    if (const MapScene* scene = window->mapScene())
        m_map->setCurrentIndex(std::max(0, m_map->findData(scene->mapId())));
    form->addRow(QStringLiteral("Map:"), m_map);
    m_codeWidth = new QDoubleSpinBox;
    m_codeWidth->setRange(0, 1000);
    m_codeWidth->setDecimals(1);
    m_codeWidth->setSuffix(QStringLiteral(" mm"));
    m_codeWidth->setSpecialValueText(QStringLiteral("none: skip codes without a width"));
    m_codeWidth->setValue(projectTemplateCodeWidthMm(project));
    m_codeWidth->setToolTip(
        QStringLiteral("The printed width of codes that do not carry X-WAYMARK-WIDTH-MM"));
    form->addRow(QStringLiteral("Width of codes without one:"), m_codeWidth);
    m_markerWidth = new QDoubleSpinBox;
    m_markerWidth->setRange(10, 2000);
    m_markerWidth->setDecimals(1);
    m_markerWidth->setSuffix(QStringLiteral(" mm"));
    m_markerWidth->setValue(200);
    form->addRow(QStringLiteral("Ceiling marker width:"), m_markerWidth);
    m_standoff = new QDoubleSpinBox;
    m_standoff->setRange(0.1, 5);
    m_standoff->setSingleStep(0.1);
    m_standoff->setSuffix(QStringLiteral(" m"));
    m_standoff->setValue(0.6);
    m_standoff->setToolTip(QStringLiteral("How far in front of its doorplate a POI stands"));
    form->addRow(QStringLiteral("POI in front of its plate:"), m_standoff);
    layout->addLayout(form);

    auto* scanRow = new QHBoxLayout;
    m_scanButton = new QPushButton(QStringLiteral("Scan"));
    m_progress = new QProgressBar;
    m_progress->setRange(0, 1);
    m_progress->setValue(0);
    scanRow->addWidget(m_scanButton);
    scanRow->addWidget(m_progress, 1);
    layout->addLayout(scanRow);
    m_summary = new QLabel;
    m_summary->setWordWrap(true);
    layout->addWidget(m_summary);

    m_table = new QTableWidget(0, ColumnCount);
    m_table->setHorizontalHeaderLabels({QStringLiteral("Use"), QStringLiteral("Code"),
                                        QStringLiteral("Action"), QStringLiteral("POI / node"),
                                        QStringLiteral("Sightings"), QStringLiteral("± m / °"),
                                        QStringLiteral("Note")});
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->verticalHeader()->hide();
    layout->addWidget(m_table, 1);

    m_buttons = new QDialogButtonBox(QDialogButtonBox::Close);
    m_applyButton = m_buttons->addButton(QStringLiteral("Apply"), QDialogButtonBox::AcceptRole);
    m_applyButton->setEnabled(false);
    layout->addWidget(m_buttons);
    resize(860, 560);

    connect(browse, &QPushButton::clicked, this, [this] {
        const QString dir =
            QFileDialog::getExistingDirectory(this, QStringLiteral("Exploration run"), m_folder->text());
        if (!dir.isEmpty())
            m_folder->setText(dir);
    });
    connect(m_scanButton, &QPushButton::clicked, this, [this] {
        if (isScanning())
            cancelScan();
        else
            scan(m_folder->text().trimmed(), m_map->currentData().toString());
    });
    connect(m_applyButton, &QPushButton::clicked, this, [this] {
        const int changed = apply();
        m_summary->setText(QStringLiteral("Applied: %1 change(s), one undo step.").arg(changed));
        m_applyButton->setEnabled(false);
    });
    connect(m_buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    connect(m_table, &QTableWidget::itemChanged, this, [this](QTableWidgetItem* item) {
        if (item->column() == Use && item->row() < int(m_plans.size())) {
            m_plans[std::size_t(item->row())].accepted = item->checkState() == Qt::Checked;
            showOverlay();
        }
    });
    connect(m_table, &QTableWidget::currentCellChanged, this, [this](int row) {
        if (row < 0 || row >= int(m_plans.size()) || !m_window->mapScene())
            return;
        const FusedCode& f = m_plans[std::size_t(row)].finding.fused;
        m_window->mapView()->centerOn(m_window->mapScene()->toScene({f.position.x(), f.position.y()}));
    });
}

AnnotateRunDialog::~AnnotateRunDialog() {
    cancelScan();
    if (m_thread) {
        m_thread->wait();
        delete m_thread;
    }
    removeOverlay();
}

ScanOptions AnnotateRunDialog::scanOptions() const {
    ScanOptions o;
    o.fallbackCodeWidthMm = m_codeWidth->value();
    o.markerWidthMm = m_markerWidth->value();
    return o;
}

void AnnotateRunDialog::scan(const QString& folder, const QString& mapId) {
    if (isScanning())
        return;
    m_folder->setText(folder);
    m_map->setCurrentIndex(std::max(0, m_map->findData(mapId)));
    m_mapId = mapId;
    m_cancel = false;
    m_done = 0;
    m_total = 0;
    m_applyButton->setEnabled(false);
    m_summary->setText(QStringLiteral("Reading the run…"));
    m_scanButton->setText(QStringLiteral("Cancel"));
    auto outcome = std::make_shared<Outcome>();
    m_outcome = outcome;
    const ScanOptions options = scanOptions();
    m_thread = QThread::create([this, outcome, folder, options] {
        auto run = readExplorationRun(folder);
        if (!run) {
            outcome->error = run.error().toString();
            return;
        }
        auto scanned = scanExplorationRun(run.value(), options, [this](int done, int total) {
            m_done = done;
            m_total = total;
            return !m_cancel.load();
        });
        if (!scanned) {
            outcome->error = scanned.error().message == QLatin1String("cancelled")
                                 ? QStringLiteral("Cancelled.")
                                 : scanned.error().toString();
            return;
        }
        outcome->findings = fuseRunScan(scanned.value(), run.value().camera);
        outcome->run = std::move(run).value();
        outcome->scan = std::move(scanned).value();
    });
    connect(m_thread, &QThread::finished, this, &AnnotateRunDialog::onScanDone);
    auto* ticker = new QTimer(m_thread);
    ticker->setInterval(50);
    connect(ticker, &QTimer::timeout, this, [this] {
        if (m_total > 0) {
            m_progress->setRange(0, m_total);
            m_progress->setValue(m_done);
            m_summary->setText(
                QStringLiteral("Scanning frame %1 of %2…").arg(m_done.load()).arg(m_total.load()));
        }
    });
    ticker->start();
    m_thread->start();
}

void AnnotateRunDialog::cancelScan() {
    m_cancel = true;
}

void AnnotateRunDialog::onScanDone() {
    QThread* thread = m_thread;
    m_thread = nullptr;
    thread->deleteLater();
    m_scanButton->setText(QStringLiteral("Scan"));
    const std::shared_ptr<Outcome> outcome = std::move(m_outcome);
    if (!outcome || !outcome->scan) {
        m_progress->setValue(0);
        m_summary->setText(outcome ? outcome->error : QString());
        Q_EMIT scanFinished(false);
        return;
    }
    m_run = std::move(outcome->run);
    m_scan = std::move(outcome->scan);
    m_findings = std::move(outcome->findings);
    AnnotationOptions options;
    options.standoffM = m_standoff->value();
    m_plans = planAnnotation(m_window->document()->project(), m_mapId, m_findings.findings, options);
    m_progress->setRange(0, std::max(1, m_scan->totalFrames));
    m_progress->setValue(m_scan->totalFrames);
    QString summary = QStringLiteral("%1 frame(s), %2 with a code, %3 used: %4 code(s) placed")
                          .arg(m_scan->totalFrames)
                          .arg(m_scan->framesWithCode)
                          .arg(m_scan->framesUsed)
                          .arg(m_plans.size());
    if (!m_findings.unplaced.empty()) {
        QStringList reasons;
        for (const UnplacedCode& u : m_findings.unplaced)
            reasons << u.label + QStringLiteral(": ") + u.reason;
        summary += QStringLiteral("; not placed: ") + reasons.join(QStringLiteral("; "));
    }
    const QStringList warnings = m_run->warnings + m_scan->warnings;
    if (!warnings.isEmpty())
        summary += QStringLiteral("\n") + warnings.join(QLatin1Char('\n'));
    m_summary->setText(summary);
    fillTable();
    if (!m_window->mapScene() || m_window->mapScene()->mapId() != m_mapId)
        m_window->openMap(m_mapId);
    showOverlay();
    m_applyButton->setEnabled(!m_plans.empty());
    Q_EMIT scanFinished(true);
}

void AnnotateRunDialog::fillTable() {
    const QSignalBlocker block(m_table);
    m_table->setRowCount(int(m_plans.size()));
    const double deg = 180.0 / std::numbers::pi;
    for (int row = 0; row < int(m_plans.size()); ++row) {
        const PlannedAnnotation& p = m_plans[std::size_t(row)];
        auto* use = new QTableWidgetItem;
        const bool applicable = p.action == AnnotationAction::Created || p.action == AnnotationAction::Moved;
        use->setFlags(applicable ? Qt::ItemIsUserCheckable | Qt::ItemIsEnabled | Qt::ItemIsSelectable
                                 : Qt::ItemIsSelectable);
        use->setCheckState(applicable && p.accepted ? Qt::Checked : Qt::Unchecked);
        m_table->setItem(row, Use, use);
        const bool marker = p.finding.kind == CodeFinding::Kind::Marker;
        m_table->setItem(row, Code,
                         new QTableWidgetItem(marker ? QStringLiteral("marker %1").arg(p.finding.tagId)
                                                     : QStringLiteral("doorplate “%1”").arg(p.finding.name)));
        m_table->setItem(row, Action, new QTableWidgetItem(toString(p.action)));
        m_table->setItem(row, Object,
                         new QTableWidgetItem(p.objectId.isEmpty()
                                                  ? QString()
                                                  : QStringLiteral("%1 (%2)").arg(p.name, p.objectId)));
        m_table->setItem(row, Sightings, new QTableWidgetItem(QString::number(p.finding.fused.used)));
        m_table->setItem(row, Spread,
                         new QTableWidgetItem(QStringLiteral("%1 / %2")
                                                  .arg(p.finding.fused.stdXyM, 0, 'f', 3)
                                                  .arg(p.finding.fused.stdThetaRad * deg, 0, 'f', 2)));
        m_table->setItem(row, Note, new QTableWidgetItem(p.note));
        for (int c = Code; c < ColumnCount; ++c)
            m_table->item(row, c)->setFlags(Qt::ItemIsEnabled | Qt::ItemIsSelectable);
    }
    m_table->resizeColumnsToContents();
}

void AnnotateRunDialog::setAccepted(int row, bool accepted) {
    if (QTableWidgetItem* item = m_table->item(row, Use))
        item->setCheckState(accepted ? Qt::Checked : Qt::Unchecked);
}

void AnnotateRunDialog::showOverlay() {
    MapScene* scene = m_window->mapScene();
    if (!scene || scene->mapId() != m_mapId || !m_run || !m_scan)
        return;
    if (!m_overlay) {
        m_overlay = new ExplorationOverlayItem;
        scene->addItem(m_overlay);
    }
    ExplorationOverlay overlay;
    for (const StampedPose& s : m_run->trajectory.samples())
        overlay.path << scene->toScene({s.position.x(), s.position.y()});
    const double perMetre = 1.0 / scene->resolution();
    for (std::size_t k = 0; k < m_plans.size(); ++k) {
        const PlannedAnnotation& p = m_plans[k];
        const FusedCode& f = p.finding.fused;
        const QPointF at = scene->toScene({f.position.x(), f.position.y()});
        const ScannedCode& code = m_scan->codes[std::size_t(m_findings.scanIndex[k])];
        for (std::size_t i = 0; i < code.sightings.size(); ++i)
            if (f.verdicts.size() == code.sightings.size() && f.verdicts[i] == SightingVerdict::Used) {
                const Eigen::Vector3d c = code.sightings[i].mapFromCamera.translation();
                overlay.rays.emplace_back(scene->toScene({c.x(), c.y()}), at);
            }
        ExplorationOverlay::Code c;
        c.position = at;
        c.sceneHeading = scene->toSceneHeading(f.yaw);
        c.radius = 2.0 * f.stdXyM * perMetre;
        c.marker = p.finding.kind == CodeFinding::Kind::Marker;
        c.label = c.marker ? QStringLiteral("tag %1").arg(p.finding.tagId) : p.finding.name;
        c.accepted =
            p.accepted && (p.action == AnnotationAction::Created || p.action == AnnotationAction::Moved);
        c.hasPoi = !c.marker && p.action != AnnotationAction::Skipped;
        c.poi = scene->toScene({p.pose.x, p.pose.y});
        overlay.codes.push_back(c);
    }
    m_overlay->setOverlay(std::move(overlay));
}

ExplorationOverlayItem* AnnotateRunDialog::overlayItem() const {
    return m_overlay.data();
}

void AnnotateRunDialog::removeOverlay() {
    delete m_overlay.data();
}

int AnnotateRunDialog::apply() {
    return applyAnnotation(*m_window->document(), m_mapId, m_plans);
}

} // namespace waymark
