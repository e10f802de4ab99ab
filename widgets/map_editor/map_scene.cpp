#include "map_scene.h"

#include "annotation_item.h"
#include "grid_layer_item.h"
#include "quantity_layer_item.h"
#include "robot_layer_item.h"
#include "topology_overlay_item.h"

#include "io/map_image_renderer.h"

#include <QFontMetricsF>
#include <QGraphicsPathItem>
#include <QPainter>
#include <QSet>

namespace waymark {

namespace {

/// A message about the map (why it is not shown) as a light card of constant size on screen, above the
/// annotations so their labels never cover it.
class MessageCardItem : public QGraphicsItem {
public:
    MessageCardItem(QString title, QString detail)
        : m_title(std::move(title))
        , m_detail(std::move(detail)) {
        setFlag(ItemIgnoresTransformations);
        setZValue(50);
        m_font.setPixelSize(14);
        m_bold = m_font;
        m_bold.setBold(true);
        const QFontMetricsF bold(m_bold), plain(m_font);
        double width = bold.horizontalAdvance(m_title);
        for (const QString& line : m_detail.split(QLatin1Char('\n')))
            width = std::max(width, plain.horizontalAdvance(line));
        m_rect = QRectF(0, 0, width + 2 * kPadding,
                        bold.height() + plain.height() * (m_detail.count(QLatin1Char('\n')) + 1) +
                            2 * kPadding + 4);
    }
    QRectF boundingRect() const override { return m_rect.adjusted(-1, -1, 1, 1); }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*) override {
        painter->setRenderHint(QPainter::Antialiasing);
        painter->setPen(QPen(QColor(176, 32, 32), 1.5));
        painter->setBrush(QColor(255, 246, 240));
        painter->drawRoundedRect(m_rect, 6, 6);
        const QRectF text = m_rect.adjusted(kPadding, kPadding, -kPadding, -kPadding);
        painter->setFont(m_bold);
        painter->setPen(QColor(140, 16, 16)); // 7.9:1 on the card
        painter->drawText(text, Qt::AlignLeft | Qt::AlignTop, m_title);
        painter->setFont(m_font);
        painter->setPen(QColor(32, 32, 32));
        painter->drawText(text.adjusted(0, QFontMetricsF(m_bold).height() + 4, 0, 0),
                          Qt::AlignLeft | Qt::AlignTop, m_detail);
    }

private:
    static constexpr double kPadding = 12;
    QString m_title;
    QString m_detail;
    QFont m_font;
    QFont m_bold;
    QRectF m_rect;
};

} // namespace

MapScene::MapScene(Document* document, SelectionModel* selection, const QString& mapId, QObject* parent)
    : QGraphicsScene(parent)
    , m_document(document)
    , m_selection(selection)
    , m_mapId(mapId) {
    const LocalMap* localMap = map();
    if (localMap && localMap->grid) {
        const OccupancyGrid& grid = *localMap->grid;
        m_toScene = mapToImageTransform(grid, 1.0);
        m_toMap = m_toScene.inverted();
        m_originYaw = grid.origin().theta;
        m_gridLayer = new GridLayerItem(localMap->grid);
        addItem(m_gridLayer);
        const double margin = std::max(grid.width(), grid.height()) * 0.05 + 10;
        setSceneRect(QRectF(0, 0, grid.width(), grid.height()).adjusted(-margin, -margin, margin, margin));
    } else {
        auto* message = new MessageCardItem(
            QStringLiteral("The map file of “%1” could not be loaded").arg(localMap ? localMap->name : mapId),
            QStringLiteral(
                "%1\nIts annotations are kept and saved; put the file back and reopen the project.")
                .arg(localMap ? localMap->sourcePath : QString()));
        message->setPos(-45, -45);
        addItem(message);
        setSceneRect(QRectF(-50, -50, 600, 200));
    }
    m_topology = new TopologyOverlayItem;
    m_topology->setVisible(false);
    addItem(m_topology);

    for (const Poi* poi : m_document->project().poisOnMap(mapId))
        syncPoi(poi->id);
    for (const SwitchingNode* node : m_document->project().switchingNodesOnMap(mapId))
        syncSwitchingNode(node->id);
    onSelectionChanged();

    m_robots = new RobotLayerItem(m_toScene, m_originYaw, sceneRect());
    addItem(m_robots);

    m_route = addPath(QPainterPath());
    QPen routePen(QColor(255, 120, 0, 220), 5.0, Qt::SolidLine, Qt::RoundCap, Qt::RoundJoin);
    routePen.setCosmetic(true);
    m_route->setPen(routePen);
    m_route->setZValue(6);

    connect(m_document, &Document::changed, this, &MapScene::onDocumentChanged);
    connect(m_selection, &SelectionModel::selectionChanged, this, &MapScene::onSelectionChanged);
}

