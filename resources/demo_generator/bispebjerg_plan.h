#pragma once

#include "floor_plan.h"

namespace waymark::demo {

/// The 1st floor of Bispebjerg Hospital building 60 as the thesis describes it (DESIGN.md §6): from west
/// to east the Intensive Care Unit, the Waiting Room (with the elevator lobby and, north of it, the
/// Mammography wing), the Offices and the Acute Medical Attention unit with its entrance.
FloorPlan firstFloorPlan();

/// The ground floor below it: clinics, the main entrance hall with the same elevators, a service corridor
/// with pharmacy, central storage, kitchen and the robots' charging niche, and a supply tunnel behind the
/// south rooms from the entrance hall to the goods reception (a second way between hall and corridor).
FloorPlan groundFloorPlan();

} // namespace waymark::demo
