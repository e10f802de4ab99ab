#pragma once

#include "model/pressure_series.h"
#include "model/result.h"

#include <QString>
#include <QStringList>

#include <cstddef>
#include <string_view>

namespace waymark {

/// A pressure log read from CSV, with what the reader found out about it.
struct PressureLog {
    PressureSeries series;
    QString timeColumn; ///< the header of the column used for time
    QString timeFormat; ///< "seconds", "milliseconds since 1970", "ISO 8601", ...
    QString pressureColumn;
    QString pressureUnit;      ///< "hPa", "Pa" or "kPa" as found in the file (series is always hPa)
    QString temperatureColumn; ///< empty when the log has none
    std::size_t dataRows = 0;  ///< rows after the header
    std::size_t skippedRows = 0;
    /// Rows skipped and other repairs, each with its line number ("line 12: not a number: “1013,x”").
    /// The first 20 are listed; `skippedRows` counts them all.
    QStringList notes;
};

/// Reads a pressure log (DESIGN.md §3 "Pressure log"): CSV with a header line, separated by commas,
/// semicolons or tabs (decimal commas with the latter two), quoted fields allowed. The time column is
/// found by its name (time, timestamp, seconds_elapsed, "Time (s)", ...) and holds seconds, ms/µs/ns
/// since 1970 (by unit in the header or by magnitude) or ISO 8601 timestamps; the pressure column
/// (pressure, baro, "Pressure (hPa)", ...) holds Pa, hPa or kPa, detected from the header and checked
/// against the values' magnitude; a temperature column (°C, or K by magnitude) is optional. This reads
/// the exports of phyphox and Sensor Logger as they come.
/// Rows that cannot be read (too few fields, not a number, a pressure outside 300–1100 hPa) and rows
/// without a pressure (empty, NaN) are skipped and listed with their line numbers; more than 10 % of such
/// rows refuse the file. Timestamps that go back by a little (up to 5 sample intervals, or 1 s) are
/// sorted and reported; a larger step back refuses the file with its line (two logs concatenated?).
/// Gaps are kept (segmentation works across them) and reported.
Result<PressureLog> parsePressureLog(std::string_view text, const QString& path);
Result<PressureLog> readPressureLog(const QString& path);

enum class PressureLogFormat {
    Waymark,      ///< time_s,pressure_hpa[,temperature_c]
    Phyphox,      ///< "Time (s)","Pressure (hPa)"
    SensorLogger, ///< time (ns since 1970),seconds_elapsed,pressure (hPa)
};

/// Writes a log as CSV, atomically. Sensor Logger's format needs the series' startEpochS (else 0).
Status writePressureLog(const QString& path, const PressureSeries& series,
                        PressureLogFormat format = PressureLogFormat::Waymark);

} // namespace waymark
