#pragma once

#include "model/pressure_map.h"
#include "model/result.h"

#include <QDialog>

#include <optional>

class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSlider;

namespace waymark {

class MapScene;

/// Asks for a pressure log, the robot's path (TUM) and optionally a reference barometer's log, makes
/// the pressure or temperature map of the scene's map from them (thesis §4.5) and shows it as the scene's
/// layer, with its opacity. Its elevator candidates are listed; one can become an elevator connector
/// with its switching nodes in one undo step. Problems are shown in the dialog, never a crash.
class PressureLayerDialog : public QDialog {
    Q_OBJECT

public:
    PressureLayerDialog(MapScene* scene, QWidget* parent = nullptr);

    /// Reads the files, builds the layer and puts it on the scene; the error when something cannot be read.
    Status load(const QString& logPath, const QString& trajectoryPath, const QString& referencePath,
                MapQuantity quantity);
    /// What load() built last.
    const std::optional<PressureMap>& layer() const { return m_layer; }
    double opacity() const;
    /// What the layer load() built shows.
    MapQuantity quantity() const { return m_layerQuantity; }

    /// Makes elevator candidate `index` of the layer an elevator connector (planElevatorFromCandidate,
    /// one undo step); the error, or what was done, is shown in the dialog.
    Status makeElevator(int index);

Q_SIGNALS:
    /// A layer was built for the scene's map, or its opacity changed.
    void layerChanged(const QString& mapId);

private:
    void showCandidates();

    MapScene* m_scene;
    QLineEdit* m_log;
    QLineEdit* m_trajectory;
    QLineEdit* m_reference;
    QComboBox* m_quantity;
    QSlider* m_opacity;
    QLabel* m_status;
    QListWidget* m_candidates;
    QPushButton* m_makeElevator;
    std::optional<PressureMap> m_layer;
    MapQuantity m_layerQuantity = MapQuantity::Pressure;
    Segmentation m_segmentation; ///< of the log the layer came from (the candidates' floors)
};

} // namespace waymark
