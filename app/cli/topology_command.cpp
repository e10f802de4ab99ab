#include "cli.h"
#include "cli_support.h"
#include "commands.h"
#include "topology_options.h"

#include "io/topology_export.h"
#include "model/topology_builder.h"

#include <QSaveFile>

namespace waymark::cli {

int runTopology(const QStringList& args) {
    QCommandLineParser parser;
    const QCommandLineOption format(QStringLiteral("format"),
                                    QStringLiteral("json, dot or geojson (default json)."),
                                    QStringLiteral("format"), QStringLiteral("json"));
    const QCommandLineOption outFile(QStringLiteral("out"), QStringLiteral("The file to write."),
                                     QStringLiteral("file"));
    const TopologyOptions topologyOptions;
    parser.addOptions({format, outFile});
    topologyOptions.addTo(parser);
    parser.addPositionalArgument(QStringLiteral("project"),
                                 QStringLiteral("A Waymark project file (.waymark)."));
    if (auto code = parseArguments(
            parser, "topology",
            QStringLiteral(
                "Writes the global topology: POIs and switching node placements, the grid path "
                "between every pair of nodes on a map, the links of shared tags and the connectors. "
                "json is Waymark's own; dot is GraphViz; geojson is the Nav2 route-graph format "
                "(nav2_route's GeoJSON loader). Pairs without a path and maps nothing joins are "
                "printed as warnings on stderr."),
            args, 1))
        return *code;
    if (!parser.isSet(outFile)) {
        err() << "waymark topology: --out <file> is required\n";
        return UsageOrIo;
    }
    const QString kind = parser.value(format);
    if (kind != QLatin1String("json") && kind != QLatin1String("dot") && kind != QLatin1String("geojson")) {
        err() << "waymark topology: unknown format '" << kind << "' (json, dot, geojson)\n";
        return UsageOrIo;
    }
    const auto options = topologyOptions.read(parser, "topology");
    if (!options)
        return UsageOrIo;

    int exitCode = Success;
    auto loaded = loadProject("topology", parser.positionalArguments().first(), exitCode);
    if (!loaded)
        return exitCode;
    for (const Error& e : loaded->mapErrors)
        err() << "waymark topology: warning: " << e.toString() << '\n';
    TopologyBuilder builder(options->first);
    const Topology topology = builder.build(loaded->project);
    const QByteArray data = kind == QLatin1String("json")  ? topologyToJson(topology, loaded->project)
                            : kind == QLatin1String("dot") ? topologyToDot(topology, loaded->project)
                                                           : topologyToGeoJson(topology, options->second);
    QSaveFile file(parser.value(outFile));
    if (!file.open(QIODevice::WriteOnly) || file.write(data) != data.size() || !file.commit()) {
        err() << "waymark topology: cannot write " << parser.value(outFile) << ": " << file.errorString()
              << '\n';
        return UsageOrIo;
    }
    for (const Problem& p : topology.problems)
        err() << p.toString(loaded->project) << '\n';
    out() << "wrote " << parser.value(outFile) << ": " << topology.nodes.size() << " node(s), "
          << topology.countEdges(TopologyEdge::Kind::Local) << " local edge(s), "
          << topology.countEdges(TopologyEdge::Kind::Link) << " link(s), "
          << topology.countEdges(TopologyEdge::Kind::Connector) << " connector edge(s); "
          << topology.problems.size() << " problem(s)\n";
    return Success;
}

} // namespace waymark::cli
