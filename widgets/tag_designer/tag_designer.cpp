#include "tag_designer.h"

#include "plate_picker.h"
#include "plate_preview.h"
#include "template_editor.h"

#include "io/doorplate_renderer.h"
#include "io/doorplate_verifier.h"
#include "model/commands/doorplate_template_commands.h"
#include "model/document.h"

#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QPainter>
#include <QPrintDialog>
#include <QPrinter>
#include <QPushButton>
#include <QScrollArea>
#include <QSpinBox>
#include <QSplitter>
#include <QTableWidget>
#include <QTimer>
#include <QToolButton>
#include <QVBoxLayout>
#include <QtConcurrent/QtConcurrentMap>

namespace waymark {

namespace {

enum Column { NameColumn, CodeColumn, ModuleColumn, RangeColumn, CheckColumn, DetailsColumn, ColumnCount };

bool isBuiltIn(const Project& project, const QString& id) {
    return !findDoorplateTemplate(project.doorplateTemplates, id) ||
           findDoorplateTemplate(project.doorplateTemplates, id)->id != id;
}

} // namespace

TagDesigner::TagDesigner(Document* document, QWidget* parent)
    : QWidget(parent)
    , m_document(document)
    , m_template(defaultDoorplateTemplate()) {
    buildUi();
    m_layoutTimer = new QTimer(this);
    m_layoutTimer->setSingleShot(true);
    m_layoutTimer->setInterval(60); // coalesce a burst of edits into one layout
    connect(m_layoutTimer, &QTimer::timeout, this, &TagDesigner::relayout);
    connect(&m_watcher, &QFutureWatcher<void>::finished, this, &TagDesigner::verificationFinished);

    connect(m_document, &Document::doorplateTemplatesChanged, this, [this] { reloadTemplates(); });
    connect(m_document, &Document::changed, this, [this](const Change& change) {
        if (change.kind == ObjectKind::Poi || change.kind == ObjectKind::SwitchingNode ||
            change.kind == ObjectKind::Map || change.kind == ObjectKind::Floor) {
            m_picker->setProject(m_document->project(), m_picker->items());
            scheduleLayout();
        }
    });
    connect(m_document, &Document::filePathChanged, this, [this] {
        m_editor->setProjectFolder(QFileInfo(m_document->filePath()).absolutePath());
        scheduleLayout();
    });

    m_editor->setProjectFolder(
        m_document->filePath().isEmpty() ? QString() : QFileInfo(m_document->filePath()).absolutePath());
    reloadTemplates();
    relayout();
}

TagDesigner::~TagDesigner() {
    m_watcher.cancel();
    m_watcher.waitForFinished();
}

void TagDesigner::buildUi() {
    auto* layout = new QVBoxLayout(this);

    auto* bar = new QHBoxLayout;
    m_templates = new QComboBox;
    m_templates->setMinimumContentsLength(24);
    bar->addWidget(new QLabel(tr("Template")));
    bar->addWidget(m_templates, 1);
    auto* duplicate = new QPushButton(tr("New"));
    duplicate->setToolTip(tr("Add a copy of this template to the project"));
    auto* remove = new QPushButton(tr("Delete"));
    bar->addWidget(duplicate);
    bar->addWidget(remove);
    // The designer's own undo takes back template edits only; project edits are the editor's to undo.
    QUndoStack* stack = m_document->undoStack();
    auto* undo = new QAction(this);
    auto* redo = new QAction(this);
    undo->setShortcut(QKeySequence::Undo);
    redo->setShortcut(QKeySequence::Redo);
    connect(undo, &QAction::triggered, stack, &QUndoStack::undo);
    connect(redo, &QAction::triggered, stack, &QUndoStack::redo);
    const auto updateUndo = [stack, undo, redo] {
        const QUndoCommand* back = stack->index() > 0 ? stack->command(stack->index() - 1) : nullptr;
        const QUndoCommand* forward = stack->command(stack->index());
        undo->setEnabled(isDoorplateTemplateStep(back));
        redo->setEnabled(isDoorplateTemplateStep(forward));
        undo->setText(undo->isEnabled() ? tr("Undo %1").arg(back->text()) : tr("Undo template edit"));
        redo->setText(redo->isEnabled() ? tr("Redo %1").arg(forward->text()) : tr("Redo template edit"));
        undo->setToolTip(undo->isEnabled() ? undo->text() : tr("Nothing to undo in the templates"));
        redo->setToolTip(redo->isEnabled() ? redo->text() : tr("Nothing to redo in the templates"));
    };
    connect(stack, &QUndoStack::indexChanged, this, updateUndo);
    updateUndo();
    addAction(undo);
    addAction(redo);
    for (QAction* a : {undo, redo}) {
        auto* button = new QToolButton;
        button->setDefaultAction(a);
        bar->addWidget(button);
    }
    bar->addSpacing(12);
    m_paper = new QComboBox;
    m_paper->addItem(QStringLiteral("A4"), int(Paper::A4));
    m_paper->addItem(QStringLiteral("Letter"), int(Paper::Letter));
    m_perPage = new QSpinBox;
    m_perPage->setRange(0, 99);
    m_perPage->setSpecialValueText(tr("as many as fit"));
    m_view = new QComboBox;
    m_view->addItem(tr("One plate"));
    m_view->addItem(tr("Sheet"));
    m_zoom = new QComboBox;
    for (double z : {0.5, 0.75, 1.0, 1.5, 2.0, 3.0})
        m_zoom->addItem(z == 1.0 ? tr("100 % (true size)") : QStringLiteral("%1 %").arg(z * 100), z);
    m_zoom->setCurrentIndex(2);
    m_quietZone = new QCheckBox(tr("Quiet zone"));
    for (auto [label, w] : {std::pair<QString, QWidget*>{tr("Paper"), m_paper},
                            {tr("Per page"), m_perPage},
                            {tr("Show"), m_view},
                            {tr("Zoom"), m_zoom}}) {
        bar->addWidget(new QLabel(label));
        bar->addWidget(w);
    }
    bar->addWidget(m_quietZone);
    layout->addLayout(bar);

    auto* splitter = new QSplitter;
    auto* left = new QWidget;
    auto* leftLayout = new QVBoxLayout(left);
    leftLayout->setContentsMargins(0, 0, 0, 0);
    auto* select = new QComboBox;
    leftLayout->addWidget(select);
    m_picker = new PlatePicker;
    leftLayout->addWidget(m_picker, 1);
    splitter->addWidget(left);

    m_preview = new PlatePreview;
    auto* previewArea = new QScrollArea;
    previewArea->setWidget(m_preview);
    previewArea->setAlignment(Qt::AlignCenter);
    previewArea->setBackgroundRole(QPalette::Dark);
    splitter->addWidget(previewArea);

    m_editor = new TemplateEditor;
    auto* editorArea = new QScrollArea;
    editorArea->setWidget(m_editor);
    editorArea->setWidgetResizable(true);
    editorArea->setMinimumWidth(m_editor->sizeHint().width() + 24);
    splitter->addWidget(editorArea);
    splitter->setStretchFactor(1, 1);
    layout->addWidget(splitter, 3);

    m_table = new QTableWidget(0, ColumnCount);
    m_table->setHorizontalHeaderLabels(
        {tr("Plate"), tr("Code"), tr("Module"), tr("Camera reads it from"), tr("Check"), tr("Details")});
    m_table->horizontalHeader()->setSectionResizeMode(DetailsColumn, QHeaderView::Stretch);
    m_table->verticalHeader()->hide();
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setEditTriggers(QAbstractItemView::NoEditTriggers);
    layout->addWidget(m_table, 1);

    auto* actions = new QHBoxLayout;
    m_status = new QLabel;
    m_status->setWordWrap(true);
    actions->addWidget(m_status, 1);
    m_override = new QCheckBox(tr("Print anyway when codes fail"));
    auto* verify = new QPushButton(tr("Verify"));
    auto* exportButton = new QPushButton(tr("Export PDF…"));
    auto* printButton = new QPushButton(tr("Print…"));
    for (QWidget* w : std::initializer_list<QWidget*>{m_override, verify, exportButton, printButton})
        actions->addWidget(w);
    layout->addLayout(actions);

    connect(m_templates, &QComboBox::activated, this,
            [this](int index) { selectTemplate(m_templates->itemData(index).toString()); });
    connect(duplicate, &QPushButton::clicked, this, [this] {
        DoorplateTemplate copy = m_template;
        copy.name = tr("%1 (copy)").arg(m_template.name);
        selectTemplate(m_document->addDoorplateTemplate(copy));
    });
    connect(remove, &QPushButton::clicked, this, [this] {
        if (!isBuiltIn(m_document->project(), m_template.id))
            m_document->removeDoorplateTemplate(m_template.id);
    });
    connect(m_editor, &TemplateEditor::edited, this, &TagDesigner::templateEdited);
    connect(m_picker, &PlatePicker::checkedChanged, this, &TagDesigner::scheduleLayout);
    connect(m_picker, &PlatePicker::itemActivated, this, [this](const QString& id) {
        for (std::size_t i = 0; i < m_batch.plates.size(); ++i)
            if (m_batch.plates[i].itemId == id) {
                m_currentPlate = int(i);
                m_table->selectRow(int(i));
                showCurrent();
            }
    });
    connect(m_table, &QTableWidget::currentCellChanged, this, [this](int row, int, int, int) {
        if (row >= 0 && row < int(m_batch.plates.size()) && row != m_currentPlate) {
            m_currentPlate = row;
            showCurrent();
        }
    });
    connect(select, &QComboBox::activated, this, [this, select](int index) {
        const QString what = select->itemData(index).toString();
        if (what == QLatin1String("*all"))
            m_picker->checkAll(true);
        else if (what == QLatin1String("*none"))
            m_picker->checkAll(false);
        else if (!what.isEmpty())
            m_picker->checkFloor(what);
        select->setCurrentIndex(0);
    });
    auto fillSelect = [this, select] {
        select->clear();
        select->addItem(tr("Tick…"), QString());
        select->addItem(tr("Everything"), QStringLiteral("*all"));
        select->addItem(tr("Nothing"), QStringLiteral("*none"));
        for (const Floor* f : m_document->project().floorsByOrder())
            select->addItem(tr("Only %1").arg(f->name), f->id);
    };
    fillSelect();
    connect(m_document, &Document::changed, select, [fillSelect](const Change& c) {
        if (c.kind == ObjectKind::Floor)
            fillSelect();
    });
    connect(m_paper, &QComboBox::activated, this, &TagDesigner::scheduleLayout);
    connect(m_perPage, &QSpinBox::valueChanged, this, &TagDesigner::scheduleLayout);
    connect(m_view, &QComboBox::activated, this, &TagDesigner::showCurrent);
    connect(m_zoom, &QComboBox::activated, this,
            [this] { m_preview->setZoom(m_zoom->currentData().toDouble()); });
    connect(m_quietZone, &QCheckBox::toggled, m_preview, &PlatePreview::setShowQuietZone);
    connect(verify, &QPushButton::clicked, this, [this] {
        const int failed = verifyNow();
        setStatus(failed == 0 ? tr("All %1 plate(s) verified.").arg(m_batch.plates.size())
                              : tr("%1 of %2 plate(s) failed.").arg(failed).arg(m_batch.plates.size()));
    });
    connect(exportButton, &QPushButton::clicked, this, &TagDesigner::exportPdfInteractively);
    connect(printButton, &QPushButton::clicked, this, &TagDesigner::print);
}

std::vector<DoorplateTemplate> TagDesigner::availableTemplates() const {
    std::vector<DoorplateTemplate> list = m_document->project().doorplateTemplates;
    for (const DoorplateTemplate& builtIn : {defaultDoorplateTemplate(), defaultCeilingMarkerTemplate()})
        if (isBuiltIn(m_document->project(), builtIn.id))
            list.push_back(builtIn);
    return list;
}

void TagDesigner::reloadTemplates() {
    const std::vector<DoorplateTemplate> list = availableTemplates();
    const QString current = m_template.id;
    m_templates->clear();
    for (const DoorplateTemplate& t : list)
        m_templates->addItem(
            isBuiltIn(m_document->project(), t.id) ? tr("%1 (built in)").arg(t.name) : t.name, t.id);
    const auto it =
        std::find_if(list.begin(), list.end(), [&](const DoorplateTemplate& t) { return t.id == current; });
    m_template = it != list.end() ? *it : list.front();
    m_templates->setCurrentIndex(m_templates->findData(m_template.id));
    m_editor->setTemplate(m_template);
    scheduleLayout();
}

void TagDesigner::selectTemplate(const QString& id) {
    for (const DoorplateTemplate& t : availableTemplates())
        if (t.id == id) {
            m_template = t;
            break;
        }
    m_templates->setCurrentIndex(m_templates->findData(m_template.id));
    m_editor->setTemplate(m_template);
    scheduleLayout();
}

void TagDesigner::templateEdited(const DoorplateTemplate& t, const QString& what) {
    if (!isBuiltIn(m_document->project(), t.id)) {
        m_document->setDoorplateTemplate(t, what);
        return;
    }
    // The first edit of a built-in template puts the edited copy into the project: one undo step.
    QUndoStack* stack = m_document->undoStack();
    stack->beginMacro(tr("Change %1 of doorplate template “%2”").arg(what, t.name));
    m_template = t;
    m_template.id = m_document->addDoorplateTemplate(t);
    stack->endMacro();
    reloadTemplates();
}

void TagDesigner::setPaper(Paper paper) {
    m_paper->setCurrentIndex(m_paper->findData(int(paper)));
    relayout();
}

void TagDesigner::setSheetView(bool sheet) {
    m_view->setCurrentIndex(sheet ? 1 : 0);
    showCurrent();
}

void TagDesigner::setOverride(bool on) {
    m_override->setChecked(on);
}

SheetLayout TagDesigner::sheet() const {
    const auto layout = sheetLayout(QSizeF(m_template.widthMm, m_template.heightMm),
                                    Paper(m_paper->currentData().toInt()), m_perPage->value());
    return layout ? layout.value() : SheetLayout{};
}

void TagDesigner::scheduleLayout() {
    m_layoutTimer->start();
}

void TagDesigner::relayout() {
    m_layoutTimer->stop();
    const Project& project = m_document->project();
    const auto items = m_template.symbology == Symbology::Aruco ? PlatePicker::Items::SwitchingNodes
                                                                : PlatePicker::Items::Pois;
    if (m_picker->items() != items || m_picker->topLevelItemCount() == 0) {
        const QSignalBlocker blocker(m_picker);
        m_picker->setProject(project, items);
    }
    const QStringList ids = m_picker->checkedIds();
    m_batch = items == PlatePicker::Items::SwitchingNodes
                  ? layoutCeilingMarkers(project, m_document->filePath(), m_template, ids)
                  : layoutDoorplates(project, m_document->filePath(), m_template, ids);
    ++m_generation;
    m_currentPlate = std::clamp(m_currentPlate, 0, std::max(0, int(m_batch.plates.size()) - 1));
    startVerification();
    fillTable();
    showCurrent();
}

void TagDesigner::startVerification() {
    if (m_watcher.isRunning()) {
        m_watcher.cancel();
        m_watcher.waitForFinished();
    }
    m_verifying = m_batch.plates;
    m_verifyingGeneration = m_generation;
    m_watcher.setFuture(QtConcurrent::map(m_verifying, [](Doorplate& plate) { verifyPlate(plate); }));
}

void TagDesigner::verificationFinished() {
    if (m_watcher.isCanceled() || m_verifyingGeneration != m_generation ||
        m_verifying.size() != m_batch.plates.size())
        return;
    for (std::size_t i = 0; i < m_verifying.size(); ++i)
        m_batch.plates[i].verification = m_verifying[i].verification;
    m_verifyingGeneration = -1;
    fillTable();
    showCurrent();
}

int TagDesigner::verifyNow() {
    if (m_layoutTimer->isActive())
        relayout();
    if (m_verifyingGeneration == m_generation) {
        m_watcher.waitForFinished();
        verificationFinished();
    }
    if (std::any_of(m_batch.plates.begin(), m_batch.plates.end(), [](const Doorplate& p) {
            return p.verification.status == PlateVerification::Status::Unchecked;
        })) {
        verifyPlates(m_batch.plates);
        fillTable();
        showCurrent();
    }
    return int(std::count_if(m_batch.plates.begin(), m_batch.plates.end(), [](const Doorplate& p) {
        return !p.printable() || p.verification.status != PlateVerification::Status::Passed;
    }));
}

QString TagDesigner::printRefusal() {
    verifyNow();
    if (!m_batch.errors.isEmpty())
        return tr("The template “%1” cannot be used: %2")
            .arg(m_template.name, m_batch.errors.join(QStringLiteral("; ")));
    if (m_batch.plates.empty())
        return tr("Nothing to print: tick the places on the left.");
    const auto layout = sheetLayout(QSizeF(m_template.widthMm, m_template.heightMm),
                                    Paper(m_paper->currentData().toInt()), m_perPage->value());
    if (!layout)
        return layout.error().message;
    QStringList cannot, failed;
    for (const Doorplate& p : m_batch.plates) {
        if (!p.printable())
            cannot << tr("%1: %2").arg(p.label, p.errors.join(QStringLiteral("; ")));
        else if (p.verification.status != PlateVerification::Status::Passed)
            failed << tr("%1: %2").arg(p.label, p.verification.message);
    }
    if (!cannot.isEmpty())
        return tr("%n plate(s) cannot be printed (%1). Untick them or change the template.", nullptr,
                  int(cannot.size()))
            .arg(cannot.join(QStringLiteral("; ")));
    if (!failed.isEmpty() && !m_override->isChecked())
        return tr("%n code(s) failed verification (%1); printing refused. Tick “Print anyway when codes "
                  "fail” to "
                  "print them marked.",
                  nullptr, int(failed.size()))
            .arg(failed.join(QStringLiteral("; ")));
    return {};
}

bool TagDesigner::printTo(QPrinter* printer) {
    if (const QString refusal = printRefusal(); !refusal.isEmpty()) {
        setStatus(refusal);
        return false;
    }
    const SheetLayout layout = sheet();
    printer->setFullPage(true);
    printer->setPageLayout(QPageLayout(pageSize(layout.paper),
                                       layout.landscape ? QPageLayout::Landscape : QPageLayout::Portrait,
                                       QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter));
    QPainter painter;
    if (!painter.begin(printer)) {
        setStatus(tr("The printer cannot be opened."));
        return false;
    }
    painter.setTransform(millimetresToDevice(*printer));
    std::vector<const Doorplate*> plates;
    for (const Doorplate& p : m_batch.plates)
        plates.push_back(&p);
    const int pages = layout.pageCount(int(plates.size()));
    for (int page = 0; page < pages; ++page) {
        if (page > 0)
            printer->newPage();
        const auto first = plates.begin() + std::ptrdiff_t(page) * layout.perPage;
        const auto last =
            plates.begin() + std::min<std::ptrdiff_t>(std::ptrdiff_t(plates.size()),
                                                      std::ptrdiff_t(page + 1) * layout.perPage);
        paintSheet(painter, layout, std::vector<const Doorplate*>(first, last));
    }
    painter.end();
    setStatus(
        tr("Sent %1 plate(s) on %2 page(s) to %3, the code on its %4 dpi dot grid.")
            .arg(plates.size())
            .arg(pages)
            .arg(printer->outputFileName().isEmpty() ? printer->printerName() : printer->outputFileName())
            .arg(printer->resolution()));
    return true;
}

bool TagDesigner::exportPdf(const QString& path) {
    if (const QString refusal = printRefusal(); !refusal.isEmpty()) {
        setStatus(refusal);
        return false;
    }
    std::vector<const Doorplate*> plates;
    for (const Doorplate& p : m_batch.plates)
        plates.push_back(&p);
    const QString title = tr("%1 – %2").arg(m_document->project().name, m_template.name);
    if (Status s = writeDoorplatePdf(path, plates, sheet(), 600, title)) {
        setStatus(s->toString());
        return false;
    }
    setStatus(tr("Wrote %1: %2 plate(s) on %3 page(s).")
                  .arg(path)
                  .arg(plates.size())
                  .arg(sheet().pageCount(int(plates.size()))));
    Q_EMIT exported(path);
    return true;
}

void TagDesigner::print() {
    if (const QString refusal = printRefusal(); !refusal.isEmpty()) {
        setStatus(refusal);
        return;
    }
    QPrinter printer(QPrinter::HighResolution);
    QPrintDialog dialog(&printer, this);
    dialog.setWindowTitle(tr("Print doorplates"));
    if (dialog.exec() == QDialog::Accepted)
        printTo(&printer);
}

void TagDesigner::exportPdfInteractively() {
    if (const QString refusal = printRefusal(); !refusal.isEmpty()) {
        setStatus(refusal);
        return;
    }
    const QString folder =
        m_document->filePath().isEmpty() ? QString() : QFileInfo(m_document->filePath()).absolutePath();
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export doorplates"), folder + QStringLiteral("/doorplates.pdf"), tr("PDF (*.pdf)"));
    if (!path.isEmpty())
        exportPdf(path);
}

void TagDesigner::fillTable() {
    const QSignalBlocker blocker(m_table);
    m_table->setRowCount(int(m_batch.plates.size()));
    const ReferenceCamera camera;
    int verified = 0, failed = 0, checking = 0;
    for (int row = 0; row < int(m_batch.plates.size()); ++row) {
        const Doorplate& p = m_batch.plates[std::size_t(row)];
        QString check, details;
        QColor tint;
        if (!p.printable()) {
            check = tr("✗ cannot print");
            details = p.errors.join(QStringLiteral("; "));
            tint = QColor(0xf8, 0xd7, 0xd7);
            ++failed;
        } else if (p.verification.status == PlateVerification::Status::Unchecked) {
            check = tr("checking…");
            ++checking;
        } else if (p.verification.status == PlateVerification::Status::Passed) {
            check = tr("✓ verified");
            details = p.verification.message;
            ++verified;
        } else {
            check = tr("✗ failed");
            details = p.verification.message;
            tint = QColor(0xf8, 0xd7, 0xd7);
            ++failed;
        }
        if (!p.warnings.isEmpty())
            details += (details.isEmpty() ? QString() : QStringLiteral(" — ")) +
                       p.warnings.join(QStringLiteral("; "));
        const ScanRange range =
            p.printable() ? scanRange(p.moduleMm(), p.quietZoneMm().width(), camera) : ScanRange{};
        const QStringList cells{
            p.label,
            p.symbol.isNull() ? QStringLiteral("—") : p.symbol.description,
            p.symbol.isNull() ? QStringLiteral("—") : tr("%1 mm").arg(p.moduleMm(), 0, 'f', 2),
            p.symbol.isNull()
                ? QStringLiteral("—")
                : tr("%1 – %2 m").arg(range.nearestM, 0, 'f', 2).arg(range.farthestM, 0, 'f', 2),
            check,
            details};
        for (int c = 0; c < ColumnCount; ++c) {
            auto* item = new QTableWidgetItem(cells[c]);
            if (tint.isValid())
                item->setBackground(tint);
            if (c == RangeColumn)
                item->setToolTip(
                    tr("Nearest: the code and its quiet zone fill the height of a %1×%2 camera image "
                       "(%3° field of view); farthest: a module still covers %4 pixels.")
                        .arg(camera.widthPx)
                        .arg(camera.heightPx)
                        .arg(camera.horizontalFovDeg)
                        .arg(camera.minPixelsPerModule));
            m_table->setItem(row, c, item);
        }
    }
    m_table->resizeColumnsToContents();
    if (m_currentPlate < m_table->rowCount())
        m_table->selectRow(m_currentPlate);

    QStringList status;
    if (!m_batch.errors.isEmpty())
        status << tr("The template cannot be used: %1").arg(m_batch.errors.join(QStringLiteral("; ")));
    status << m_batch.warnings;
    if (m_batch.errors.isEmpty()) {
        const SheetLayout layout = sheet();
        status << tr("%1 plate(s): %2 verified, %3 failed%4; %5 page(s) of %6, %7 to a page.")
                      .arg(m_batch.plates.size())
                      .arg(verified)
                      .arg(failed)
                      .arg(checking > 0 ? tr(", %1 being checked").arg(checking) : QString())
                      .arg(layout.pageCount(int(m_batch.plates.size())))
                      .arg(m_paper->currentText())
                      .arg(layout.perPage);
    }
    m_status->setText(status.join(QLatin1Char('\n')));
}

void TagDesigner::showCurrent() {
    if (!m_batch.errors.isEmpty()) {
        m_preview->clear(tr("The template cannot be used:\n%1").arg(m_batch.errors.join(QLatin1Char('\n'))));
        return;
    }
    if (m_batch.plates.empty()) {
        m_preview->clear(tr("Tick the places to print on the left."));
        return;
    }
    if (m_view->currentIndex() == 0) {
        m_preview->showPlate(m_batch.plates[std::size_t(m_currentPlate)]);
        return;
    }
    const SheetLayout layout = sheet();
    if (layout.perPage == 0) {
        m_preview->clear(tr("The plate does not fit on %1.").arg(m_paper->currentText()));
        return;
    }
    const int pageIndex = m_currentPlate / layout.perPage;
    std::vector<const Doorplate*> page;
    for (int i = pageIndex * layout.perPage;
         i < int(m_batch.plates.size()) && int(page.size()) < layout.perPage; ++i)
        page.push_back(&m_batch.plates[std::size_t(i)]);
    m_preview->showSheet(layout, page);
}

void TagDesigner::setStatus(const QString& text) {
    m_status->setText(text);
    Q_EMIT statusMessage(text);
}

} // namespace waymark
