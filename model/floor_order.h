#pragma once

#include "project.h"

#include <QString>

#include <utility>
#include <vector>

namespace waymark {

/// Floor orders are kept contiguous: 0 for the lowest floor up to n - 1 for the highest. Each function
/// gives the floors whose order must change to keep them so, and their new orders.
using FloorOrders = std::vector<std::pair<QString, int>>;

/// The orders the other floors take once `removedId` is gone (those above it move down one).
FloorOrders floorOrdersWithout(const Project& project, const QString& removedId);
/// The orders when `floorId` moves to `order` (clamped to the floors there are) and the floors between
/// its old and new place move over to make room.
FloorOrders floorOrdersMoving(const Project& project, const QString& floorId, int order);
/// Closes the gaps of a project read from an older file (0, 1, 4, 5 → 0, 1, 2, 3); floors of equal order
/// keep the order they have in the file.
void makeFloorOrdersContiguous(Project& project);

} // namespace waymark
