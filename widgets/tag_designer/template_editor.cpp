#include "template_editor.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFontComboBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

namespace waymark {

namespace {

QFormLayout* addGroup(QVBoxLayout* layout, const QString& title) {
    auto* box = new QGroupBox(title);
    auto* form = new QFormLayout(box);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    layout->addWidget(box);
    return form;
}

} // namespace

TemplateEditor::TemplateEditor(QWidget* parent)
    : QWidget(parent) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);

    QFormLayout* plate = addGroup(layout, tr("Plate"));
    m_name = new QLineEdit;
    m_fields[QStringLiteral("name")] = m_name;
    plate->addRow(tr("Name"), m_name);
    connect(m_name, &QLineEdit::editingFinished, this, [this] {
        change(QStringLiteral("name"), [this](DoorplateTemplate& t) { t.name = m_name->text(); });
    });
    addLength(plate, tr("Width"), QStringLiteral("plate width"), 20, 1000, &DoorplateTemplate::widthMm);
    addLength(plate, tr("Height"), QStringLiteral("plate height"), 20, 1000, &DoorplateTemplate::heightMm);
    addLength(plate, tr("Left margin"), QStringLiteral("left margin"), 0, 500,
              &DoorplateTemplate::marginLeftMm);
    addLength(plate, tr("Top margin"), QStringLiteral("top margin"), 0, 500, &DoorplateTemplate::marginTopMm);
    addLength(plate, tr("Right margin"), QStringLiteral("right margin"), 0, 500,
              &DoorplateTemplate::marginRightMm);
    addLength(plate, tr("Bottom margin"), QStringLiteral("bottom margin"), 0, 500,
              &DoorplateTemplate::marginBottomMm);
    addLength(plate, tr("Header band"), QStringLiteral("header height"), 0, 500,
              &DoorplateTemplate::headerHeightMm);

    QFormLayout* code = addGroup(layout, tr("Code"));
    m_symbology = new QComboBox;
    m_symbology->addItem(tr("Data Matrix (doorplates)"), QVariant::fromValue(int(Symbology::DataMatrix)));
    m_symbology->addItem(tr("QR Code (doorplates)"), QVariant::fromValue(int(Symbology::Qr)));
    m_symbology->addItem(tr("ArUco (ceiling markers)"), QVariant::fromValue(int(Symbology::Aruco)));
    m_fields[QStringLiteral("symbology")] = m_symbology;
    code->addRow(tr("Symbology"), m_symbology);
    connect(m_symbology, &QComboBox::activated, this, [this](int) {
        change(QStringLiteral("symbology"),
               [this](DoorplateTemplate& t) { t.symbology = Symbology(m_symbology->currentData().toInt()); });
    });
    addLength(code, tr("Width"), QStringLiteral("code width"), 5, 1000, &DoorplateTemplate::codeWidthMm);
    addLength(code, tr("Left edge"), QStringLiteral("code position"), 0, 1000, &DoorplateTemplate::codeXMm);
    addLength(code, tr("Top edge"), QStringLiteral("code position"), 0, 1000, &DoorplateTemplate::codeYMm);
    m_quietZone = new QSpinBox;
    m_quietZone->setRange(1, 10);
    m_quietZone->setSuffix(tr(" modules"));
    m_fields[QStringLiteral("quiet zone")] = m_quietZone;
    code->addRow(tr("Quiet zone"), m_quietZone);
    connect(m_quietZone, &QSpinBox::valueChanged, this, [this](int v) {
        change(QStringLiteral("quiet zone"), [v](DoorplateTemplate& t) { t.quietZoneModules = v; });
    });
    m_payload = new QComboBox;
    m_payload->addItem(tr("The whole contact (phones)"), toString(CodePayload::Full));
    m_payload->addItem(tr("Name and Waymark fields (robots read it from further)"),
                       toString(CodePayload::Compact));
    m_fields[QStringLiteral("code payload")] = m_payload;
    code->addRow(tr("Code carries"), m_payload);
    connect(m_payload, &QComboBox::activated, this, [this](int) {
        change(QStringLiteral("code payload"), [this](DoorplateTemplate& t) {
            t.codePayload = *codePayloadFromString(m_payload->currentData().toString());
        });
    });
    m_dataMatrixSize = new QComboBox;
    m_dataMatrixSize->addItem(tr("Smallest square that fits"), DataMatrixSize{}.toString());
    m_dataMatrixSize->addItem(tr("Smallest rectangle that fits"),
                              DataMatrixSize{DataMatrixSize::Mode::SmallestRectangle, 0, 0}.toString());
    for (const DataMatrixSize& s : DataMatrixSize::all())
        m_dataMatrixSize->addItem(QStringLiteral("%1 × %2").arg(s.rows).arg(s.cols), s.toString());
    m_fields[QStringLiteral("Data Matrix size")] = m_dataMatrixSize;
    code->addRow(tr("Data Matrix size"), m_dataMatrixSize);
    connect(m_dataMatrixSize, &QComboBox::activated, this, [this](int) {
        change(QStringLiteral("Data Matrix size"), [this](DoorplateTemplate& t) {
            t.dataMatrixSize = *DataMatrixSize::fromString(m_dataMatrixSize->currentData().toString());
        });
    });
    m_qrLevel = new QComboBox;
    for (auto [level, label] : {std::pair{QrErrorCorrection::Low, tr("L (7 %)")},
                                {QrErrorCorrection::Medium, tr("M (15 %)")},
                                {QrErrorCorrection::Quartile, tr("Q (25 %)")},
                                {QrErrorCorrection::High, tr("H (30 %)")}})
        m_qrLevel->addItem(label, toString(level));
    m_fields[QStringLiteral("QR error correction")] = m_qrLevel;
    code->addRow(tr("QR error correction"), m_qrLevel);
    connect(m_qrLevel, &QComboBox::activated, this, [this](int) {
        change(QStringLiteral("QR error correction"), [this](DoorplateTemplate& t) {
            t.qrErrorCorrection = *qrErrorCorrectionFromString(m_qrLevel->currentData().toString());
        });
    });
    m_dictionary = new QComboBox;
    for (const ArucoDictionaryInfo& d : arucoDictionaries())
        m_dictionary->addItem(tr("%1 (%2 markers)").arg(QLatin1String(d.name)).arg(d.markers),
                              QLatin1String(d.name));
    m_fields[QStringLiteral("ArUco dictionary")] = m_dictionary;
    code->addRow(tr("ArUco dictionary"), m_dictionary);
    connect(m_dictionary, &QComboBox::activated, this, [this](int) {
        change(QStringLiteral("ArUco dictionary"),
               [this](DoorplateTemplate& t) { t.arucoDictionary = m_dictionary->currentData().toString(); });
    });

    QFormLayout* text = addGroup(layout, tr("Text"));
    auto* shown = new QWidget;
    auto* shownLayout = new QVBoxLayout(shown);
    shownLayout->setContentsMargins(0, 0, 0, 0);
    for (PlateField f : allPlateFields()) {
        auto* box = new QCheckBox(displayName(f));
        m_shown[f] = box;
        m_fields[QStringLiteral("show ") + toString(f)] = box;
        shownLayout->addWidget(box);
        connect(box, &QCheckBox::toggled, this, [this, f](bool on) {
            change(QStringLiteral("fields shown"), [f, on](DoorplateTemplate& t) {
                std::erase(t.fields, f);
                if (on)
                    t.fields.push_back(f);
            });
        });
    }
    text->addRow(tr("Shown"), shown);
    m_font = new QFontComboBox;
    m_fields[QStringLiteral("font")] = m_font;
    text->addRow(tr("Font"), m_font);
    connect(m_font, &QFontComboBox::currentFontChanged, this, [this](const QFont& f) {
        change(QStringLiteral("font"), [f](DoorplateTemplate& t) { t.fontFamily = f.family(); });
    });
    auto points = [&](const QString& label, const QString& what, double DoorplateTemplate::*member) {
        QDoubleSpinBox* spin = addLength(text, label, what, 4, 200, member);
        spin->setSuffix(tr(" pt"));
    };
    points(tr("Name size"), QStringLiteral("name size"), &DoorplateTemplate::titlePt);
    points(tr("Room / tag id size"), QStringLiteral("room size"), &DoorplateTemplate::roomPt);
    points(tr("Text size"), QStringLiteral("text size"), &DoorplateTemplate::bodyPt);

    QFormLayout* look = addGroup(layout, tr("Logo and colour"));
    auto* logoRow = new QWidget;
    auto* logoLayout = new QHBoxLayout(logoRow);
    logoLayout->setContentsMargins(0, 0, 0, 0);
    m_logo = new QLineEdit;
    m_logo->setPlaceholderText(tr("none"));
    m_fields[QStringLiteral("logo")] = m_logo;
    auto* browse = new QPushButton(tr("Choose…"));
    logoLayout->addWidget(m_logo);
    logoLayout->addWidget(browse);
    look->addRow(tr("Logo"), logoRow);
    connect(m_logo, &QLineEdit::editingFinished, this, [this] {
        change(QStringLiteral("logo"),
               [this](DoorplateTemplate& t) { t.logoPath = m_logo->text().trimmed(); });
    });
    connect(browse, &QPushButton::clicked, this, &TemplateEditor::chooseLogo);
    addLength(look, tr("Logo height"), QStringLiteral("logo height"), 1, 500,
              &DoorplateTemplate::logoHeightMm);
    m_colour = new QPushButton;
    m_fields[QStringLiteral("accent colour")] = m_colour;
    look->addRow(tr("Accent colour"), m_colour);
    connect(m_colour, &QPushButton::clicked, this, &TemplateEditor::chooseColour);

    m_problems = new QLabel;
    m_problems->setWordWrap(true);
    m_problems->setStyleSheet(QStringLiteral("color: #b00000"));
    layout->addWidget(m_problems);
    layout->addStretch(1);
}

