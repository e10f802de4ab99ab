// Time-dependent A* over random topologies against an independent Dijkstra with the same costs.
#include "model/router.h"

#include <gtest/gtest.h>

#include <cmath>
#include <queue>
#include <random>

using namespace waymark;

namespace {

struct Synthetic {
    Topology topology;
    std::vector<EdgeCostSchedule> schedules;
    std::vector<QString> pois;
};

// Maps placed on up to three floors that share one XY frame (elevators stack); lengths are straight-line
// distances times a detour factor >= 1 per map, so they are metric, as grid path lengths are. Some maps
// split into two parts with no path between them; some have no floor placement; some have schedules.
Synthetic randomTopology(std::mt19937& rng) {
    std::uniform_real_distribution<double> unit(0, 1);
    Synthetic s;
    Topology& t = s.topology;
    const int floors = 1 + int(rng() % 3), mapsPerFloor = 2 + int(rng() % 5);
    s.schedules = {
        EdgeCostSchedule{QStringLiteral("busy"), {}, {ScheduleWindow{0x1f, 9 * 60, 10 * 60, 3.0}}},
        EdgeCostSchedule{QStringLiteral("night"), {}, {ScheduleWindow{0x7f, 0, 6 * 60, 0.6}}},
        EdgeCostSchedule{QStringLiteral("lunch"), {}, {ScheduleWindow{0x7f, 11 * 60 + 30, 13 * 60, 1.8}}}};
    struct MapInfo {
        Pose2D frame; // in the floor frame
        double detour;
        int part; // nodes with index >= part are in the second part
    };
    std::vector<MapInfo> info;
    std::vector<std::vector<Point2D>> physical; // node positions in the floor frame, per map
    int sn = 0;
    const auto addNode = [&](int map, TopologyNode::Kind kind, const QString& id, const Point2D& floorPoint) {
        const MapInfo& mi = info[std::size_t(map)];
        TopologyNode n{kind, id, id, map, transformPoint(inverse(mi.frame), floorPoint), std::nullopt};
        if (unit(rng) < 0.8 || kind == TopologyNode::Kind::SwitchingNode)
            n.floorPosition = floorPoint;
        t.maps[std::size_t(map)].nodes.push_back(int(t.nodes.size()));
        t.nodes.push_back(n);
        physical[std::size_t(map)].push_back(floorPoint);
        if (kind == TopologyNode::Kind::Poi)
            s.pois.push_back(id);
    };
    for (int f = 0; f < floors; ++f)
        for (int m = 0; m < mapsPerFloor; ++m) {
            const int index = int(t.maps.size());
            TopologyMap tm;
            tm.id = QStringLiteral("f%1m%2").arg(f).arg(m);
            tm.floorId = QStringLiteral("floor%1").arg(f);
            tm.hasGrid = true;
            const double r = unit(rng);
            tm.scheduleId = r < 0.25   ? QStringLiteral("busy")
                            : r < 0.35 ? QStringLiteral("night")
                                       : QString();
            t.maps.push_back(tm);
            info.push_back(
                {{m * 30.0 + unit(rng) * 5, unit(rng) * 10, unit(rng) * 6.28}, 1.0 + unit(rng) * 0.5, 99});
            physical.emplace_back();
            const int pois = 1 + int(rng() % 6);
            for (int p = 0; p < pois; ++p)
                addNode(index, TopologyNode::Kind::Poi, QStringLiteral("poi-%1-%2").arg(index).arg(p),
                        {m * 30.0 + unit(rng) * 30, unit(rng) * 20});
        }
    // Switching nodes between neighbouring maps of a floor (sometimes two, sometimes none), placed at the
    // same physical spot on both.
    for (int f = 0; f < floors; ++f)
        for (int m = 0; m + 1 < mapsPerFloor; ++m) {
            const int a = f * mapsPerFloor + m, b = a + 1;
            const int count = int(rng() % 3);
            for (int k = 0; k < count; ++k) {
                const Point2D spot{(m + 1) * 30.0 + unit(rng) * 2 - 1, unit(rng) * 20};
                const QString id = QStringLiteral("sn-%1").arg(++sn);
                addNode(a, TopologyNode::Kind::SwitchingNode, id, spot);
                addNode(b, TopologyNode::Kind::SwitchingNode, id, spot);
            }
        }
    // Elevators: the same spot on every floor, on a random map of each.
    std::vector<std::vector<int>> elevatorNodes;
    for (int e = 0; e < (floors > 1 ? 2 : 0); ++e) {
        const int m = int(rng() % unsigned(mapsPerFloor));
        const Point2D spot{m * 30.0 + 5 + unit(rng) * 20, 5 + unit(rng) * 10};
        elevatorNodes.emplace_back();
        for (int f = 0; f < floors; ++f) {
            elevatorNodes.back().push_back(int(t.nodes.size()));
            addNode(f * mapsPerFloor + m, TopologyNode::Kind::SwitchingNode,
                    QStringLiteral("lift-%1-%2").arg(e).arg(f), spot);
        }
    }
    // Local edges: every pair within a part of each map.
    for (int m = 0; m < int(t.maps.size()); ++m) {
        const auto& nodes = t.maps[std::size_t(m)].nodes;
        if (nodes.size() > 3 && unit(rng) < 0.3)
            info[std::size_t(m)].part = int(nodes.size()) / 2;
        for (std::size_t i = 0; i < nodes.size(); ++i)
            for (std::size_t j = i + 1; j < nodes.size(); ++j) {
                if ((int(i) < info[std::size_t(m)].part) != (int(j) < info[std::size_t(m)].part))
                    continue;
                TopologyEdge e;
                e.kind = TopologyEdge::Kind::Local;
                e.a = nodes[i];
                e.b = nodes[j];
                e.map = m;
                e.lengthM = distance(physical[std::size_t(m)][i], physical[std::size_t(m)][j]) *
                            info[std::size_t(m)].detour;
                e.path = std::make_shared<std::vector<Point2D>>(std::vector<Point2D>{
                    t.nodes[std::size_t(e.a)].position, t.nodes[std::size_t(e.b)].position});
                t.edges.push_back(e);
            }
    }
    // Links between the placements of each switching node.
    for (std::size_t i = 0; i < t.nodes.size(); ++i)
        for (std::size_t j = i + 1; j < t.nodes.size(); ++j)
            if (t.nodes[i].kind == TopologyNode::Kind::SwitchingNode && t.nodes[i].id == t.nodes[j].id) {
                TopologyEdge link;
                link.kind = TopologyEdge::Kind::Link;
                link.a = int(i);
                link.b = int(j);
                t.edges.push_back(link);
            }
    for (std::size_t e = 0; e < elevatorNodes.size(); ++e)
        for (std::size_t i = 0; i < elevatorNodes[e].size(); ++i)
            for (std::size_t j = i + 1; j < elevatorNodes[e].size(); ++j) {
                TopologyEdge c;
                c.kind = TopologyEdge::Kind::Connector;
                c.a = elevatorNodes[e][i];
                c.b = elevatorNodes[e][j];
                c.connector = int(t.connectors.size());
                t.connectors.push_back({QStringLiteral("lift-%1-%2-%3").arg(e).arg(i).arg(j),
                                        {},
                                        e == 0 ? QStringLiteral("lunch") : QString(),
                                        20.0 + 15.0 * double(j - i) + unit(rng) * 10});
                t.edges.push_back(c);
            }
    t.reindex();
    return s;
}

// Earliest arrival over every node, POIs included, with the same travel-time functions.
std::optional<double> referenceArrival(const Synthetic& s, int start, int goal, WeekTime departure,
                                       double speed) {
    const Topology& t = s.topology;
    std::vector<ScheduleProfile> profiles;
    for (const auto& sch : s.schedules)
        profiles.emplace_back(sch);
    const auto profileOf = [&](const QString& id) -> const ScheduleProfile* {
        for (std::size_t i = 0; i < s.schedules.size(); ++i)
            if (s.schedules[i].id == id)
                return &profiles[i];
        return nullptr;
    };
    std::vector<double> best(t.nodes.size(), INFINITY);
    using Item = std::pair<double, int>;
    std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
    best[std::size_t(start)] = 0;
    open.push({0, start});
    while (!open.empty()) {
        const auto [time, u] = open.top();
        open.pop();
        if (time > best[std::size_t(u)])
            continue;
        if (u == goal)
            return time;
        for (const TopologyEdge& e : t.edges) {
            if (e.a != u && e.b != u)
                continue;
            const int v = e.a == u ? e.b : e.a;
            double nominal = 0;
            const ScheduleProfile* profile = nullptr;
            if (e.kind == TopologyEdge::Kind::Local) {
                nominal = e.lengthM / speed;
                profile = profileOf(t.maps[std::size_t(e.map)].scheduleId);
            } else if (e.kind == TopologyEdge::Kind::Connector) {
                nominal = t.connectors[std::size_t(e.connector)].travelTimeS;
                profile = profileOf(t.connectors[std::size_t(e.connector)].scheduleId);
            }
            const double arrive = time + (profile ? profile->travelTime(nominal, departure + time) : nominal);
            if (arrive < best[std::size_t(v)]) {
                best[std::size_t(v)] = arrive;
                open.push({arrive, v});
            }
        }
    }
    return std::nullopt;
}

} // namespace

