#include "add_poi_tool.h"

#include "tool_icons.h"

#include "../annotation_item.h"
#include "../map_scene.h"
#include "../map_view.h"

#include <QLineF>
#include <QMouseEvent>

#include <cmath>

namespace waymark {

namespace {
constexpr double kMinDragPx = 6.0;

QString freshPoiName(const Project& project) {
    QString name = QStringLiteral("New POI");
    for (int n = 2; project.poiByName(name); ++n)
        name = QStringLiteral("New POI %1").arg(n);
    return name;
}
} // namespace

AddPoiTool::AddPoiTool(QObject* parent)
    : AbstractTool(QStringLiteral("Add POI"), QKeySequence(Qt::Key_P), parent) {}

QIcon AddPoiTool::icon() const {
    return toolIcon(ToolIcon::AddPoi);
}

QString AddPoiTool::statusTip() const {
    return QStringLiteral(
        "Add POI: click to place, or press and drag towards the heading a robot should take");
}

void AddPoiTool::deactivate(MapView*) {
    delete m_preview;
    m_preview = nullptr;
}

double AddPoiTool::sceneHeading(MapView*, const QPoint& viewPos) const {
    const QLineF drag{QPointF(m_pressView), QPointF(viewPos)};
    if (drag.length() < kMinDragPx)
        return 0.0;
    return std::atan2(-(drag.dy()), drag.dx()); // screen y points down
}

void AddPoiTool::mousePressed(MapView* view, QMouseEvent* event) {
    if (event->button() != Qt::LeftButton)
        return;
    MapScene* scene = view->mapScene();
    const QPointF scenePos = view->mapToScene(event->position().toPoint());
    if (!scene->cellValueAt(scenePos)) {
        Q_EMIT statusMessage(QStringLiteral("Place POIs inside the map"));
        return;
    }
    m_pressView = event->position().toPoint();
    m_pressScene = scenePos;
    m_preview = new PoiItem(QString());
    m_preview->setLabel(freshPoiName(scene->document()->project()));
    m_preview->setOpacity(0.7);
    m_preview->setPos(scenePos);
    scene->addItem(m_preview);
}

void AddPoiTool::mouseMoved(MapView* view, QMouseEvent* event) {
    if (m_preview)
        m_preview->setHeading(sceneHeading(view, event->position().toPoint()));
}

void AddPoiTool::mouseReleased(MapView* view, QMouseEvent* event) {
    if (event->button() != Qt::LeftButton || !m_preview)
        return;
    MapScene* scene = view->mapScene();
    const double heading = sceneHeading(view, event->position().toPoint());
    delete m_preview;
    m_preview = nullptr;

    Document* document = scene->document();
    const Point2D p = scene->toMap(m_pressScene);
    Poi poi;
    poi.id = document->newId(ObjectKind::Poi);
    poi.name = freshPoiName(document->project());
    poi.mapId = scene->mapId();
    poi.pose = {p.x, p.y, scene->toMapHeading(heading)};
    document->addPoi(poi);
    scene->selection()->setSelection({{ObjectKind::Poi, poi.id}});
    Q_EMIT statusMessage(QStringLiteral("Added “%1”: name it in the Properties dock").arg(poi.name));
}

} // namespace waymark
