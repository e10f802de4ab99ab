// Alignment from shared tags on synthetic floors whose true map frames are known.
#include "model/document.h"
#include "model/map_alignment.h"

#include <gtest/gtest.h>

#include <random>

using namespace waymark;

namespace {

struct Floorplan {
    Project project;
    QHash<QString, Pose2D> truth; ///< map frame in the floor frame
};

// Maps with known frames (headings near ±pi included) and tags at known floor poses, placed on the maps
// that cover them with optional noise.
Floorplan makeFloor(std::mt19937& rng, double positionNoise, double angleNoise) {
    std::normal_distribution<double> noise(0.0, 1.0);
    Floorplan f;
    f.project.floors = {Floor{QStringLiteral("f"), QStringLiteral("Floor"), 0, 0, std::nullopt}};
    const std::vector<std::pair<QString, Pose2D>> frames{{QStringLiteral("a"), {0, 0, 0.3}},
                                                         {QStringLiteral("b"), {30, 2, 3.1}},
                                                         {QStringLiteral("c"), {31, 25, -3.05}},
                                                         {QStringLiteral("d"), {-2, 27, -1.2}}};
    for (const auto& [id, frame] : frames) {
        LocalMap m;
        m.id = id;
        m.name = id.toUpper();
        m.floorId = QStringLiteral("f");
        m.sourcePath = id + QStringLiteral(".yaml");
        f.project.maps.push_back(m);
        f.truth.insert(id, frame);
    }
    // A loop a-b-c-d-a, two tags between a and b, one tag on three maps.
    const std::vector<std::pair<Pose2D, std::vector<QString>>> tags{
        {{15, 1, 0.0}, {QStringLiteral("a"), QStringLiteral("b")}},
        {{16, 5, 1.5}, {QStringLiteral("a"), QStringLiteral("b")}},
        {{30, 13, -0.7}, {QStringLiteral("b"), QStringLiteral("c")}},
        {{15, 26, 2.9}, {QStringLiteral("c"), QStringLiteral("d")}},
        {{0, 14, 0.4}, {QStringLiteral("d"), QStringLiteral("a")}},
        {{16, 14, -2.0}, {QStringLiteral("a"), QStringLiteral("b"), QStringLiteral("c")}}};
    int n = 0;
    for (const auto& [pose, maps] : tags) {
        SwitchingNode s;
        s.id = QStringLiteral("t%1").arg(++n);
        s.tagId = n;
        for (const QString& m : maps) {
            Pose2D local = compose(inverse(f.truth.value(m)), pose);
            local.x += positionNoise * noise(rng);
            local.y += positionNoise * noise(rng);
            local.theta = normalizeAngle(local.theta + angleNoise * noise(rng));
            s.placements.insert(m, local);
        }
        f.project.switchingNodes.push_back(s);
    }
    return f;
}

Pose2D relative(const QHash<QString, Pose2D>& frames, const QString& a, const QString& b) {
    return compose(inverse(frames.value(a)), frames.value(b));
}

QHash<QString, Pose2D> placements(const AlignmentResult& r) {
    QHash<QString, Pose2D> out;
    for (const FloorAlignment& f : r.floors)
        for (const AlignedMap& m : f.maps)
            out.insert(m.mapId, m.placement);
    return out;
}

} // namespace

TEST(MapAlignment, ExactTagsGiveTheExactFrames) {
    std::mt19937 rng(1);
    const Floorplan f = makeFloor(rng, 0, 0);
    const AlignmentResult r = alignMaps(f.project);
    ASSERT_EQ(r.floors.size(), 1u);
    EXPECT_TRUE(r.problems.empty());
    EXPECT_EQ(r.floors[0].observations, 1 + 1 + 1 + 1 + 1 + 3);
    EXPECT_LT(r.floors[0].maxResidualM, 1e-9);
    const auto placed = placements(r);
    EXPECT_EQ(placed.value(QStringLiteral("a")), Pose2D{}); // the anchor, at the floor's origin
    for (const QString& a :
         {QStringLiteral("a"), QStringLiteral("b"), QStringLiteral("c"), QStringLiteral("d")})
        for (const QString& b :
             {QStringLiteral("a"), QStringLiteral("b"), QStringLiteral("c"), QStringLiteral("d")}) {
            const Pose2D got = relative(placed, a, b), want = relative(f.truth, a, b);
            EXPECT_NEAR(got.x, want.x, 1e-9);
            EXPECT_NEAR(got.y, want.y, 1e-9);
            EXPECT_NEAR(normalizeAngle(got.theta - want.theta), 0.0, 1e-9);
        }
}

TEST(MapAlignment, LeastSquaresOverAllTagsBeatsAnySingleChain) {
    std::mt19937 rng(2);
    double fitted = 0, chained = 0;
    for (int trial = 0; trial < 50; ++trial) {
        const Floorplan f = makeFloor(rng, 0.02, 0.005);
        const auto placed = placements(alignMaps(f.project));
        // d relative to b: the fit uses the whole loop; chaining one tag at a time (b->a, a->d) does not.
        const Pose2D want = relative(f.truth, QStringLiteral("b"), QStringLiteral("d"));
        const Pose2D fit = relative(placed, QStringLiteral("b"), QStringLiteral("d"));
        const Pose2D chain = compose(*relativeTransform(f.project, QStringLiteral("b"), QStringLiteral("a")),
                                     *relativeTransform(f.project, QStringLiteral("a"), QStringLiteral("d")));
        fitted += std::hypot(fit.x - want.x, fit.y - want.y);
        chained += std::hypot(chain.x - want.x, chain.y - want.y);
    }
    EXPECT_LT(fitted / 50, 0.15); // a few centimetres of tag noise over 30 m
    EXPECT_LT(fitted, chained);
}

