#pragma once

#include "io/doorplate.h"
#include "io/doorplate_sheet.h"

#include <QFutureWatcher>
#include <QWidget>

#include <vector>

class QAction;
class QCheckBox;
class QComboBox;
class QLabel;
class QPrinter;
class QSpinBox;
class QTableWidget;
class QTimer;

namespace waymark {

class Document;
class PlatePicker;
class PlatePreview;
class TemplateEditor;

/// The doorplate designer: pick POIs (or a floor's, or a map's) or, with an ArUco template, switching
/// nodes; edit the template (every edit undoable through the Document); see each plate or a whole sheet at
/// true size with rulers; every plate verified in the background (rendered at 300 dpi, decoded again);
/// print through the system dialog or export a PDF, refused while a code fails unless overridden.
///
/// Host it in a dialog or a dock; it reads and edits only through `document`.
class TagDesigner : public QWidget {
    Q_OBJECT

public:
    explicit TagDesigner(Document* document, QWidget* parent = nullptr);
    ~TagDesigner() override;

    /// The template being edited: one of the project's, or a built-in one until it is first edited
    /// (then it is added to the project, in the same undo step).
    const DoorplateTemplate& currentTemplate() const { return m_template; }
    void selectTemplate(const QString& id);
    /// The plates for the ticked items, laid out with the current template (and verified, once done).
    const DoorplateBatch& batch() const { return m_batch; }
    SheetLayout sheet() const;

    void setPaper(Paper paper);
    /// The preview shows the page the current plate is on (true) or the plate alone (false).
    void setSheetView(bool sheet);
    /// Print (or export) even when codes fail verification; plates that cannot be printed never are.
    void setOverride(bool on);

    /// Verifies every plate now (waiting for it) and returns how many fail.
    int verifyNow();
    /// What printing or exporting now would refuse, or empty when it may go ahead.
    QString printRefusal();
    /// Prints every page to `printer` (the printer's own resolution sets the dot grid). Returns false and
    /// says why (statusMessage) when refused.
    bool printTo(QPrinter* printer);
    /// Writes every page to a PDF with the code on a 600 dpi dot grid. Returns false and says why.
    bool exportPdf(const QString& path);

    PlatePicker* picker() const { return m_picker; }
    TemplateEditor* templateEditor() const { return m_editor; }
    PlatePreview* preview() const { return m_preview; }
    QTableWidget* plateTable() const { return m_table; }

public Q_SLOTS:
    /// Opens the system print dialog (QPrintDialog, CUPS on Linux).
    void print();
    /// Asks for a file name and exports the PDF.
    void exportPdfInteractively();

Q_SIGNALS:
    /// Something the host may show in its status bar.
    void statusMessage(const QString& text);
    /// A PDF was written.
    void exported(const QString& path);

private:
    void buildUi();
    void reloadTemplates();
    void templateEdited(const DoorplateTemplate& t, const QString& what);
    void scheduleLayout();
    void relayout();
    void startVerification();
    void verificationFinished();
    void fillTable();
    void showCurrent();
    void setStatus(const QString& text);
    std::vector<DoorplateTemplate> availableTemplates() const;

    Document* m_document;
    DoorplateTemplate m_template;
    DoorplateBatch m_batch;
    int m_generation = 0;   ///< bumped on every relayout; verification of an older one is dropped
    int m_currentPlate = 0; ///< in m_batch.plates

    std::vector<Doorplate> m_verifying; ///< the copy the background verification works on
    int m_verifyingGeneration = -1;
    QFutureWatcher<void> m_watcher;

    PlatePicker* m_picker = nullptr;
    TemplateEditor* m_editor = nullptr;
    PlatePreview* m_preview = nullptr;
    QTableWidget* m_table = nullptr;
    QComboBox* m_templates = nullptr;
    QComboBox* m_paper = nullptr;
    QSpinBox* m_perPage = nullptr;
    QComboBox* m_view = nullptr;
    QComboBox* m_zoom = nullptr;
    QCheckBox* m_override = nullptr;
    QCheckBox* m_quietZone = nullptr;
    QLabel* m_status = nullptr;
    QTimer* m_layoutTimer = nullptr;
};

} // namespace waymark
