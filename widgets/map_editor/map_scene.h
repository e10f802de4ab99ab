#pragma once

#include "selection_model.h"

#include "io/grid_image.h"
#include "model/document.h"
#include "model/pressure_map.h"

#include <QGraphicsScene>
#include <QHash>
#include <QTransform>

#include <vector>

#include <optional>

namespace waymark {

class AnnotationItem;
class GridLayerItem;
class QuantityLayerItem;
class RobotLayerItem;
struct RobotMarker;
class TopologyOverlayItem;

/// The scene of one local map: its grid, one item per POI and switching node placement on it, and the
/// local topology overlay. Scene units are cells (y down, as the map image); items follow the document's
/// change signals one by one — nothing is rebuilt on an edit.
class MapScene : public QGraphicsScene {
    Q_OBJECT

public:
    MapScene(Document* document, SelectionModel* selection, const QString& mapId, QObject* parent = nullptr);
    ~MapScene() override;

    Document* document() const { return m_document; }
    SelectionModel* selection() const { return m_selection; }
    const QString& mapId() const { return m_mapId; }
    const LocalMap* map() const;
    /// Null when the map's grid could not be loaded.
    GridLayerItem* gridLayer() const { return m_gridLayer; }
    TopologyOverlayItem* topologyOverlay() const { return m_topology; }

    AnnotationItem* item(const ObjectRef& ref) const { return m_items.value(refKey(ref)); }
    QList<AnnotationItem*> annotationItems() const { return m_items.values(); }
    /// The pose of an annotation on this map, from the document.
    std::optional<Pose2D> poseOf(const ObjectRef& ref) const;
    /// Puts an item back where the document says it is (after a cancelled preview).
    void resync(const ObjectRef& ref);

    // Map frame (metres, radians) <-> scene (cells, y down; headings counter-clockwise on screen).
    QPointF toScene(const Point2D& p) const { return m_toScene.map(QPointF(p.x, p.y)); }
    Point2D toMap(const QPointF& scenePos) const;
    double toSceneHeading(double mapTheta) const;
    double toMapHeading(double sceneHeading) const;
    /// Metres per scene unit.
    double resolution() const;
    /// The cell value under a scene point, if inside the grid.
    std::optional<std::int8_t> cellValueAt(const QPointF& scenePos) const;

    /// Compact markers (no labels) for every annotation, or full ones.
    void setCompactAnnotations(bool compact);
    /// The local topology of this map, from the global topology: the grid path of every pair of nodes a
    /// robot can travel between (map frame), and the pairs it cannot.
    void setTopologyPaths(const std::vector<std::vector<Point2D>>& reachable,
                          const std::vector<std::pair<Point2D, Point2D>>& unreachable);
    void setTopologyVisible(bool visible);
    bool topologyVisible() const;
    /// The legs of a route that run on this map (map frame), drawn over the grid; empty clears.
    void setRoute(const std::vector<std::vector<Point2D>>& legs);
    bool hasRoute() const;
    QRectF routeBounds() const;

    /// The live robots on this map.
    void setRobots(std::vector<RobotMarker> robots);
    const RobotMarker* robot(const QString& id) const;
    const std::vector<RobotMarker>& robots() const;
    std::size_t robotCount() const;
    RobotLayerItem* robotLayer() const { return m_robots; }
    void setColorScheme(ColorScheme scheme);

    /// A pressure or temperature map over the grid (replacing any before); clearQuantityLayer removes it.
    void setQuantityLayer(const PressureMap& layer, MapQuantity quantity);
    void clearQuantityLayer();
    /// Null when there is none.
    QuantityLayerItem* quantityLayer() const { return m_quantity; }
    void setQuantityLayerVisible(bool visible);
    void setQuantityLayerOpacity(double opacity);

Q_SIGNALS:
    /// The map this scene shows was removed from the project.
    void mapRemoved();
    /// A marker or label came, went, moved, changed its text or its selection: the view lays the labels
    /// out again.
    void labelsChanged();

private:
    static QString refKey(const ObjectRef& ref);
    void onDocumentChanged(const Change& change);
    void onSelectionChanged();
    void syncPoi(const QString& id);
    void syncSwitchingNode(const QString& id);
    void removeItem(const ObjectRef& ref);
    void updateWarning(AnnotationItem* item, const Pose2D& pose);

    Document* m_document;
    SelectionModel* m_selection;
    QString m_mapId;
    QTransform m_toScene;
    QTransform m_toMap;
    double m_originYaw = 0.0;
    GridLayerItem* m_gridLayer = nullptr;
    TopologyOverlayItem* m_topology = nullptr;
    QGraphicsPathItem* m_route = nullptr;
    QHash<QString, AnnotationItem*> m_items;
    RobotLayerItem* m_robots = nullptr;
    QuantityLayerItem* m_quantity = nullptr;
};

} // namespace waymark
