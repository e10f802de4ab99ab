#pragma once

#include "model/result.h"
#include "model/trajectory.h"

#include <QString>

namespace waymark {

/// Reads a path in the TUM RGB-D benchmark format, as SLAM tools write it: one sample a line,
/// `timestamp tx ty tz qx qy qz qw` (seconds, metres, a unit quaternion), `#` comment lines and blank
/// lines skipped. Times must increase strictly; each problem is reported with its line.
Result<Trajectory> readTumTrajectory(const QString& path);

/// The same from text already read (`path` names it in errors).
Result<Trajectory> parseTumTrajectory(const QByteArray& text, const QString& path);

/// Writes a path in the TUM format (atomically), with `comment` as a `#` header line.
Status writeTumTrajectory(const QString& path, const Trajectory& trajectory, const QString& comment = {});

} // namespace waymark