MapScene::~MapScene() = default;

void MapScene::setQuantityLayer(const PressureMap& layer, MapQuantity quantity) {
    clearQuantityLayer();
    m_quantity = new QuantityLayerItem(layer, quantity, m_toScene);
    addItem(m_quantity);
}

void MapScene::clearQuantityLayer() {
    delete m_quantity;
    m_quantity = nullptr;
}

void MapScene::setQuantityLayerVisible(bool visible) {
    if (m_quantity)
        m_quantity->setVisible(visible);
}

void MapScene::setQuantityLayerOpacity(double opacity) {
    if (m_quantity)
        m_quantity->setLayerOpacity(opacity);
}

const LocalMap* MapScene::map() const {
    return m_document->project().find<LocalMap>(m_mapId);
}

QString MapScene::refKey(const ObjectRef& ref) {
    return QString::number(int(ref.kind)) + QLatin1Char(':') + ref.id;
}

Point2D MapScene::toMap(const QPointF& scenePos) const {
    const QPointF p = m_toMap.map(scenePos);
    return {p.x(), p.y()};
}

double MapScene::toSceneHeading(double mapTheta) const {
    return mapTheta - m_originYaw;
}

double MapScene::toMapHeading(double sceneHeading) const {
    return normalizeAngle(sceneHeading + m_originYaw);
}

double MapScene::resolution() const {
    const LocalMap* m = map();
    return m && m->grid ? m->grid->resolution() : 1.0;
}

std::optional<std::int8_t> MapScene::cellValueAt(const QPointF& scenePos) const {
    const LocalMap* m = map();
    if (!m || !m->grid)
        return std::nullopt;
    const auto cell = m->grid->cellAt(toMap(scenePos));
    if (!cell)
        return std::nullopt;
    return m->grid->at(cell->col, cell->row);
}

std::optional<Pose2D> MapScene::poseOf(const ObjectRef& ref) const {
    const Project& project = m_document->project();
    if (ref.kind == ObjectKind::Poi) {
        if (const Poi* poi = project.find<Poi>(ref.id); poi && poi->mapId == m_mapId)
            return poi->pose;
    } else if (ref.kind == ObjectKind::SwitchingNode) {
        if (const SwitchingNode* node = project.find<SwitchingNode>(ref.id);
            node && node->placements.contains(m_mapId))
            return node->placements.value(m_mapId);
    }
    return std::nullopt;
}

void MapScene::resync(const ObjectRef& ref) {
    if (ref.kind == ObjectKind::Poi)
        syncPoi(ref.id);
    else if (ref.kind == ObjectKind::SwitchingNode)
        syncSwitchingNode(ref.id);
}

void MapScene::setCompactAnnotations(bool compact) {
    for (AnnotationItem* item : std::as_const(m_items))
        item->setCompact(compact);
}

void MapScene::setTopologyVisible(bool visible) {
    m_topology->setVisible(visible);
}

void MapScene::setTopologyPaths(const std::vector<std::vector<Point2D>>& reachable,
                                const std::vector<std::pair<Point2D, Point2D>>& unreachable) {
    std::vector<QPolygonF> paths;
    paths.reserve(reachable.size());
    for (const auto& path : reachable) {
        QPolygonF polygon;
        for (const Point2D& p : path)
            polygon << toScene(p);
        paths.push_back(std::move(polygon));
    }
    std::vector<QLineF> lines;
    for (const auto& [a, b] : unreachable)
        lines.emplace_back(toScene(a), toScene(b));
    m_topology->setPaths(std::move(paths), std::move(lines));
}

