#include "edge_cost_schedule.h"

#include <QStringList>

#include <algorithm>
#include <cmath>

namespace waymark {

namespace {

const char* const kDayNames[] = {"mon", "tue", "wed", "thu", "fri", "sat", "sun"};
const char* const kDayTitles[] = {"Mon", "Tue", "Wed", "Thu", "Fri", "Sat", "Sun"};

} // namespace

WeekTime weekTime(int day, int hour, int minute, double second) {
    return wrapWeekTime((day - 1) * kSecondsPerDay + hour * 3600.0 + minute * 60.0 + second);
}

WeekTime wrapWeekTime(double seconds) {
    if (!std::isfinite(seconds))
        return 0.0;
    double t = std::fmod(seconds, kSecondsPerWeek);
    if (t < 0)
        t += kSecondsPerWeek;
    return t >= kSecondsPerWeek ? 0.0 : t;
}

QString formatWeekTime(WeekTime t) {
    const long long total = std::llround(wrapWeekTime(t)) % 604800;
    const int day = int(total / 86400), hour = int(total % 86400 / 3600), minute = int(total % 3600 / 60),
              second = int(total % 60);
    QString text = QStringLiteral("%1 %2:%3")
                       .arg(QLatin1String(kDayTitles[day]))
                       .arg(hour, 2, 10, QLatin1Char('0'))
                       .arg(minute, 2, 10, QLatin1Char('0'));
    if (second != 0)
        text += QStringLiteral(":%1").arg(second, 2, 10, QLatin1Char('0'));
    return text;
}

std::optional<int> dayFromString(const QString& text) {
    const QString t = text.trimmed().toLower();
    static const QStringList full{QStringLiteral("monday"),    QStringLiteral("tuesday"),
                                  QStringLiteral("wednesday"), QStringLiteral("thursday"),
                                  QStringLiteral("friday"),    QStringLiteral("saturday"),
                                  QStringLiteral("sunday")};
    for (int d = 0; d < 7; ++d)
        if (t == QLatin1String(kDayNames[d]) || t == full[d])
            return d + 1;
    return std::nullopt;
}

QString dayToString(int day) {
    return day >= 1 && day <= 7 ? QString::fromLatin1(kDayNames[day - 1]) : QString();
}

QString EdgeCostSchedule::problem() const {
    for (std::size_t i = 0; i < windows.size(); ++i) {
        const ScheduleWindow& w = windows[i];
        const QString where = QStringLiteral("windows[%1]").arg(i);
        if (w.startMinute < 0 || w.startMinute >= 1440 || w.endMinute <= 0 || w.endMinute > 1440)
            return where + QStringLiteral(": times must lie within 00:00..24:00");
        if (w.endMinute <= w.startMinute)
            return where + QStringLiteral(": ends before it starts (split a window that spans midnight)");
        if (!(w.multiplier > 0) || !std::isfinite(w.multiplier))
            return where + QStringLiteral(": the multiplier must be a positive number");
        if ((w.days & 0x7f) == 0)
            return where + QStringLiteral(": applies on no day");
    }
    return {};
}

ScheduleProfile::ScheduleProfile()
    : m_starts{0.0}
    , m_multipliers{1.0} {}

ScheduleProfile::ScheduleProfile(const EdgeCostSchedule& schedule) {
    struct Interval {
        double start, end, multiplier;
    };
    std::vector<Interval> intervals;
    std::vector<double> bounds{0.0, kSecondsPerWeek};
    for (const ScheduleWindow& w : schedule.windows)
        for (int day = 1; day <= 7; ++day)
            if (w.appliesOn(day)) {
                const double base = (day - 1) * kSecondsPerDay;
                intervals.push_back({base + w.startMinute * 60.0, base + w.endMinute * 60.0, w.multiplier});
                bounds.push_back(intervals.back().start);
                bounds.push_back(intervals.back().end);
            }
    std::sort(bounds.begin(), bounds.end());
    bounds.erase(std::unique(bounds.begin(), bounds.end()), bounds.end());
    for (std::size_t i = 0; i + 1 < bounds.size(); ++i) {
        const double mid = (bounds[i] + bounds[i + 1]) / 2;
        double m = 0.0;
        bool covered = false;
        for (const Interval& iv : intervals)
            if (iv.start <= mid && mid < iv.end) {
                m = covered ? std::max(m, iv.multiplier) : iv.multiplier;
                covered = true;
            }
        if (!covered)
            m = 1.0;
        if (!m_multipliers.empty() && m_multipliers.back() == m)
            continue; // merge equal neighbours
        m_starts.push_back(bounds[i]);
        m_multipliers.push_back(m);
    }
    m_minMultiplier = *std::min_element(m_multipliers.begin(), m_multipliers.end());
}

double ScheduleProfile::multiplierAt(WeekTime t) const {
    const auto it = std::upper_bound(m_starts.begin(), m_starts.end(), wrapWeekTime(t));
    return m_multipliers[std::size_t(it - m_starts.begin()) - 1];
}

double ScheduleProfile::travelTime(double nominalS, WeekTime enter) const {
    if (m_multipliers.size() == 1)
        return nominalS * m_multipliers.front();
    double t = wrapWeekTime(enter);
    std::size_t i = std::size_t(std::upper_bound(m_starts.begin(), m_starts.end(), t) - m_starts.begin()) - 1;
    double remaining = nominalS, elapsed = 0.0;
    for (;;) {
        const double segmentEnd = i + 1 < m_starts.size() ? m_starts[i + 1] : kSecondsPerWeek;
        const double m = m_multipliers[i];
        const double fits = (segmentEnd - t) / m; // nominal seconds that fit before the boundary
        if (remaining <= fits)
            return elapsed + remaining * m;
        elapsed += segmentEnd - t;
        remaining -= fits;
        t = segmentEnd;
        if (++i == m_starts.size()) {
            i = 0;
            t = 0.0;
        }
    }
}

} // namespace waymark
