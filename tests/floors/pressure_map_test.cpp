// Pressure and temperature maps (thesis §4.5) and elevator candidates: TUM trajectories, samples placed
// on the path, the grid, and rides found where the robot stood still.
#include "io/project_file.h"
#include "io/tum_trajectory.h"
#include "model/floor_segmentation.h"
#include "model/pressure_map.h"
#include "sim/route_run.h"
#include "support/test_files.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <cmath>

using namespace waymark;

namespace {

/// A path along a line: poses every `dt` s from `t0`, moving `step` m in x each time, at height y.
Trajectory straightPath(double t0, double dt, int steps, double step, double y) {
    std::vector<StampedPose> poses;
    for (int i = 0; i <= steps; ++i)
        poses.push_back({t0 + dt * i, Eigen::Vector3d(step * i, y, 0.0), Eigen::Quaterniond::Identity()});
    return Trajectory(poses);
}

} // namespace

TEST(PressureMap, APathReadFromATumFileWithEpochTimesIsMatchedByTheClock) {
    // The TUM file as the simulator writes it; the log starts 0.5 s after the path, by its own clock.
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("trajectory.txt"));
    ASSERT_FALSE(writeTumTrajectory(file, straightPath(1772438400.0, 0.2, 1000, 0.02, 3.0)));
    auto path = readTumTrajectory(file);
    ASSERT_TRUE(path) << path.error().toString().toStdString();
    PressureSeries log;
    log.startEpochS = 1772438400.0 + 0.5;
    for (int i = 0; i < 100; ++i) {
        log.timeS.push_back(i);
        log.pressureHpa.push_back(1000.0);
    }
    auto s = segmentPressure(log);
    ASSERT_TRUE(s);
    auto m = buildPressureMap(log, path.value(), s.value(), {});
    ASSERT_TRUE(m) << m.error().toString().toStdString();
    EXPECT_TRUE(m.value().alignedByClock);

    // The same path with times from the run's start: aligned by the first samples, and said so.
    ASSERT_FALSE(writeTumTrajectory(file, straightPath(0.0, 0.2, 1000, 0.02, 3.0)));
    auto relative = readTumTrajectory(file);
    ASSERT_TRUE(relative);
    auto r = buildPressureMap(log, relative.value(), s.value(), {});
    ASSERT_TRUE(r);
    EXPECT_FALSE(r.value().alignedByClock);
    ASSERT_FALSE(r.value().notes.isEmpty());
    EXPECT_TRUE(r.value().notes.front().contains(QStringLiteral("the path has no absolute clock")));
}

TEST(PressureMap, APressureGradientAlongThePathIsMappedWhereItWasMeasured) {
    // A robot drives along x at 0.1 m/s for 200 s; the pressure rises 1 Pa per metre (closed form), the
    // path's poses come at 5 Hz, the log at 1 Hz with its own clock offset.
    PressureSeries log;
    log.startEpochS = 1772438400.0 + 0.5;
    const Trajectory path = straightPath(1772438400.0, 0.2, 1000, 0.02, 3.0);
    for (int i = 0; i < 199; ++i) {
        const double x = 0.1 * (i + 0.5);
        log.timeS.push_back(i);
        log.pressureHpa.push_back(1000.0 + 0.01 * x);
    }
    auto s = segmentPressure(log);
    ASSERT_TRUE(s);
    PressureMapParameters p;
    p.radiusM = 0.6;
    p.cellM = 0.2;
    auto m = buildPressureMap(log, path, s.value(), p);
    ASSERT_TRUE(m) << m.error().toString().toStdString();
    EXPECT_TRUE(m.value().alignedByClock);
    EXPECT_EQ(m.value().samplesMatched, 199u);
    const QuantityGrid& g = m.value().grid;
    for (double x : {2.0, 10.0, 17.0}) {
        const int column = int((x - g.originX) / g.cellM);
        const int row = int((3.0 - g.originY) / g.cellM);
        const double cx = g.originX + (column + 0.5) * g.cellM;
        EXPECT_NEAR(g.at(column, row), 1000.0 + 0.01 * cx, 0.0005) << "x " << x;
    }
    // Nothing beyond the radius from the path.
    EXPECT_TRUE(std::isnan(g.at(0, 0)));
    EXPECT_NEAR(g.min, 1000.0, 0.002);
    EXPECT_NEAR(g.max, 1000.2, 0.002);
    EXPECT_TRUE(m.value().candidates.empty());

    auto temperature = p;
    temperature.quantity = MapQuantity::Temperature;
    EXPECT_FALSE(buildPressureMap(log, path, s.value(), temperature)); // no temperature column
    const Trajectory later = straightPath(1772438400.0 + 3600, 0.2, 1000, 0.02, 3.0);
    auto off = buildPressureMap(log, later, s.value(), p);
    ASSERT_FALSE(off);
    EXPECT_TRUE(off.error().message.contains(QStringLiteral("within the path's time")));
}

