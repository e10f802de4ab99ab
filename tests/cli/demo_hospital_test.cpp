// The bundled demo hospital: reproducible from its generator, and shaped as DESIGN.md §6 describes.
#include "resources/demo_generator/demo_hospital.h"

#include "io/project_file.h"
#include "model/project_validator.h"

#include "support/test_files.h"

#include <QDir>
#include <QDirIterator>
#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <set>

using namespace waymark;

namespace {

QString committedDemo() {
    return test::sourcePath(QStringLiteral("resources/demo"));
}

Project loadDemo() {
    const QString path = committedDemo() + QStringLiteral("/bispebjerg.waymark");
    auto project = readProjectFile(path);
    EXPECT_TRUE(project) << project.error().toString().toStdString();
    Project p = project ? std::move(project).value() : Project{};
    EXPECT_TRUE(loadProjectMaps(p, path).empty());
    return p;
}

} // namespace

TEST(DemoHospital, TheCommittedFilesAreExactlyWhatTheGeneratorWrites) {
    QTemporaryDir out;
    ASSERT_FALSE(demo::writeDemoHospital(out.path()));
    QStringList generated;
    for (QDirIterator it(out.path(), QDir::Files, QDirIterator::Subdirectories); it.hasNext();)
        generated << QDir(out.path()).relativeFilePath(it.next());
    generated.sort();
    QStringList committed;
    for (QDirIterator it(committedDemo(), QDir::Files, QDirIterator::Subdirectories); it.hasNext();)
        committed << QDir(committedDemo()).relativeFilePath(it.next());
    committed.sort();
    EXPECT_EQ(generated, committed);
    for (const QString& file : generated)
        EXPECT_TRUE(test::readFile(out.filePath(file)) ==
                    test::readFile(committedDemo() + QLatin1Char('/') + file))
            << file.toStdString() << " differs: run waymark-demo-gen resources/demo";
}

TEST(DemoHospital, TheFirstFloorIsBuilding60AsTheThesisDescribesIt) {
    const Project p = loadDemo();
    const auto firstFloorMaps = p.mapsOnFloor(QStringLiteral("first"));
    std::set<QString> names;
    for (const LocalMap* m : firstFloorMaps)
        names.insert(m->name);
    EXPECT_EQ(names, (std::set<QString>{QStringLiteral("Acute Medical Attention"), QStringLiteral("Offices"),
                                        QStringLiteral("Waiting Room"), QStringLiteral("Intensive Care Unit"),
                                        QStringLiteral("Mammography")}));
    int pois = 0;
    for (const LocalMap* m : firstFloorMaps)
        pois += int(p.poisOnMap(m->id).size());
    EXPECT_EQ(pois, 7);
    EXPECT_TRUE(p.poiByName(QStringLiteral("Intensive Care Station")));
    EXPECT_TRUE(p.poiByName(QStringLiteral("AMA Entrance")));
    std::set<QString> firstFloorNodes;
    for (const LocalMap* m : firstFloorMaps)
        for (const SwitchingNode* s : p.switchingNodesOnMap(m->id))
            firstFloorNodes.insert(s->id);
    EXPECT_EQ(firstFloorNodes.size(), 4u);
    // Every first-floor switching node joins two first-floor maps.
    for (const QString& id : firstFloorNodes)
        EXPECT_EQ(p.find<SwitchingNode>(id)->placements.size(), 2) << id.toStdString();
}

TEST(DemoHospital, ThereIsAGroundFloorJoinedByAnElevator) {
    const Project p = loadDemo();
    ASSERT_EQ(p.floors.size(), 2u);
    EXPECT_FALSE(p.mapsOnFloor(QStringLiteral("ground")).empty());
    ASSERT_EQ(p.connectors.size(), 1u);
    EXPECT_EQ(p.connectors[0].kind, ConnectorKind::Elevator);
    std::set<QString> floors;
    for (const QString& nodeId : p.connectors[0].nodeIds)
        for (const QString& mapId : p.find<SwitchingNode>(nodeId)->placements.keys())
            floors.insert(p.find<LocalMap>(mapId)->floorId);
    EXPECT_EQ(floors, (std::set<QString>{QStringLiteral("ground"), QStringLiteral("first")}));
}

TEST(DemoHospital, ValidatesWithoutAnyProblem) {
    const Project p = loadDemo();
    for (const Problem& problem : validateProject(p))
        ADD_FAILURE() << problem.toString(p).toStdString();
}

TEST(DemoHospital, LocalMapsLookLikeFloorsNotNoise) {
    const Project p = loadDemo();
    for (const LocalMap& m : p.maps) {
        ASSERT_TRUE(m.grid);
        const CellCounts c = m.grid->countCells();
        const double known = double(c.free + c.occupied);
        // What the robot saw is mostly free space bounded by walls: corridors and rooms.
        EXPECT_GT(known / double(m.grid->cellCount()), 0.15) << m.id.toStdString();
        EXPECT_GT(c.free / known, 0.8) << m.id.toStdString();
        EXPECT_GT(c.occupied / known, 0.02) << m.id.toStdString();
        // Long straight walls: many occupied cells have an occupied neighbour along a row or column.
        std::size_t runs = 0;
        for (int row = 0; row < m.grid->height(); ++row)
            for (int col = 1; col < m.grid->width(); ++col)
                runs += m.grid->at(col, row) == OccupancyGrid::Occupied &&
                        m.grid->at(col - 1, row) == OccupancyGrid::Occupied;
        EXPECT_GT(double(runs) / double(c.occupied), 0.3) << m.id.toStdString();
    }
}
