#pragma once

#include "model/pressure_map.h"
#include "model/result.h"

#include <QDialog>

#include <optional>

class QComboBox;
class QLabel;
class QLineEdit;
class QSlider;

namespace waymark {

class MapScene;

/// Asks for a pressure log, the robot's path (TUM) and optionally a reference barometer's log, makes
/// the pressure or temperature map of the scene's map from them (thesis §4.5) and shows it as the scene's
/// layer, with its opacity. Problems are shown in the dialog, never a crash.
class PressureLayerDialog : public QDialog {
    Q_OBJECT

public:
    PressureLayerDialog(MapScene* scene, QWidget* parent = nullptr);

    /// Reads the files, builds the layer and puts it on the scene; the error when something cannot be read.
    Status load(const QString& logPath, const QString& trajectoryPath, const QString& referencePath,
                MapQuantity quantity);
    /// What load() built last.
    const std::optional<PressureMap>& layer() const { return m_layer; }

private:
    MapScene* m_scene;
    QLineEdit* m_log;
    QLineEdit* m_trajectory;
    QLineEdit* m_reference;
    QComboBox* m_quantity;
    QSlider* m_opacity;
    QLabel* m_status;
    std::optional<PressureMap> m_layer;
};

} // namespace waymark
