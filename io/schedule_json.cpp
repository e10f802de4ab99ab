#include "schedule_json.h"

#include "model/project_validator.h"

#include <QJsonObject>
#include <QRegularExpression>
#include <QSet>

namespace waymark {

namespace {

std::optional<int> parseMinutes(const QString& text, bool allowEndOfDay) {
    static const QRegularExpression pattern(QStringLiteral("^(\\d{1,2}):(\\d{2})$"));
    const auto match = pattern.match(text);
    if (!match.hasMatch())
        return std::nullopt;
    const int hour = match.captured(1).toInt(), minute = match.captured(2).toInt();
    if (minute > 59 || hour > 24 || (hour == 24 && (minute != 0 || !allowEndOfDay)))
        return std::nullopt;
    return hour * 60 + minute;
}

QString formatMinutes(int minutes) {
    return QStringLiteral("%1:%2")
        .arg(minutes / 60, 2, 10, QLatin1Char('0'))
        .arg(minutes % 60, 2, 10, QLatin1Char('0'));
}

ScheduleWindow readWindow(JsonFields& f) {
    ScheduleWindow w;
    const QJsonArray days = f.optionalArray("days");
    if (!days.isEmpty()) {
        w.days = 0;
        for (int i = 0; i < days.size(); ++i) {
            const auto day = dayFromString(days.at(i).toString());
            if (!days.at(i).isString() || !day) {
                f.fail(QStringLiteral("days[%1]: expected a weekday (mon, tue, wed, thu, fri, sat, sun)")
                           .arg(i));
                return w;
            }
            w.days |= std::uint8_t(1u << (*day - 1));
        }
    }
    const QString from = f.string("from"), to = f.string("to");
    if (f.failed())
        return w;
    const auto start = parseMinutes(from, false), end = parseMinutes(to, true);
    if (!start)
        f.fail(QStringLiteral("from: expected a time of day HH:MM, got “%1”").arg(from));
    else if (!end)
        f.fail(QStringLiteral("to: expected a time of day HH:MM (up to 24:00), got “%1”").arg(to));
    else if (*end <= *start)
        f.fail(QStringLiteral("to: the window ends (%1) before it starts (%2); split a window that spans "
                              "midnight in two")
                   .arg(to, from));
    else {
        w.startMinute = *start;
        w.endMinute = *end;
    }
    w.multiplier = f.number("multiplier");
    if (!f.failed() && !(w.multiplier > 0))
        f.fail(QStringLiteral("multiplier: must be a positive number"));
    return w;
}

} // namespace

std::vector<EdgeCostSchedule> readSchedules(JsonFields& root) {
    std::vector<EdgeCostSchedule> out;
    QSet<QString> ids;
    root.forEachObject(root.optionalArray("schedules"), "schedules", [&](JsonFields& f) {
        EdgeCostSchedule s;
        s.id = f.string("id");
        s.name = f.optionalString("name");
        if (!f.failed() && !isValidId(s.id))
            f.fail(QStringLiteral("id: “%1” may only use letters, digits, '_', '-' and '.'").arg(s.id));
        if (!f.failed() && ids.contains(s.id))
            f.fail(QStringLiteral("id: “%1” is used by another schedule").arg(s.id));
        ids.insert(s.id);
        f.forEachObject(f.array("windows"), "windows",
                        [&](JsonFields& w) { s.windows.push_back(readWindow(w)); });
        out.push_back(std::move(s));
    });
    return out;
}

QJsonArray schedulesToJson(const std::vector<EdgeCostSchedule>& schedules) {
    QJsonArray list;
    for (const EdgeCostSchedule& s : schedules) {
        QJsonArray windows;
        for (const ScheduleWindow& w : s.windows) {
            QJsonArray days;
            for (int d = 1; d <= 7; ++d)
                if (w.appliesOn(d))
                    days.append(dayToString(d));
            windows.append(QJsonObject{{QStringLiteral("days"), days},
                                       {QStringLiteral("from"), formatMinutes(w.startMinute)},
                                       {QStringLiteral("to"), formatMinutes(w.endMinute)},
                                       {QStringLiteral("multiplier"), w.multiplier}});
        }
        QJsonObject o{{QStringLiteral("id"), s.id}, {QStringLiteral("windows"), windows}};
        if (!s.name.isEmpty())
            o.insert(QStringLiteral("name"), s.name);
        list.append(o);
    }
    return list;
}

} // namespace waymark