TEST(Router, MatchesAnIndependentDijkstraOnRandomTopologies) {
    std::mt19937 rng(31337);
    int routes = 0, noRoutes = 0, scheduled = 0;
    for (int g = 0; g < 60; ++g) {
        const Synthetic s = randomTopology(rng);
        const double speed = g % 2 ? 1.0 : 0.7;
        const Router router(s.topology, s.schedules, RouterOptions{speed});
        const Router unscheduled(s.topology, {}, RouterOptions{speed});
        for (int q = 0; q < 20; ++q) {
            const QString from = s.pois[rng() % s.pois.size()], to = s.pois[rng() % s.pois.size()];
            // Weekday mornings (the busy window) and random moments of the week.
            const WeekTime departure =
                q % 2 ? weekTime(1 + int(rng() % 5), 8, 58) + double(rng() % 300) : double(rng() % 604800);
            const auto expected = referenceArrival(s, s.topology.findNode(from, {}),
                                                   s.topology.findNode(to, {}), departure, speed);
            const auto route = router.route(from, to, departure);
            ASSERT_EQ(route.ok(), expected.has_value()) << (route ? "" : route.error().message.toStdString());
            if (!route) {
                ++noRoutes;
                EXPECT_TRUE(route.error().message.startsWith(QStringLiteral("no route from")));
                continue;
            }
            ++routes;
            const Route& r = route.value();
            EXPECT_NEAR(r.durationS, *expected, 1e-6 * (1 + *expected));
            // The legs chain from start to goal, and their times and lengths add up.
            ASSERT_FALSE(r.nodes.empty());
            EXPECT_EQ(r.nodes.front().id, from);
            EXPECT_EQ(r.nodes.back().id, to);
            EXPECT_EQ(r.nodes.size(), r.legs.size() + 1);
            double t = 0, length = 0;
            for (std::size_t i = 0; i < r.legs.size(); ++i) {
                const RouteLeg& leg = r.legs[i];
                EXPECT_EQ(leg.fromId, r.nodes[i].id);
                EXPECT_EQ(leg.toId, r.nodes[i + 1].id);
                EXPECT_NEAR(leg.departS, t, 1e-6);
                t += leg.durationS;
                length += leg.lengthM;
                if (leg.kind == RouteLeg::Kind::Local) {
                    EXPECT_GE(leg.path.size(), 2u);
                }
                if (i > 0 && leg.kind == RouteLeg::Kind::Local &&
                    r.legs[i - 1].kind == RouteLeg::Kind::Local) {
                    EXPECT_NE(leg.mapId, r.legs[i - 1].mapId) << "consecutive legs on one map are merged";
                }
            }
            EXPECT_NEAR(t, r.durationS, 1e-6);
            EXPECT_NEAR(length, r.lengthM, 1e-9);
            scheduled +=
                std::abs(unscheduled.route(from, to, departure).value().durationS - r.durationS) > 1e-3;
        }
    }
    // Reached, unreachable and schedule-dependent cases were all exercised.
    EXPECT_GT(routes, 400);
    EXPECT_GT(noRoutes, 20);
    EXPECT_GT(scheduled, 100);
}

TEST(Router, UnknownPoisAreReported) {
    std::mt19937 rng(1);
    const Synthetic s = randomTopology(rng);
    const Router router(s.topology, s.schedules);
    const auto r = router.route(QStringLiteral("nope"), s.pois.front(), 0);
    ASSERT_FALSE(r);
    EXPECT_TRUE(r.error().message.contains(QStringLiteral("“nope”")));
    const auto same = router.route(s.pois.front(), s.pois.front(), 0);
    ASSERT_TRUE(same);
    EXPECT_EQ(same.value().legs.size(), 0u);
    EXPECT_EQ(same.value().durationS, 0.0);
}
