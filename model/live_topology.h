#pragma once

#include "document.h"
#include "router.h"
#include "topology.h"
#include "topology_builder.h"

#include <QObject>
#include <QSet>
#include <QTimer>

#include <memory>

namespace waymark {

/// The global topology of an open document, kept current as it is edited: it listens to
/// Document::changed, notes which maps each edit touched, and rebuilds once the burst of edits is over
/// (on the next event-loop turn), re-searching only the grid paths those edits can have changed. Reading
/// topology() applies pending edits first, so it is always up to date.
///
/// The map editor shows problems() in its Annotations dock and asks route() for the Route panel.
class LiveTopology : public QObject {
    Q_OBJECT

public:
    explicit LiveTopology(Document* document, TraversalRules rules = {}, RouterOptions routing = {},
                          QObject* parent = nullptr);
    ~LiveTopology() override;

    const Topology& topology();
    /// Unreachable pairs, nodes a robot cannot stand on, maps that nothing joins.
    const std::vector<Problem>& problems() { return topology().problems; }
    /// The fastest route between two POIs (ids) leaving at `departure`, or why there is none.
    Result<Route> route(const QString& fromPoiId, const QString& toPoiId, WeekTime departure);

    const TraversalRules& rules() const { return m_builder.rules(); }
    void setRules(const TraversalRules& rules);
    const RouterOptions& routerOptions() const { return m_routing; }
    void setRouterOptions(const RouterOptions& options);

    /// What the last rebuild did (grid searches run, paths reused).
    const TopologyBuilder::Stats& lastStats() const { return m_builder.lastStats(); }
    /// Whether edits are waiting to be applied.
    bool isPending() const { return m_pending; }

Q_SIGNALS:
    /// The topology (or its problems) changed; emitted after a rebuild, not for edits that change nothing
    /// it holds.
    void topologyChanged();

private:
    void onDocumentChanged(const Change& change);
    void markDirty(const QString& mapId);
    void update();

    Document* m_document;
    TopologyBuilder m_builder;
    RouterOptions m_routing;
    Topology m_topology;
    std::unique_ptr<Router> m_router;
    QSet<QString> m_dirtyMaps;
    bool m_everything = true;
    bool m_pending = true;
    QTimer m_timer;
};

} // namespace waymark
