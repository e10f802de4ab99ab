#pragma once

#include "io/exploration_run.h"
#include "io/run_annotation.h"
#include "io/run_scanner.h"
#include "model/annotation_plan.h"

#include <QDialog>
#include <QPointer>

#include <atomic>
#include <memory>
#include <optional>

class QComboBox;
class QDialogButtonBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableWidget;
class QThread;

namespace waymark {

class ExplorationOverlayItem;
class MainWindow;

/// Project → Annotate from Exploration Run…: reads a run, scans its frames in the background (progress,
/// cancel), shows on the map the robot's path, the rays of every sighting and each code's fused pose with
/// its uncertainty, lists what each code would do (each can be left out), and applies the accepted ones
/// as one undo step.
class AnnotateRunDialog : public QDialog {
    Q_OBJECT

public:
    explicit AnnotateRunDialog(MainWindow* window);
    ~AnnotateRunDialog() override;

    /// Starts the scan of the run in `folder` on map `mapId` (what the Scan button does).
    void scan(const QString& folder, const QString& mapId);
    bool isScanning() const { return m_thread != nullptr; }
    void cancelScan();
    /// The plans of the last scan, in the table's order.
    const std::vector<PlannedAnnotation>& plans() const { return m_plans; }
    void setAccepted(int row, bool accepted);
    /// Applies the accepted plans; returns how many objects changed.
    int apply();
    QTableWidget* table() const { return m_table; }
    ExplorationOverlayItem* overlayItem() const;

Q_SIGNALS:
    void scanFinished(bool ok);

private:
    struct Outcome {
        std::optional<ExplorationRun> run;
        std::optional<RunScan> scan;
        RunFindings findings;
        QString error;
    };
    void onScanDone();
    void fillTable();
    void showOverlay();
    void removeOverlay();
    ScanOptions scanOptions() const;

    MainWindow* m_window;
    QLineEdit* m_folder;
    QComboBox* m_map;
    QDoubleSpinBox* m_codeWidth;
    QDoubleSpinBox* m_markerWidth;
    QDoubleSpinBox* m_standoff;
    QPushButton* m_scanButton;
    QProgressBar* m_progress;
    QLabel* m_summary;
    QTableWidget* m_table;
    QDialogButtonBox* m_buttons;
    QPushButton* m_applyButton;

    QThread* m_thread = nullptr;
    std::atomic<int> m_done{0};
    std::atomic<int> m_total{0};
    std::atomic<bool> m_cancel{false};
    std::shared_ptr<Outcome> m_outcome;
    QString m_mapId;
    std::optional<ExplorationRun> m_run;
    std::optional<RunScan> m_scan;
    RunFindings m_findings;
    std::vector<PlannedAnnotation> m_plans;
    QPointer<ExplorationOverlayItem> m_overlay;
};

} // namespace waymark
