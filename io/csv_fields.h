#pragma once

#include <QString>

#include <optional>
#include <string_view>
#include <vector>

namespace waymark::csv {

/// `s` without surrounding blanks and carriage returns, and without one pair of enclosing quotes.
std::string_view trim(std::string_view s);

/// Splits one line into trimmed fields (quotes respected, no escaped quotes inside fields: CSV loggers
/// write none).
void splitLine(std::string_view line, char delimiter, std::vector<std::string_view>& fields);

/// The line of `text` that starts at `pos` (without its '\n') into `line` and its fields, as splitLine
/// makes them, into `fields`, in one pass over it (a week of 10 Hz samples is 6 million lines); returns
/// where the next line starts.
std::size_t splitNextLine(std::string_view text, std::size_t pos, char delimiter,
                          std::vector<std::string_view>& fields, std::string_view& line);

enum class NumberParse { Ok, Missing, Invalid };

/// A decimal number ("1.5", "1,5" with `decimalComma`, "1.68164E+18"); "nan", "inf" and "" are Missing.
NumberParse parseNumber(std::string_view s, bool decimalComma, double& out);

/// "YYYY-MM-DD[T| ]HH:MM[:SS[.fff]][ ][Z|±HH[:MM]]" as seconds since 1970 UTC (no zone: taken as UTC).
std::optional<double> parseIso8601(std::string_view s);

/// The unit written in a header: "Pressure (hPa)" -> "hpa", "time_s" -> "s", "[Pa]" -> "pa".
QString headerUnit(const QString& name);

} // namespace waymark::csv
