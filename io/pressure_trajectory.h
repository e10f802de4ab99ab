#pragma once

#include "model/pressure_map.h"
#include "model/result.h"

#include <QString>

#include <string_view>

namespace waymark {

/// Reads a robot's path in the TUM trajectory format (`timestamp tx ty tz qx qy qz qw` per line,
/// separated by blanks, `#` comments; as trajectory.txt of an exploration run): the timed positions in
/// the map frame, for matching pressure samples to places. Times must not go back (a step back of more
/// than 1 ms refuses the file with its line); every bad line is refused with its number.
Result<TimedPath> parsePressureTrajectory(std::string_view text, const QString& path);
Result<TimedPath> readPressureTrajectory(const QString& path);

/// Writes a path in the TUM format (z 0, identity orientation), atomically.
Status writePressureTrajectory(const QString& path, const TimedPath& trajectory);

} // namespace waymark