QDoubleSpinBox* TemplateEditor::addLength(QFormLayout* form, const QString& label, const QString& what,
                                          double min, double max, double DoorplateTemplate::*member) {
    auto* spin = new QDoubleSpinBox;
    spin->setRange(min, max);
    spin->setDecimals(1);
    spin->setSingleStep(0.5);
    spin->setSuffix(tr(" mm"));
    spin->setKeyboardTracking(false);
    form->addRow(label, spin);
    m_lengths.emplace_back(member, spin);
    m_fields.emplace(what, spin); // the first of a pair ("code position": its left edge)
    m_fields[label.toLower() + QStringLiteral(" (") + what + QLatin1Char(')')] = spin;
    connect(spin, &QDoubleSpinBox::valueChanged, this, [this, what, member](double v) {
        change(what, [member, v](DoorplateTemplate& t) { t.*member = v; });
    });
    return spin;
}

QWidget* TemplateEditor::field(const QString& what) const {
    const auto it = m_fields.find(what);
    return it == m_fields.end() ? nullptr : it->second;
}

void TemplateEditor::change(const QString& what, const std::function<void(DoorplateTemplate&)>& apply) {
    if (m_updating)
        return;
    DoorplateTemplate t = m_template;
    apply(t);
    if (t == m_template)
        return;
    m_template = t;
    showProblems();
    Q_EMIT edited(t, what);
}

