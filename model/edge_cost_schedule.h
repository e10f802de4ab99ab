#pragma once

#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

namespace waymark {

/// A moment of the week: seconds since Monday 00:00, local time, in [0, kSecondsPerWeek).
using WeekTime = double;
constexpr double kSecondsPerDay = 86400.0;
constexpr double kSecondsPerWeek = 7 * kSecondsPerDay;

/// `day` 1 = Monday ... 7 = Sunday (as QDate::dayOfWeek()), `hour` 0..23, `minute` 0..59.
WeekTime weekTime(int day, int hour, int minute, double second = 0.0);
/// Wraps any number of seconds into one week.
WeekTime wrapWeekTime(double seconds);
/// "Mon 09:30" (seconds shown only when not zero: "Mon 09:31:36").
QString formatWeekTime(WeekTime t);
/// "mon".."sun" (also "monday", case-insensitive) -> 1..7.
std::optional<int> dayFromString(const QString& text);
QString dayToString(int day); ///< 1 -> "mon"

/// A time-of-day window on some weekdays during which travel takes `multiplier` times as long.
struct ScheduleWindow {
    std::uint8_t days = 0x7f; ///< bit 0 = Monday ... bit 6 = Sunday
    int startMinute = 0;      ///< minutes after midnight, 0..1439
    int endMinute = 1440;     ///< exclusive; startMinute < endMinute <= 1440 (split windows at midnight)
    double multiplier = 1.0;  ///< > 0; 2 = everything on the edge takes twice as long

    bool appliesOn(int day) const { return day >= 1 && day <= 7 && (days >> (day - 1)) & 1; }

    friend bool operator==(const ScheduleWindow&, const ScheduleWindow&) = default;
};

/// An edge-cost schedule: assigned to a local map (all its local edges) or a connector, it scales the
/// expected travel time by time of day and weekday — a tunnel crowded from 9 to 10 on weekdays. Outside
/// every window the multiplier is 1; where windows overlap the largest multiplier applies.
struct EdgeCostSchedule {
    QString id;
    QString name;
    std::vector<ScheduleWindow> windows;

    /// Why the schedule is unusable ("windows[1]: ends before it starts"), or empty when it is fine.
    QString problem() const;

    friend bool operator==(const EdgeCostSchedule&, const EdgeCostSchedule&) = default;
};

/// A schedule as a piecewise-constant multiplier over the week, for fast look-ups while routing.
class ScheduleProfile {
public:
    /// The constant multiplier 1.
    ScheduleProfile();
    explicit ScheduleProfile(const EdgeCostSchedule& schedule);

    double multiplierAt(WeekTime t) const;
    /// The time it takes to traverse something that takes `nominalS` seconds at multiplier 1, entered at
    /// `enter`. The multiplier is the one in force when the edge is entered, and a window boundary
    /// crossed on the way changes the rate from there on — so leaving later never means arriving
    /// earlier (the FIFO property that keeps label-setting search exact).
    double travelTime(double nominalS, WeekTime enter) const;
    double minMultiplier() const { return m_minMultiplier; }

private:
    // Segment i covers [m_starts[i], m_starts[i + 1]) (the last one until the week's end).
    std::vector<double> m_starts;
    std::vector<double> m_multipliers;
    double m_minMultiplier = 1.0;
};

} // namespace waymark
