#pragma once

#include "selection_model.h"

#include "model/geometry.h"

#include <QGraphicsView>
#include <QTimer>

#include <optional>

namespace waymark {

class MapScene;
struct RobotMarker;
struct ScaleBar;
class ToolManager;

/// The view of one local map: wheel zoom at the cursor from the whole map down to single cells, pan
/// with the middle button or space + drag, fit; a scale bar; the cursor's cell and metric position
/// reported for the status bar. Other mouse and key input goes to the active tool.
class MapView : public QGraphicsView {
    Q_OBJECT

public:
    static constexpr double kMaxPixelsPerCell = 64.0;
    static constexpr int kMaxLabelledAnnotations = 150;
    /// How near (view pixels) a right-click must be to a robot's centre to be about it (its body's radius
    /// is 10 px, its nose 17 px).
    static constexpr double kRobotHitRadius = 16.0;

    explicit MapView(QWidget* parent = nullptr);

    void setMapScene(MapScene* scene);
    MapScene* mapScene() const;
    void setToolManager(ToolManager* tools);

    double pixelsPerCell() const;
    /// Zooms by `factor` keeping the scene point under `viewPos` in place.
    void zoomBy(double factor, const QPoint& viewPos);
    void zoomIn();
    void zoomOut();
    void fitMap();
    /// Centres the view on a map-frame point.
    void centerOnMapPoint(const Point2D& p);

    /// Lays the labels of the markers in and near the view out again so that none covers another:
    /// the selection and the marker under the cursor first, then robots, POIs and switching nodes; a
    /// label with no free side around its marker is hidden. Runs on every zoom and scroll, and soon after
    /// the scene's markers change.
    void layoutLabels();
    /// The scale bar drawn over the map, in viewport pixels.
    ScaleBar scaleBar() const;

Q_SIGNALS:
    /// The cursor's place on the map: map-frame metres, the cell and its value when inside the grid.
    void cursorMoved(const QString& description);
    void zoomChanged(double pixelsPerCell);
    /// A right-click on a live robot: the window offers what can be done with it.
    void robotMenuRequested(const QString& robotId, const QPoint& globalPos);

protected:
    void wheelEvent(QWheelEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void leaveEvent(QEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void drawForeground(QPainter* painter, const QRectF& rect) override;
    void paintEvent(QPaintEvent* event) override;

private:
    void reportCursor(const QPoint& viewPos);
    /// Labels when few annotations are in view, compact markers when many are.
    void updateAnnotationDetail();
    /// The robot whose body is within kRobotHitRadius of a viewport point, the nearest; null if none.
    const RobotMarker* robotAt(const QPoint& viewPos) const;
    /// Notes the marker under the cursor; its label is shown whatever it covers.
    void updateHover(const QPoint& viewPos);
    double minPixelsPerCell() const;

    ToolManager* m_tools = nullptr;
    bool m_spaceHeld = false;
    bool m_keepFitted = false; ///< refit on resize until the user zooms or pans
    std::optional<QPoint> m_panFrom;
    bool m_compactAnnotations = false; ///< too many markers in view for labels
    QTimer m_labelLayout;              ///< gathers the scene's changes into one layout
    std::optional<ObjectRef> m_hoveredAnnotation;
    QString m_hoveredRobot;
};

} // namespace waymark