TEST(PressureMap, TheDemoRouteRunShowsTheWarmRoomAndFindsTheElevator) {
    // The simulator drives the demo hospital's entrance map: the POIs, then Elevator A (sn-11) to the
    // 1st floor and back. Its path and log make a temperature map whose warmest place is the first POI's
    // room, and exactly one elevator candidate, at sn-11, joining floors 0 and 1 twice.
    const QString projectPath = test::sourcePath(QStringLiteral("resources/demo/bispebjerg.waymark"));
    auto project = readProjectFile(projectPath);
    ASSERT_TRUE(project);
    ASSERT_TRUE(loadProjectMaps(project.value(), projectPath).empty());
    sim::PressureSimOptions o;
    o.seed = 3;
    auto route = sim::simulateRouteRun(project.value(), QStringLiteral("entrance"), o);
    ASSERT_TRUE(route) << route.error().toString().toStdString();
    const sim::RouteRun& r = route.value();
    auto s = segmentPressure(r.run.log);
    ASSERT_TRUE(s);
    ASSERT_EQ(s.value().floors.size(), 2u);
    PressureMapParameters p;
    p.quantity = MapQuantity::Temperature;
    auto m = buildPressureMap(r.run.log, r.path, s.value(), p);
    ASSERT_TRUE(m) << m.error().toString().toStdString();
    ASSERT_EQ(m.value().candidates.size(), 1u);
    const ElevatorCandidate& c = m.value().candidates.front();
    EXPECT_NEAR(c.x, r.elevator.x, 0.3);
    EXPECT_NEAR(c.y, r.elevator.y, 0.3);
    ASSERT_EQ(c.rides.size(), 2u);
    EXPECT_EQ(c.floorsJoined[0], (std::pair<int, int>{0, 1}));
    EXPECT_EQ(c.floorsJoined[1], (std::pair<int, int>{1, 0}));
    // The rides are the simulator's, within 2 s.
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_NEAR(c.rides[i].first, r.run.rides[i].first, 2.0);
        EXPECT_NEAR(c.rides[i].second, r.run.rides[i].second, 2.0);
    }
    // The warmest cell is near the first POI (poi-8 of the entrance map).
    const QuantityGrid& g = m.value().grid;
    double best = -1e9, bx = 0, by = 0;
    for (int row = 0; row < g.height; ++row)
        for (int column = 0; column < g.width; ++column)
            if (!std::isnan(g.at(column, row)) && g.at(column, row) > best) {
                best = g.at(column, row);
                bx = g.originX + (column + 0.5) * g.cellM;
                by = g.originY + (row + 0.5) * g.cellM;
            }
    const Poi* poi = project.value().poisOnMap(QStringLiteral("entrance")).front();
    EXPECT_LT(std::hypot(bx - poi->pose.x, by - poi->pose.y), 1.5);
    EXPECT_GT(g.max - g.min, 1.0);
}
