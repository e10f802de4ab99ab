#include "model/occupancy_grid.h"

#include <gtest/gtest.h>

using namespace waymark;

TEST(OccupancyGrid, CellCentreAndCellAtAgreeWithARotatedOrigin) {
    const OccupancyGrid grid(40, 30, 0.05, {1.0, -2.0, 0.6}, OccupancyGrid::Free);
    for (int row : {0, 7, 29})
        for (int col : {0, 13, 39}) {
            const auto cell = grid.cellAt(grid.cellCenter(col, row));
            ASSERT_TRUE(cell);
            EXPECT_EQ(cell->col, col);
            EXPECT_EQ(cell->row, row);
        }
    // The origin is the lower-left corner of cell (0, 0).
    const Point2D c = grid.cellCenter(0, 0);
    EXPECT_NEAR(c.x, 1.0 + 0.025 * std::cos(0.6) - 0.025 * std::sin(0.6), 1e-12);
    EXPECT_NEAR(c.y, -2.0 + 0.025 * std::sin(0.6) + 0.025 * std::cos(0.6), 1e-12);
}

TEST(OccupancyGrid, CellAtOutsideIsEmpty) {
    const OccupancyGrid grid(10, 10, 0.1, {0, 0, 0}, OccupancyGrid::Free);
    EXPECT_FALSE(grid.cellAt({-0.01, 0.5}));
    EXPECT_FALSE(grid.cellAt({1.0, 0.5}));
    EXPECT_FALSE(grid.cellAt({0.5, 1.0}));
    EXPECT_FALSE(grid.cellAt({std::nan(""), 0.5}));
    EXPECT_TRUE(grid.cellAt({0.99, 0.0}));
}

TEST(OccupancyGrid, CountCellsClassifiesEveryValue) {
    OccupancyGrid grid(5, 2, 0.1, {}, OccupancyGrid::Unknown);
    grid.set(0, 0, 0);
    grid.set(1, 0, 100);
    grid.set(2, 0, 100);
    grid.set(3, 0, 50);
    grid.set(4, 0, 1);
    grid.set(0, 1, 99);
    grid.set(1, 1, -7); // out of range: unknown
    grid.set(2, 1, 120);
    const CellCounts c = grid.countCells();
    EXPECT_EQ(c.free, 1u);
    EXPECT_EQ(c.occupied, 2u);
    EXPECT_EQ(c.partial, 3u);
    EXPECT_EQ(c.unknown, 4u);
}

TEST(OccupancyGrid, CopiesAreDeepAndEqual) {
    OccupancyGrid a(3, 3, 0.1, {1, 2, 0}, OccupancyGrid::Free);
    OccupancyGrid b = a;
    EXPECT_EQ(a, b);
    b.set(1, 1, OccupancyGrid::Occupied);
    EXPECT_FALSE(a == b);
    EXPECT_EQ(a.at(1, 1), OccupancyGrid::Free);
}

TEST(OccupancyGrid, RowZeroIsTheBottom) {
    OccupancyGrid grid(2, 3, 1.0, {}, OccupancyGrid::Free);
    grid.set(1, 2, OccupancyGrid::Occupied);
    EXPECT_EQ(grid.row(2)[1], OccupancyGrid::Occupied);
    EXPECT_EQ(grid.data()[2 * 2 + 1], OccupancyGrid::Occupied);
    EXPECT_GT(grid.cellCenter(1, 2).y, grid.cellCenter(1, 0).y);
}