TEST(MapAlignment, MapsWithoutASharedTagAreLaidOutBesideAndFlagged) {
    std::mt19937 rng(3);
    Floorplan f = makeFloor(rng, 0, 0);
    const auto grid = std::make_shared<OccupancyGrid>(100, 80, 0.1, Pose2D{-5, -4, 0}, OccupancyGrid::Free);
    for (LocalMap& m : f.project.maps)
        m.grid = grid;
    for (const char* id : {"e", "g", "h"}) {
        LocalMap m;
        m.id = QString::fromLatin1(id);
        m.name = m.id;
        m.floorId = QStringLiteral("f");
        m.sourcePath = m.id + QStringLiteral(".yaml");
        m.grid = grid;
        f.project.maps.push_back(m);
    }
    SwitchingNode gh; // g and h are linked to each other only
    gh.id = QStringLiteral("gh");
    gh.tagId = 99;
    gh.placements.insert(QStringLiteral("g"), {1, 1, 0});
    gh.placements.insert(QStringLiteral("h"), {2, 1, 0.5});
    f.project.switchingNodes.push_back(gh);
    LocalMap unassigned;
    unassigned.id = QStringLiteral("nowhere");
    unassigned.sourcePath = QStringLiteral("n.yaml");
    f.project.maps.push_back(unassigned);

    const AlignmentResult r = alignMaps(f.project);
    QHash<QString, bool> flagged;
    for (const AlignedMap& m : r.floors[0].maps)
        flagged.insert(m.mapId, m.flagged);
    EXPECT_FALSE(flagged.value(QStringLiteral("a")) || flagged.value(QStringLiteral("d")));
    EXPECT_TRUE(flagged.value(QStringLiteral("e")) && flagged.value(QStringLiteral("g")) &&
                flagged.value(QStringLiteral("h")));
    QStringList problemIds;
    for (const Problem& p : r.problems)
        problemIds << p.id;
    problemIds.sort();
    EXPECT_EQ(problemIds, (QStringList{"e", "g", "h", "nowhere"}));

    // Each group's extent lies right of the previous one; g and h stay aligned to each other.
    const auto placed = placements(r);
    const auto extent = [&](const QString& id) {
        double x0 = 1e9, x1 = -1e9;
        for (const Point2D c : {Point2D{0, 0}, Point2D{10, 0}, Point2D{0, 8}, Point2D{10, 8}}) {
            const Point2D p = transformPoint(placed.value(id), transformPoint(grid->origin(), c));
            x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
        }
        return std::pair{x0, x1};
    };
    double mainRight = -1e9;
    for (const char* id : {"a", "b", "c", "d"})
        mainRight = std::max(mainRight, extent(QString::fromLatin1(id)).second);
    const auto [gLeft, gRight] = extent(QStringLiteral("g"));
    const auto [hLeft, hRight] = extent(QStringLiteral("h"));
    const auto [eLeft, eRight] = extent(QStringLiteral("e"));
    EXPECT_GE(std::min(gLeft, hLeft), mainRight + 2.0 - 1e-9); // the g-h pair (larger) comes first
    EXPECT_GE(eLeft, std::max(gRight, hRight) + 2.0 - 1e-9);
    const Pose2D gToH =
        compose(inverse(placed.value(QStringLiteral("g"))), placed.value(QStringLiteral("h")));
    const Pose2D expected =
        compose(gh.placements.value(QStringLiteral("g")), inverse(gh.placements.value(QStringLiteral("h"))));
    EXPECT_NEAR(gToH.x, expected.x, 1e-9);
    EXPECT_NEAR(gToH.theta, expected.theta, 1e-9);
}

TEST(MapAlignment, TheAnchorKeepsItsPlacementAndTheResultIsOneUndoStep) {
    std::mt19937 rng(4);
    Floorplan f = makeFloor(rng, 0, 0);
    f.project.maps[0].floorPlacement = Pose2D{100, 50, 1.0};
    Document doc(f.project, QString());
    const AlignmentResult r = alignMaps(doc.project());
    const auto placed = placements(r);
    EXPECT_EQ(placed.value(QStringLiteral("a")), (Pose2D{100, 50, 1.0}));
    const Pose2D ab = relative(placed, QStringLiteral("a"), QStringLiteral("b"));
    const Pose2D want = relative(f.truth, QStringLiteral("a"), QStringLiteral("b"));
    EXPECT_NEAR(ab.x, want.x, 1e-9);
    EXPECT_NEAR(ab.y, want.y, 1e-9);
    EXPECT_EQ(applyAlignment(doc, r), 3); // a already had its placement
    EXPECT_EQ(doc.undoStack()->count(), 1);
    EXPECT_EQ(doc.project().find<LocalMap>(QStringLiteral("c"))->floorPlacement,
              placed.value(QStringLiteral("c")));
    doc.undoStack()->undo();
    EXPECT_FALSE(doc.project().find<LocalMap>(QStringLiteral("c"))->floorPlacement);
}
