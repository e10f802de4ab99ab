#pragma once

#include "model/floor_import.h"
#include "model/floor_segmentation.h"
#include "model/pressure_drift.h"

#include <QDialog>

#include <optional>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QTableWidget;

namespace waymark {

class Document;
class PressurePlot;

/// Import a barometric pressure log, check the segmentation on the plot, and accept its floors into
/// the project as one undoable step (planFloorImport / applyFloorImport). The log files are read by
/// io/ (readPressureLog); the dialog only shows what came out and lets the user change the method and
/// its parameters, name the floors and pick, per detected floor, an existing floor to update.
///
/// Hosting: a "Floors from pressure log…" action of the main window's Project menu:
/// `FloorImportDialog dialog(document, this); dialog.exec();` — accepting applies the floors.
class FloorImportDialog : public QDialog {
    Q_OBJECT

public:
    explicit FloorImportDialog(Document* document, QWidget* parent = nullptr);

    /// Reads a log (as the Browse buttons do); false with the problem shown when it cannot be read.
    bool loadLog(const QString& path);
    bool loadReference(const QString& path);
    void setParameters(const SegmentationParameters& parameters);

    const Segmentation* segmentation() const { return m_segmentation ? &*m_segmentation : nullptr; }
    /// What accepting would do, with the names and targets as the table shows them.
    FloorImport plan() const;
    PressurePlot* plot() const { return m_plot; }
    QString problem() const;

    void accept() override;

private:
    void analyse();
    void fillTable();

    Document* m_document;
    std::optional<PressureSeries> m_log;
    std::optional<PressureSeries> m_reference;
    std::optional<DriftCorrection> m_drift;
    std::optional<Segmentation> m_segmentation;
    SegmentationParameters m_parameters;
    QLineEdit* m_logPath;
    QLineEdit* m_referencePath;
    QLineEdit* m_referenceName;
    QComboBox* m_method;
    QDoubleSpinBox* m_k;
    QDoubleSpinBox* m_sameFloor;
    QDoubleSpinBox* m_minPlateau;
    PressurePlot* m_plot;
    QTableWidget* m_table;
    QLabel* m_notes;
    QPushButton* m_acceptButton = nullptr;
};

} // namespace waymark