void MapScene::setRoute(const std::vector<std::vector<Point2D>>& legs) {
    QPainterPath path;
    for (const auto& leg : legs)
        for (std::size_t i = 0; i < leg.size(); ++i)
            i == 0 ? path.moveTo(toScene(leg[i])) : path.lineTo(toScene(leg[i]));
    m_route->setPath(path);
}

bool MapScene::hasRoute() const {
    return !m_route->path().isEmpty();
}

QRectF MapScene::routeBounds() const {
    return m_route->path().boundingRect();
}

bool MapScene::topologyVisible() const {
    return m_topology->isVisible();
}

void MapScene::setColorScheme(ColorScheme scheme) {
    if (m_gridLayer)
        m_gridLayer->setColorScheme(scheme);
}

void MapScene::updateWarning(AnnotationItem* item, const Pose2D& pose) {
    const auto value = cellValueAt(toScene({pose.x, pose.y}));
    QString warning;
    if (map() && map()->grid) {
        if (!value)
            warning = QStringLiteral("Outside the map");
        else if (*value == OccupancyGrid::Unknown)
            warning = QStringLiteral("On an unknown cell: a robot cannot plan to it");
        else if (*value != OccupancyGrid::Free)
            warning = QStringLiteral("On an occupied cell: a robot cannot reach it");
    }
    item->setWarning(warning);
}

void MapScene::syncPoi(const QString& id) {
    const ObjectRef ref{ObjectKind::Poi, id};
    const auto pose = poseOf(ref);
    if (!pose) {
        removeItem(ref);
        return;
    }
    auto* item = static_cast<PoiItem*>(this->item(ref));
    if (!item) {
        item = new PoiItem(id);
        addItem(item);
        m_items.insert(refKey(ref), item);
        item->setHighlighted(m_selection->isSelected(ref));
    }
    item->setLabel(m_document->project().find<Poi>(id)->name);
    item->setPos(toScene({pose->x, pose->y}));
    item->setHeading(toSceneHeading(pose->theta));
    updateWarning(item, *pose);
    Q_EMIT labelsChanged();
}

void MapScene::syncSwitchingNode(const QString& id) {
    const ObjectRef ref{ObjectKind::SwitchingNode, id};
    const auto pose = poseOf(ref);
    if (!pose) {
        removeItem(ref);
        return;
    }
    auto* item = static_cast<SwitchingNodeItem*>(this->item(ref));
    if (!item) {
        item = new SwitchingNodeItem(id);
        addItem(item);
        m_items.insert(refKey(ref), item);
        item->setHighlighted(m_selection->isSelected(ref));
    }
    item->setTagId(m_document->project().find<SwitchingNode>(id)->tagId);
    item->setPos(toScene({pose->x, pose->y}));
    item->setHeading(toSceneHeading(pose->theta));
    updateWarning(item, *pose);
    Q_EMIT labelsChanged();
}

void MapScene::removeItem(const ObjectRef& ref) {
    if (AnnotationItem* item = m_items.take(refKey(ref))) {
        delete item;
        Q_EMIT labelsChanged();
    }
}

void MapScene::onDocumentChanged(const Change& change) {
    switch (change.kind) {
    case ObjectKind::Poi:
        syncPoi(change.id);
        break;
    case ObjectKind::SwitchingNode:
        if (change.type != Change::Type::PlacementChanged || change.mapId == m_mapId)
            syncSwitchingNode(change.id);
        break;
    case ObjectKind::Map:
        if (change.id == m_mapId && change.type == Change::Type::Removed)
            Q_EMIT mapRemoved();
        return;
    case ObjectKind::Floor:
    case ObjectKind::Connector:
        return;
    }
}

void MapScene::onSelectionChanged() {
    for (AnnotationItem* item : std::as_const(m_items))
        item->setHighlighted(m_selection->isSelected(item->ref()));
    Q_EMIT labelsChanged();
}

void MapScene::setRobots(std::vector<RobotMarker> robots) {
    m_robots->setRobots(std::move(robots));
    Q_EMIT labelsChanged();
}

const RobotMarker* MapScene::robot(const QString& id) const {
    return m_robots->robot(id);
}

const std::vector<RobotMarker>& MapScene::robots() const {
    return m_robots->robots();
}

std::size_t MapScene::robotCount() const {
    return m_robots->robotCount();
}

} // namespace waymark
