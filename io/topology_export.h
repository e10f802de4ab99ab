#pragma once

#include "model/project.h"
#include "model/router.h"
#include "model/topology.h"

#include <QByteArray>

namespace waymark {

/// What `waymark topology` writes. Nodes are keyed "<map id>/<object id>" (a switching node has one
/// node per map it is placed on); positions are metres in the node's map frame.

/// JSON: `maps`, `nodes` (key, id, name, kind poi|switching, map, x, y), `edges` (kind local|link|connector,
/// from, to; local: map, length_m, path; connector: connector, travel_time_s, schedule) and `problems`.
QByteArray topologyToJson(const Topology& topology, const Project& project);

/// GraphViz DOT: one cluster per local map, local edges labelled with their length, links dashed,
/// connectors bold.
QByteArray topologyToDot(const Topology& topology, const Project& project);

/// The Nav2 route-graph GeoJSON (DESIGN.md §3), as nav2_route's GeoJSON loader reads it: a
/// FeatureCollection of Point nodes (`id`, `frame` = the local map id, `metadata`) and LineString edges
/// (`id`, `startid`, `endid`, `cost`, `overridable`: false, `metadata`), ids unique across nodes and edges.
/// Edges are one-way there, so each is written in both directions. `cost` is the nominal travel time in
/// seconds (length / speed for local edges, the travel time for connectors, 0 for links); schedules
/// are named in the metadata.
QByteArray topologyToGeoJson(const Topology& topology, const RouterOptions& options);

} // namespace waymark
