#include "topology.h"

namespace waymark {

bool operator==(const TopologyEdge& x, const TopologyEdge& y) {
    const bool samePath = x.path == y.path || (x.path && y.path && *x.path == *y.path);
    return x.kind == y.kind && x.a == y.a && x.b == y.b && x.map == y.map && x.connector == y.connector &&
           x.lengthM == y.lengthM && samePath;
}

void Topology::reindex() {
    m_mapIndex.clear();
    for (int i = 0; i < int(maps.size()); ++i)
        m_mapIndex.insert(maps[std::size_t(i)].id, i);
    m_byObject.clear();
    for (int i = 0; i < int(nodes.size()); ++i)
        m_byObject[nodes[std::size_t(i)].id].push_back(i);
    m_incident.assign(nodes.size(), {});
    for (int e = 0; e < int(edges.size()); ++e) {
        m_incident[std::size_t(edges[std::size_t(e)].a)].push_back(e);
        m_incident[std::size_t(edges[std::size_t(e)].b)].push_back(e);
    }
}

int Topology::findNode(const QString& objectId, const QString& mapId) const {
    const auto it = m_byObject.constFind(objectId);
    if (it == m_byObject.constEnd())
        return -1;
    for (const int n : *it) {
        const TopologyNode& node = nodes[std::size_t(n)];
        if (node.kind == TopologyNode::Kind::Poi || maps[std::size_t(node.map)].id == mapId)
            return n;
    }
    return -1;
}

std::size_t Topology::countEdges(TopologyEdge::Kind kind) const {
    std::size_t n = 0;
    for (const TopologyEdge& e : edges)
        n += e.kind == kind;
    return n;
}

QString describeNode(const TopologyNode& node) {
    const QString label = node.name.isEmpty() ? node.id : node.name;
    return node.kind == TopologyNode::Kind::Poi ? QStringLiteral("POI “%1”").arg(label)
                                                : QStringLiteral("switching node “%1”").arg(label);
}

} // namespace waymark