void TemplateEditor::setTemplate(const DoorplateTemplate& t) {
    m_updating = true;
    m_template = t;
    m_name->setText(t.name);
    for (auto& [member, spin] : m_lengths)
        spin->setValue(t.*member);
    m_symbology->setCurrentIndex(m_symbology->findData(int(t.symbology)));
    m_quietZone->setValue(t.quietZoneModules);
    m_payload->setCurrentIndex(m_payload->findData(toString(t.codePayload)));
    m_dataMatrixSize->setCurrentIndex(m_dataMatrixSize->findData(t.dataMatrixSize.toString()));
    m_qrLevel->setCurrentIndex(m_qrLevel->findData(toString(t.qrErrorCorrection)));
    m_dictionary->setCurrentIndex(m_dictionary->findData(t.arucoDictionary));
    for (auto& [f, box] : m_shown)
        box->setChecked(t.shows(f));
    m_font->setCurrentFont(QFont(t.fontFamily));
    m_logo->setText(t.logoPath);
    m_colour->setText(t.accentColor);
    m_colour->setStyleSheet(QStringLiteral("background: %1; color: white").arg(t.accentColor));
    const bool matrix = t.symbology == Symbology::DataMatrix;
    m_dataMatrixSize->setEnabled(matrix);
    m_qrLevel->setEnabled(t.symbology == Symbology::Qr);
    m_dictionary->setEnabled(t.symbology == Symbology::Aruco);
    m_updating = false;
    showProblems();
}

void TemplateEditor::showProblems() {
    const QStringList problems = templateProblems(m_template);
    m_problems->setText(
        problems.isEmpty()
            ? QString()
            : tr("This template cannot be printed:\n• %1").arg(problems.join(QStringLiteral("\n• "))));
}

void TemplateEditor::chooseLogo() {
    const QString path = QFileDialog::getOpenFileName(this, tr("Logo for the plates"), m_projectFolder,
                                                      tr("Images (*.svg *.png *.jpg *.jpeg)"));
    if (path.isEmpty())
        return;
    const QString stored = m_projectFolder.isEmpty() ? path : QDir(m_projectFolder).relativeFilePath(path);
    m_logo->setText(stored);
    change(QStringLiteral("logo"), [stored](DoorplateTemplate& t) { t.logoPath = stored; });
}

void TemplateEditor::chooseColour() {
    const QColor colour = QColorDialog::getColor(QColor(m_template.accentColor), this, tr("Accent colour"));
    if (colour.isValid())
        change(QStringLiteral("accent colour"),
               [colour](DoorplateTemplate& t) { t.accentColor = colour.name(QColor::HexRgb); });
}

} // namespace waymark
