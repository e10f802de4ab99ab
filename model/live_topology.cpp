#include "live_topology.h"

namespace waymark {

LiveTopology::LiveTopology(Document* document, TraversalRules rules, RouterOptions routing, QObject* parent)
    : QObject(parent)
    , m_document(document)
    , m_builder(rules)
    , m_routing(routing) {
    m_timer.setSingleShot(true);
    m_timer.setInterval(0);
    connect(&m_timer, &QTimer::timeout, this, &LiveTopology::update);
    connect(document, &Document::changed, this, &LiveTopology::onDocumentChanged);
    m_timer.start(); // the first build, once the caller is back in the event loop
}

LiveTopology::~LiveTopology() = default;

const Topology& LiveTopology::topology() {
    if (m_pending)
        update();
    return m_topology;
}

Result<Route> LiveTopology::route(const QString& fromPoiId, const QString& toPoiId, WeekTime departure) {
    const Topology& t = topology();
    if (!m_router)
        m_router = std::make_unique<Router>(t, m_document->project().schedules, m_routing);
    return m_router->route(fromPoiId, toPoiId, departure);
}

void LiveTopology::setRules(const TraversalRules& rules) {
    if (rules == m_builder.rules())
        return;
    m_builder.setRules(rules);
    m_everything = m_pending = true;
    m_timer.start();
}

void LiveTopology::setRouterOptions(const RouterOptions& options) {
    m_routing = options;
    m_router.reset();
}

void LiveTopology::markDirty(const QString& mapId) {
    if (!mapId.isEmpty())
        m_dirtyMaps.insert(mapId);
}

void LiveTopology::onDocumentChanged(const Change& change) {
    const Project& project = m_document->project();
    const auto touchCached = [&](const QString& id) {
        for (const QString& mapId : m_builder.cachedMapsOf(id))
            markDirty(mapId);
    };
    // Which maps' grid paths the edit can have changed; every other edit (names, floors, schedules,
    // connectors) only needs the cheap reassembly that every update does anyway.
    switch (change.kind) {
    case ObjectKind::Map:
        markDirty(change.id);
        break;
    case ObjectKind::Poi:
        if (change.type == Change::Type::Modified && change.property != Property::Pose &&
            change.property != Property::MapId)
            break;
        touchCached(change.id);
        if (const Poi* poi = project.find<Poi>(change.id))
            markDirty(poi->mapId);
        break;
    case ObjectKind::SwitchingNode:
        if (change.type == Change::Type::PlacementChanged) {
            markDirty(change.mapId);
        } else if (change.type != Change::Type::Modified) {
            touchCached(change.id);
            if (const SwitchingNode* s = project.find<SwitchingNode>(change.id))
                for (const QString& mapId : s->placements.keys())
                    markDirty(mapId);
        }
        break;
    case ObjectKind::Floor:
    case ObjectKind::Connector:
        break;
    }
    m_pending = true;
    m_timer.start();
}

void LiveTopology::update() {
    m_timer.stop();
    if (!m_pending)
        return;
    const QSet<QString> dirty = std::move(m_dirtyMaps);
    m_dirtyMaps.clear();
    Topology next = m_builder.build(m_document->project(), m_everything ? nullptr : &dirty);
    m_everything = m_pending = false;
    m_router.reset(); // it refers to the topology it searches, and the schedules may have changed
    if (next == m_topology)
        return;
    m_topology = std::move(next);
    Q_EMIT topologyChanged();
}

} // namespace waymark
