// Floor orders stay 0..n-1 (issue 14, "saved floor order values with gaps"): removing or moving a floor
// renumbers the others in the same undo step, and undo gives back exactly the orders there were.
#include "model/document.h"
#include "model/floor_order.h"

#include <gtest/gtest.h>

using namespace waymark;

namespace {

/// Basement to third floor, listed in the project out of their order.
Project building() {
    Project p;
    const auto floor = [](const char* id, int order, double elevation) {
        return Floor{QString::fromLatin1(id), QString::fromLatin1(id), order, elevation, std::nullopt};
    };
    p.floors = {floor("first", 2, 4.0), floor("basement", 0, -3.5), floor("third", 4, 12.0),
                floor("ground", 1, 0.0), floor("second", 3, 8.0)};
    return p;
}

/// "id:order" of every floor, bottom-up.
std::vector<std::string> orders(const Project& p) {
    std::vector<std::string> out;
    for (const Floor* f : p.floorsByOrder())
        out.push_back(f->id.toStdString() + ":" + std::to_string(f->order));
    return out;
}

using Orders = std::vector<std::string>;

} // namespace

TEST(FloorOrder, RemovingAFloorClosesTheGapInTheSameStep) {
    Document doc(building(), QString());
    const std::vector<Floor> before = doc.project().floors;
    ASSERT_TRUE(doc.remove(ObjectKind::Floor, QStringLiteral("first")));
    EXPECT_EQ(orders(doc.project()), (Orders{"basement:0", "ground:1", "second:2", "third:3"}));
    ASSERT_EQ(doc.undoStack()->count(), 1);
    EXPECT_EQ(doc.undoStack()->text(0), QStringLiteral("Remove floor “first”"));
    doc.undoStack()->undo();
    EXPECT_EQ(doc.project().floors, before); // the same floors, orders and places in the list
    doc.undoStack()->redo();
    EXPECT_EQ(orders(doc.project()), (Orders{"basement:0", "ground:1", "second:2", "third:3"}));
}

TEST(FloorOrder, RemovingSeveralFloorsAtOnceLeavesNoGap) {
    Document doc(building(), QString());
    const std::vector<Floor> before = doc.project().floors;
    doc.removeAll(
        {{ObjectKind::Floor, QStringLiteral("ground")}, {ObjectKind::Floor, QStringLiteral("third")}});
    EXPECT_EQ(orders(doc.project()), (Orders{"basement:0", "first:1", "second:2"}));
    doc.undoStack()->undo();
    EXPECT_EQ(doc.project().floors, before);
}

TEST(FloorOrder, MovingAFloorMovesThoseItPasses) {
    Document doc(building(), QString());
    const std::vector<Floor> before = doc.project().floors;
    // The basement typed in as order 3: it goes above the second floor; ground to second move down.
    ASSERT_TRUE(doc.setProperty(ObjectKind::Floor, QStringLiteral("basement"), Property::Order, 3));
    EXPECT_EQ(orders(doc.project()), (Orders{"ground:0", "first:1", "second:2", "basement:3", "third:4"}));
    ASSERT_EQ(doc.undoStack()->count(), 1);
    EXPECT_EQ(doc.undoStack()->text(0), QStringLiteral("Move floor “basement” to order 3"));
    doc.undoStack()->undo();
    EXPECT_EQ(doc.project().floors, before);

    // Down, and past the top: the top.
    ASSERT_TRUE(doc.setProperty(ObjectKind::Floor, QStringLiteral("second"), Property::Order, 1));
    EXPECT_EQ(orders(doc.project()), (Orders{"basement:0", "second:1", "ground:2", "first:3", "third:4"}));
    ASSERT_TRUE(doc.setProperty(ObjectKind::Floor, QStringLiteral("ground"), Property::Order, 40));
    EXPECT_EQ(orders(doc.project()), (Orders{"basement:0", "second:1", "first:2", "third:3", "ground:4"}));
    // Its own place again: nothing to do, nothing pushed.
    const int steps = doc.undoStack()->count();
    EXPECT_TRUE(doc.setProperty(ObjectKind::Floor, QStringLiteral("ground"), Property::Order, 4));
    EXPECT_EQ(doc.undoStack()->count(), steps);
    EXPECT_FALSE(
        doc.setProperty(ObjectKind::Floor, QStringLiteral("ground"), Property::Order, QStringLiteral("x")));
}

TEST(FloorOrder, GapsAndTiesOfAnOlderFileCloseUpInTheirOrder) {
    Project p = building();
    // As an older build left them: 0, 1, 4, 5, 5. Third and second tie; third comes first in the list.
    p.floors[1].order = 0; // basement
    p.floors[3].order = 1; // ground
    p.floors[0].order = 4; // first
    p.floors[2].order = 5; // third
    p.floors[4].order = 5; // second
    makeFloorOrdersContiguous(p);
    EXPECT_EQ(orders(p), (Orders{"basement:0", "ground:1", "first:2", "third:3", "second:4"}));
}
