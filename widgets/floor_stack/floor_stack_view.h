#pragma once

#include "floor_stack_scene.h"

#include <QWidget>

#include <memory>

class QCheckBox;
class QLabel;
class QSlider;

namespace waymark {

class Document;
class VtkGlWidget;

/// The floor stack as a widget: the VTK view of a Document's floors (see FloorStackScene), with camera
/// presets, a vertical exaggeration slider (1 = true scale), map opacity and label switches. It follows
/// Document::changed item by item. Clicking a POI's pin emits poiPicked with its id.
///
/// Hosting: a dock of the main window, e.g. `addDockWidget(Qt::RightDockWidgetArea, dock)` with this as
/// the dock's widget; connect poiPicked to the editor's selection and the editor's selection to
/// setSelectedPoi; give routes (the topology's legs) to setRoute.
class FloorStackView : public QWidget {
    Q_OBJECT

public:
    explicit FloorStackView(Document* document, QWidget* parent = nullptr);
    ~FloorStackView() override;

    /// Draws a route through the floors; an empty route clears it.
    void setRoute(std::vector<StackRouteLeg> route);
    void setSelectedPoi(const QString& poiId);
    void setRobots(std::vector<StackRobot> robots);
    /// A pressure or temperature layer over a map's plane (null removes it); see FloorStackScene.
    void setQuantityLayer(const QString& mapId, const QuantityGrid* grid, MapQuantity quantity);
    void setCamera(CameraPreset preset);
    void setExaggeration(double factor);
    double exaggeration() const;

    /// The POI whose pin is at a point of the view (VTK display coordinates: device pixels, y up).
    QString poiAt(int x, int y) const;

    FloorStackScene& scene() { return *m_scene; }
    VtkGlWidget* glWidget() const { return m_gl; }

Q_SIGNALS:
    void poiPicked(const QString& poiId);

private:
    void applyOptions();

    Document* m_document;
    VtkGlWidget* m_gl;
    std::unique_ptr<FloorStackScene> m_scene;
    QSlider* m_exaggeration;
    QLabel* m_exaggerationLabel;
    QSlider* m_opacity;
    QCheckBox* m_unknownClear;
    QCheckBox* m_labels;
    CameraPreset m_camera = CameraPreset::Isometric;
};

} // namespace waymark
