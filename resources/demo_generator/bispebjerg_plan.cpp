#include "bispebjerg_plan.h"

#include <vector>

namespace waymark::demo {

namespace {

// Both storeys share the footprint of building 60: 112 m x 40 m (about 4500 m²), a corridor along the
// middle (y 18.5..21.5), a front row of rooms on either side and a back row behind it.
constexpr double kWidth = 112.0, kHeight = 40.0;
constexpr double kCorridorSouth = 18.5, kCorridorNorth = 21.5;
constexpr double kSouthBack = 9.5, kNorthBack = 30.5;
constexpr double kOuter = 0.3;

void shell(FloorPlan& p) {
    p.fill({0, 0, kWidth, kHeight}, Surface::Free);
    p.outline({0, 0, kWidth, kHeight}, kOuter);
    p.wallH(kOuter, kWidth - kOuter, kCorridorSouth);
    p.wallH(kOuter, kWidth - kOuter, kCorridorNorth);
}

/// A row of rooms between partitions at `xs`, on the south (front row 9.5..18.5) or north
/// (21.5..30.5) side of the corridor, each with a door 1.2 m from its west wall; closed rooms show
/// as unknown behind a wall, as a robot never saw inside them.
void frontRooms(FloorPlan& p, const std::vector<double>& xs, bool south, const std::vector<bool>& open) {
    const double y0 = south ? kSouthBack : kCorridorNorth, y1 = south ? kCorridorSouth : kNorthBack;
    const double doorY = south ? kCorridorSouth : kCorridorNorth;
    p.wallH(xs.front(), xs.back(), south ? kSouthBack : kNorthBack);
    for (std::size_t i = 0; i < xs.size(); ++i)
        p.wallV(xs[i], y0, y1);
    for (std::size_t i = 0; i + 1 < xs.size(); ++i) {
        if (open[i]) {
            p.doorH(xs[i] + 1.3, doorY);
        } else {
            p.fill({xs[i] + 0.1, y0 + 0.1, xs[i + 1] - 0.1, y1 - 0.1}, Surface::Hidden);
        }
    }
}

/// The back rows (0.3..9.5 and 30.5..39.7) between `x0` and `x1`: store rooms nobody opened.
void closedBackRow(FloorPlan& p, double x0, double x1, bool south) {
    const double y0 = south ? kOuter : kNorthBack + 0.1, y1 = south ? kSouthBack - 0.1 : kHeight - kOuter;
    p.fill({x0 + 0.1, y0, x1 - 0.1, y1}, Surface::Hidden);
    p.wallV(x0, y0, y1);
    p.wallV(x1, y0, y1);
}

void bed(FloorPlan& p, double cx, double wallY, bool againstSouthWall) {
    const double y0 = againstSouthWall ? wallY + 0.2 : wallY - 2.3;
    p.fill({cx - 0.5, y0, cx + 0.5, y0 + 2.1}, Surface::Wall);
}

void desk(FloorPlan& p, double x, double y) {
    p.fill({x, y, x + 1.6, y + 0.8}, Surface::Wall);
}

void chairRow(FloorPlan& p, double x0, double x1, double y) {
    for (double x = x0; x + 0.45 <= x1; x += 0.65)
        p.fill({x, y, x + 0.45, y + 0.45}, Surface::Wall);
}

/// Two elevator shafts (doors closed: walls with an unknown cabin behind) and a stairwell on the north
/// side of the lobby, at the same place on every storey.
void elevatorCore(FloorPlan& p) {
    p.fill({36.8, 27.0, 44.6, 30.7}, Surface::Hidden);
    for (const Rect& shaft : {Rect{37.0, 27.0, 40.5, 30.5}, Rect{40.9, 27.0, 44.4, 30.5}}) {
        p.fill(shaft, Surface::Hidden);
        p.outline(shaft, 0.25);
    }
    const Rect stairs{49.0, 27.0, 53.0, 31.5};
    p.fill(stairs, Surface::Hidden);
    p.outline(stairs, 0.2);
}

} // namespace

FloorPlan firstFloorPlan() {
    FloorPlan p(kWidth, kHeight);
    shell(p);

    // Intensive Care Unit (west): patient rooms with a bed each, the open nurse station opposite.
    frontRooms(p, {kOuter, 5.6, 10.9, 16.2, 21.5, 27.0}, true, {true, false, true, true, true});
    for (double cx : {3.0, 13.6, 18.9, 24.2})
        bed(p, cx, kSouthBack, true);
    closedBackRow(p, kOuter, 27.0, true);
    frontRooms(p, {kOuter, 4.6, 9.0}, false, {true, false});
    p.fill({9.0, kCorridorNorth - 0.2, 19.0, kCorridorNorth + 0.2},
           Surface::Free); // station open to the corridor
    p.wallH(9.0, 19.0, 27.0);
    p.fill({11.0, 25.6, 17.0, 26.2}, Surface::Wall); // station counter
    frontRooms(p, {19.0, 23.0, 27.0}, false, {true, true});
    desk(p, 24.0, 28.5);
    closedBackRow(p, kOuter, 27.0, false);
    p.fill({9.1, 27.1, 18.9, kNorthBack - 0.1}, Surface::Hidden);
    p.wallH(9.0, 19.0, kNorthBack);

    // Waiting room (centre): the hall open to the corridor with rows of chairs; the elevator lobby north.
    p.wallV(27.0, kSouthBack, kCorridorSouth);
    p.wallV(53.0, kSouthBack, kCorridorSouth);
    p.wallH(27.0, 53.0, kSouthBack);
    p.fill({35.0, kCorridorSouth - 0.2, 43.0, kCorridorSouth + 0.2}, Surface::Free);
    for (double y : {11.0, 12.6, 14.2})
        chairRow(p, 29.5, 42.5, y);
    p.fill({45.0, 16.2, 49.5, 16.8}, Surface::Wall); // reception desk
    p.doorH(31.0, kSouthBack);                       // to the toilets
    p.fill({27.1, kOuter, 35.0, kSouthBack - 0.1}, Surface::Free);
    p.wallV(31.0, kOuter, 5.0);
    p.wallH(27.0, 35.0, 5.0);
    p.doorV(31.0, 7.2);
    closedBackRow(p, 35.0, 53.0, true);
    p.wallV(27.0, kOuter, kSouthBack);
    p.fill({33.0, kCorridorNorth - 0.2, 53.0, kCorridorNorth + 0.2},
           Surface::Free); // lobby open to the corridor
    frontRooms(p, {27.0, 33.0}, false, {true});
    p.wallH(33.0, 45.0, 27.0);
    p.wallH(48.0, 53.0, 27.0);
    elevatorCore(p);
    p.doorH(51.0, 27.0, 1.0);

    // Mammography (north wing off the lobby): a corridor north with screening rooms either side.
    p.wallV(45.0, 27.0, kHeight - kOuter);
    p.wallV(48.0, 31.5, kHeight - kOuter);
    p.wallV(33.0, 27.0, kHeight - kOuter);
    p.wallH(33.0, 37.0, 30.5);
    p.wallH(33.0, 45.0, 35.0);
    p.wallH(48.0, 53.0, 35.5);
    p.wallV(53.0, 27.0, kHeight - kOuter);
    p.fill({33.1, 27.1, 36.9, 30.4}, Surface::Hidden);
    for (const auto& [x, y] : {std::pair{45.0, 33.0}, std::pair{45.0, 37.5}})
        p.doorV(x, y);
    for (const auto& [x, y] : {std::pair{48.0, 33.5}, std::pair{48.0, 37.5}})
        p.doorV(x, y);
    p.fill({39.0, 31.5, 41.0, 33.0}, Surface::Wall); // mammography unit
    p.fill({39.0, 36.5, 41.0, 38.0}, Surface::Wall);
    p.fill({45.6, 39.0, 47.4, 39.4}, Surface::Wall); // reception counter at the corridor's end
    desk(p, 50.0, 38.3);

    // Offices (east of the waiting room): 3.5 m offices, a lab and the medical secretariat.
    frontRooms(p, {53.0, 56.5, 60.0, 63.5, 67.0, 70.5, 77.5, 81.0}, true,
               {true, true, false, true, true, true, false});
    for (double x : {54.3, 57.8, 64.8, 68.3})
        desk(p, x, 16.9);
    p.fill({71.0, kSouthBack + 0.2, 77.0, kSouthBack + 0.9}, Surface::Wall); // lab benches
    p.fill({76.3, 11.0, 77.0, 16.0}, Surface::Wall);
    closedBackRow(p, 53.0, 81.0, true);
    frontRooms(p, {53.0, 56.5, 60.0, 67.0, 70.5, 74.0, 81.0}, false, {false, true, true, true, false, true});
    for (double x : {61.0, 64.5})
        desk(p, x, 28.8);
    desk(p, 71.2, 28.8);
    desk(p, 76.0, 28.8);
    closedBackRow(p, 53.0, 81.0, false);

    // Acute Medical Attention (east): treatment bays open to the corridor, reception, the entrance.
    p.wallV(81.0, kSouthBack, kCorridorSouth);
    p.wallH(81.0, kWidth - kOuter, kSouthBack);
    p.fill({88.0, kCorridorSouth - 0.2, 100.0, kCorridorSouth + 0.2}, Surface::Free);
    for (double x = 84.0; x <= 104.0; x += 3.4) {
        p.wallV(x, kSouthBack, 13.8, 0.1); // bay partitions
        bed(p, x + 1.7, kSouthBack, true);
    }
    p.wallV(106.0, kSouthBack, kCorridorSouth);
    p.doorH(108.5, kCorridorSouth);
    closedBackRow(p, 81.0, kWidth - kOuter, true);
    frontRooms(p, {81.0, 85.0, 88.0}, false, {true, false});
    p.fill({88.0, kCorridorNorth - 0.2, 96.0, kCorridorNorth + 0.2}, Surface::Free);
    p.wallH(88.0, 96.0, 27.0);
    p.fill({89.0, 25.0, 95.0, 25.6}, Surface::Wall); // AMA reception counter
    p.wallV(88.0, kCorridorNorth, kNorthBack);
    frontRooms(p, {96.0, 100.0, 104.0, 108.0}, false, {true, true, false});
    p.wallV(108.0, kCorridorNorth, kNorthBack);
    closedBackRow(p, 81.0, kWidth - kOuter, false);
    p.fill({88.1, 27.1, 95.9, kNorthBack - 0.1}, Surface::Hidden);
    p.wallH(88.0, 96.0, kNorthBack);
    p.doorV(kWidth - 0.15, 20.0, 2.4); // the AMA entrance: sliding doors in the east wall
    return p;
}

FloorPlan groundFloorPlan() {
    FloorPlan p(kWidth, kHeight);
    shell(p);

    // West: outpatient clinic rooms.
    frontRooms(p, {kOuter, 6.0, 11.5, 17.0, 22.0, 27.0}, true, {true, true, false, true, true});
    for (double x : {2.0, 7.7, 18.5, 23.5})
        desk(p, x, 16.9);
    closedBackRow(p, kOuter, 27.0, true);
    frontRooms(p, {kOuter, 6.0, 11.5, 17.0, 22.0, 27.0}, false, {false, true, true, false, true});
    closedBackRow(p, kOuter, 27.0, false);

    // Entrance hall: open from the main entrance (south wall) to the corridor, the information desk,
    // the elevator lobby north.
    p.fill({29.0, kCorridorSouth - 0.2, 51.0, kCorridorSouth + 0.2}, Surface::Free);
    p.wallV(27.0, kOuter, kCorridorSouth);
    p.wallV(53.0, kOuter, kCorridorSouth);
    p.doorH(40.0, 0.15, 4.0);                      // main entrance
    p.fill({43.0, 7.0, 48.0, 7.6}, Surface::Wall); // information desk
    p.fill({47.4, 7.0, 48.0, 9.5}, Surface::Wall);
    for (double y : {12.0, 13.6})
        chairRow(p, 30.0, 36.0, y);
    p.fill({32.0, 3.0, 33.0, 4.0}, Surface::Wall); // pillars
    p.fill({47.0, 3.0, 48.0, 4.0}, Surface::Wall);
    p.fill({33.0, kCorridorNorth - 0.2, 53.0, kCorridorNorth + 0.2}, Surface::Free);
    frontRooms(p, {27.0, 33.0}, false, {true});
    p.wallH(33.0, 53.0, 27.0);
    elevatorCore(p);
    p.doorH(51.0, 27.0, 1.0);
    p.fill({33.1, 27.1, 36.9, kHeight - kOuter}, Surface::Hidden);
    p.fill({44.5, 27.1, 48.9, kHeight - kOuter}, Surface::Hidden);
    closedBackRow(p, 33.0, 53.0, false);

    // East: the service corridor with pharmacy, central storage, kitchen and the robots' chargers.
    frontRooms(p, {53.0, 58.0, 66.0, 70.0, 84.0, 90.0, 96.0}, true, {false, true, false, true, true, false});
    for (double x = 59.0; x < 65.0; x += 2.0)
        p.fill({x, 10.5, x + 0.6, 16.5}, Surface::Wall); // pharmacy shelves
    for (double x = 71.5; x < 83.0; x += 2.5)
        p.fill({x, 10.5, x + 1.0, 16.0}, Surface::Wall); // storage racks
    desk(p, 86.0, 16.9);
    closedBackRow(p, 53.0, 96.0, true);
    frontRooms(p, {96.0, 104.0, kWidth - kOuter}, true, {true, false});
    closedBackRow(p, 96.0, kWidth - kOuter, true);
    frontRooms(p, {53.0, 60.0, 66.0, 74.0, 90.0, 98.0}, false, {true, false, true, true, false});
    p.fill({76.0, 27.5, 88.0, 28.3}, Surface::Wall); // kitchen counters
    p.fill({76.0, 23.5, 80.0, 25.0}, Surface::Wall);
    closedBackRow(p, 53.0, kWidth - kOuter, false);
    // Charging niche: a recess in the corridor's north wall with two docks.
    p.fill({98.0, kCorridorNorth - 0.2, 104.0, 24.0}, Surface::Free);
    p.wallH(98.0, 104.0, 24.0);
    p.wallV(98.0, kCorridorNorth, 24.0);
    p.wallV(104.0, kCorridorNorth, 24.0);
    p.fill({99.3, 23.5, 100.1, 23.9}, Surface::Wall);
    p.fill({101.9, 23.5, 102.7, 23.9}, Surface::Wall);
    p.fill({104.1, kCorridorNorth + 0.1, kWidth - kOuter, kNorthBack}, Surface::Hidden);
    p.wallH(104.0, kWidth - kOuter, kNorthBack);
    p.wallV(104.0, kCorridorNorth, kNorthBack);

    // The supply tunnel behind the south rooms, from a door in the entrance hall's east wall to the goods
    // reception, where deliveries come in; from there a door leads up through the dispatch office to the
    // service corridor. The second way between the hall and the corridor.
    p.fill({53.1, 3.3, 84.0, 5.7}, Surface::Free);
    p.wallH(53.0, 84.0, 3.2);
    p.wallH(53.0, 84.0, 5.8);
    p.doorV(53.0, 4.5);
    p.fill({84.1, kOuter, 89.9, kSouthBack - 0.1}, Surface::Free);
    p.wallV(84.0, kOuter, kSouthBack);
    p.wallV(90.0, kOuter, kSouthBack);
    p.doorV(84.0, 4.5);
    p.doorH(87.0, kSouthBack);
    p.fill({88.4, 1.0, 89.6, 2.4}, Surface::Wall); // pallets waiting to be unpacked
    return p;
}

} // namespace waymark::demo
