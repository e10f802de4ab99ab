#include "pressure_log.h"

#include <QFile>
#include <QSaveFile>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <numeric>
#include <optional>
#include <string>

namespace waymark {

namespace {

constexpr int kMaxNotes = 20;

std::string_view trim(std::string_view s) {
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
        s.remove_suffix(1);
    if (s.size() >= 2 && s.front() == '"' && s.back() == '"')
        s = s.substr(1, s.size() - 2);
    return s;
}

/// Splits one line into fields (quotes respected, no escaped quotes inside fields: CSV loggers write none).
void splitLine(std::string_view line, char delimiter, std::vector<std::string_view>& fields) {
    fields.clear();
    std::size_t start = 0;
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (c == '"')
            quoted = !quoted;
        else if (c == delimiter && !quoted) {
            fields.push_back(trim(line.substr(start, i - start)));
            start = i + 1;
        }
    }
    fields.push_back(trim(line.substr(start)));
}

enum class NumberParse { Ok, Missing, Invalid };

NumberParse parseNumber(std::string_view s, bool decimalComma, double& out) {
    if (s.empty())
        return NumberParse::Missing;
    char buffer[64];
    if (decimalComma) {
        if (s.size() >= sizeof buffer)
            return NumberParse::Invalid;
        std::copy(s.begin(), s.end(), buffer);
        std::replace(buffer, buffer + s.size(), ',', '.');
        s = std::string_view(buffer, s.size());
    }
    if (s.front() == '+')
        s.remove_prefix(1);
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
    if (ec != std::errc() || end != s.data() + s.size())
        return NumberParse::Invalid;
    return std::isfinite(out) ? NumberParse::Ok : NumberParse::Missing; // "nan", "inf": no reading
}

int digits(std::string_view s, std::size_t at, std::size_t count, bool& ok) {
    int v = 0;
    if (at + count > s.size()) {
        ok = false;
        return 0;
    }
    for (std::size_t i = at; i < at + count; ++i) {
        if (s[i] < '0' || s[i] > '9') {
            ok = false;
            return 0;
        }
        v = v * 10 + (s[i] - '0');
    }
    return v;
}

/// Days since 1970-01-01 of a civil date (H. Hinnant's algorithm).
long long daysFromCivil(int y, int m, int d) {
    y -= m <= 2;
    const long long era = (y >= 0 ? y : y - 399) / 400;
    const unsigned yoe = unsigned(y - era * 400);
    const unsigned doy = unsigned((153 * (m + (m > 2 ? -3 : 9)) + 2) / 5 + d - 1);
    const unsigned doe = yoe * 365 + yoe / 4 - yoe / 100 + doy;
    return era * 146097 + (long long)doe - 719468;
}

/// "YYYY-MM-DD[T| ]HH:MM[:SS[.fff]][Z|±HH[:MM]]" as seconds since 1970 UTC (no zone: taken as UTC).
std::optional<double> parseIso8601(std::string_view s) {
    bool ok = true;
    const int year = digits(s, 0, 4, ok);
    if (!ok || s.size() < 16 || s[4] != '-' || s[7] != '-' || (s[10] != 'T' && s[10] != ' ') || s[13] != ':')
        return std::nullopt;
    const int month = digits(s, 5, 2, ok);
    const int day = digits(s, 8, 2, ok);
    const int hour = digits(s, 11, 2, ok);
    const int minute = digits(s, 14, 2, ok);
    if (!ok || month < 1 || month > 12 || day < 1 || day > 31 || hour > 23 || minute > 59)
        return std::nullopt;
    double seconds = 0.0;
    std::size_t i = 16;
    if (i < s.size() && s[i] == ':') {
        const int sec = digits(s, i + 1, 2, ok);
        if (!ok || sec > 60)
            return std::nullopt;
        seconds = sec;
        i += 3;
        if (i < s.size() && (s[i] == '.' || s[i] == ',')) {
            double scale = 0.1;
            ++i;
            const std::size_t fracStart = i;
            for (; i < s.size() && s[i] >= '0' && s[i] <= '9'; ++i, scale /= 10)
                seconds += (s[i] - '0') * scale;
            if (i == fracStart)
                return std::nullopt;
        }
    }
    double offset = 0.0;
    if (i < s.size()) {
        if (s[i] == 'Z' || s[i] == 'z') {
            ++i;
        } else if (s[i] == '+' || s[i] == '-') {
            const int sign = s[i] == '+' ? 1 : -1;
            const int oh = digits(s, i + 1, 2, ok);
            i += 3;
            int om = 0;
            if (i < s.size()) {
                if (s[i] == ':')
                    ++i;
                om = digits(s, i, 2, ok);
                i += 2;
            }
            if (!ok)
                return std::nullopt;
            offset = sign * (oh * 3600.0 + om * 60.0);
        }
    }
    if (i != s.size())
        return std::nullopt;
    return double(daysFromCivil(year, month, day)) * 86400.0 + hour * 3600.0 + minute * 60.0 + seconds -
           offset;
}

/// The unit written in a header: "Pressure (hPa)" -> "hpa", "time_s" -> "s", "[Pa]" -> "pa".
QString headerUnit(const QString& name) {
    const int open = std::max(name.lastIndexOf(QLatin1Char('(')), name.lastIndexOf(QLatin1Char('[')));
    if (open >= 0) {
        QString unit = name.mid(open + 1);
        unit.chop(unit.endsWith(QLatin1Char(')')) || unit.endsWith(QLatin1Char(']')) ? 1 : 0);
        return unit.trimmed();
    }
    const int sep = std::max(name.lastIndexOf(QLatin1Char('_')), name.lastIndexOf(QLatin1Char(' ')));
    return sep >= 0 ? name.mid(sep + 1) : QString();
}

bool isTimeName(const QString& n) {
    return n.contains(QLatin1String("time")) || n.contains(QLatin1String("date")) ||
           n.contains(QLatin1String("elapsed")) || n == QLatin1String("t") ||
           n.startsWith(QLatin1String("t ")) || n.startsWith(QLatin1String("t_")) ||
           n.startsWith(QLatin1String("t("));
}

bool isPressureName(const QString& n) {
    if (n.contains(QLatin1String("relative")) || n.contains(QLatin1String("altitude")))
        return false;
    return n.contains(QLatin1String("press")) || n.contains(QLatin1String("baro")) ||
           n == QLatin1String("p") || n.startsWith(QLatin1String("p (")) ||
           n.startsWith(QLatin1String("p_")) || n.contains(QLatin1String("hpa")) ||
           n.contains(QLatin1String("mbar"));
}

bool isTemperatureName(const QString& n) {
    return n.contains(QLatin1String("temp"));
}

enum class TimeKind { Seconds, EpochSeconds, EpochMillis, EpochMicros, EpochNanos, Iso };

QString toString(TimeKind k) {
    switch (k) {
    case TimeKind::Seconds:
        return QStringLiteral("seconds");
    case TimeKind::EpochSeconds:
        return QStringLiteral("seconds since 1970");
    case TimeKind::EpochMillis:
        return QStringLiteral("milliseconds since 1970");
    case TimeKind::EpochMicros:
        return QStringLiteral("microseconds since 1970");
    case TimeKind::EpochNanos:
        return QStringLiteral("nanoseconds since 1970");
    case TimeKind::Iso:
        return QStringLiteral("ISO 8601");
    }
    return {};
}

double timeScale(TimeKind k) {
    switch (k) {
    case TimeKind::EpochMillis:
        return 1e-3;
    case TimeKind::EpochMicros:
        return 1e-6;
    case TimeKind::EpochNanos:
        return 1e-9;
    default:
        return 1.0;
    }
}

/// What a time column holds, from its header unit and the magnitude of its first value.
std::optional<TimeKind> classifyTime(const QString& unit, std::string_view first, bool decimalComma) {
    if (parseIso8601(first))
        return TimeKind::Iso;
    double v = 0;
    if (parseNumber(first, decimalComma, v) != NumberParse::Ok)
        return std::nullopt;
    const double a = std::abs(v);
    if (unit == QLatin1String("ns") || a > 1e17)
        return TimeKind::EpochNanos;
    if (unit == QLatin1String("us") || unit == QStringLiteral("µs") || a > 1e14)
        return TimeKind::EpochMicros;
    if (unit == QLatin1String("ms"))
        return a > 1e11 ? TimeKind::EpochMillis : TimeKind::Seconds; // relative ms are scaled below
    if (a > 1e11)
        return TimeKind::EpochMillis;
    if (a > 1e8)
        return TimeKind::EpochSeconds;
    return TimeKind::Seconds;
}

struct Column {
    int index = -1;
    QString name;
};

Error fileError(const QString& path, const QString& location, const QString& message) {
    return Error{path, location, message, {}};
}

} // namespace

Result<PressureLog> parsePressureLog(std::string_view text, const QString& path) {
    if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF")
        text.remove_prefix(3);

    // Lines as (number, view), found lazily by the main loop; first the header.
    std::size_t pos = 0;
    int lineNumber = 0;
    auto nextLine = [&](std::string_view& line) {
        if (pos >= text.size())
            return false;
        const std::size_t end = text.find('\n', pos);
        line = text.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
        pos = end == std::string_view::npos ? text.size() : end + 1;
        ++lineNumber;
        return true;
    };
    std::string_view header;
    for (;;) {
        if (!nextLine(header))
            return fileError(path, {}, QStringLiteral("empty file: expected a header line and samples"));
        const std::string_view t = trim(header);
        if (!t.empty() && t.front() != '#')
            break;
    }
    const int headerLine = lineNumber;

    char delimiter = ',';
    {
        std::size_t best = 0;
        for (char d : {',', ';', '\t'}) {
            const auto count = std::size_t(std::count(header.begin(), header.end(), d));
            if (count > best) {
                best = count;
                delimiter = d;
            }
        }
        if (best == 0)
            return fileError(
                path, QStringLiteral("line %1").arg(headerLine),
                QStringLiteral("expected a header with a time and a pressure column separated by "
                               "commas, semicolons or tabs"));
    }
    std::vector<std::string_view> fields;
    splitLine(header, delimiter, fields);
    QStringList names;
    for (std::string_view f : fields)
        names << QString::fromUtf8(f.data(), qsizetype(f.size()));

    std::vector<Column> timeCandidates;
    Column pressure;
    Column temperature;
    for (int i = 0; i < names.size(); ++i) {
        const QString n = names[i].toLower();
        if (isTimeName(n))
            timeCandidates.push_back({i, names[i]});
        else if (pressure.index < 0 && isPressureName(n))
            pressure = {i, names[i]};
        else if (temperature.index < 0 && isTemperatureName(n))
            temperature = {i, names[i]};
    }
    const QString headerLocation = QStringLiteral("line %1").arg(headerLine);
    if (timeCandidates.empty())
        return fileError(path, headerLocation,
                         QStringLiteral("no time column (expected a header such as time, timestamp, "
                                        "seconds_elapsed or \"Time (s)\"; found %1)")
                             .arg(names.join(QStringLiteral(", "))));
    if (pressure.index < 0)
        return fileError(path, headerLocation,
                         QStringLiteral("no pressure column (expected a header such as pressure, baro or "
                                        "\"Pressure (hPa)\"; found %1)")
                             .arg(names.join(QStringLiteral(", "))));

    // The first data rows decide the decimal separator, the time column and kind, and the pressure unit.
    const std::size_t dataStart = pos;
    const int dataStartLine = lineNumber;
    bool decimalComma = false;
    std::vector<double> pressureSample;
    std::vector<std::vector<std::string>> firstRows;
    {
        std::string_view line;
        while (firstRows.size() < 200 && nextLine(line)) {
            if (trim(line).empty())
                continue;
            splitLine(line, delimiter, fields);
            if (int(fields.size()) <= pressure.index)
                continue;
            std::vector<std::string> row;
            for (std::string_view f : fields)
                row.emplace_back(f);
            firstRows.push_back(std::move(row));
        }
        if (delimiter != ',')
            for (const auto& row : firstRows) {
                const std::string& p = row[std::size_t(pressure.index)];
                if (p.find(',') != std::string::npos && p.find('.') == std::string::npos) {
                    decimalComma = true;
                    break;
                }
            }
        for (const auto& row : firstRows) {
            double v = 0;
            if (parseNumber(row[std::size_t(pressure.index)], decimalComma, v) == NumberParse::Ok)
                pressureSample.push_back(v);
        }
    }
    if (pressureSample.empty())
        return fileError(
            path, QStringLiteral("line %1").arg(dataStartLine),
            QStringLiteral("no readable pressure in the first rows of column “%1”").arg(pressure.name));

    Column time;
    TimeKind timeKind = TimeKind::Seconds;
    {
        // Prefer a column with absolute times (it lets a reference log be aligned by clock).
        int bestRank = -1;
        for (const Column& c : timeCandidates) {
            std::optional<TimeKind> kind;
            for (const auto& row : firstRows)
                if (std::size_t(c.index) < row.size() && !row[std::size_t(c.index)].empty()) {
                    kind =
                        classifyTime(headerUnit(c.name.toLower()), row[std::size_t(c.index)], decimalComma);
                    break;
                }
            if (!kind)
                continue;
            const int rank = *kind == TimeKind::Seconds ? 0 : 1;
            if (rank > bestRank) {
                bestRank = rank;
                time = c;
                timeKind = *kind;
            }
        }
        if (time.index < 0)
            return fileError(
                path, QStringLiteral("line %1").arg(dataStartLine),
                QStringLiteral("the time column “%1” holds neither numbers nor ISO 8601 timestamps")
                    .arg(timeCandidates.front().name));
    }
    double relativeScale = 1.0; // a relative time column in ms
    if (timeKind == TimeKind::Seconds && headerUnit(time.name.toLower()) == QLatin1String("ms"))
        relativeScale = 1e-3;

    // Pressure unit: the header's, checked against the magnitude of the values.
    std::vector<double> sorted = pressureSample;
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
    const double typical = sorted[sorted.size() / 2];
    QString byMagnitude;
    if (typical >= 30000 && typical <= 110000)
        byMagnitude = QStringLiteral("Pa");
    else if (typical >= 300 && typical <= 1100)
        byMagnitude = QStringLiteral("hPa");
    else if (typical >= 30 && typical <= 110)
        byMagnitude = QStringLiteral("kPa");
    const QString unitText = headerUnit(pressure.name.toLower());
    QString byHeader;
    if (unitText == QLatin1String("hpa") || unitText == QLatin1String("mbar") ||
        unitText == QLatin1String("mb") || unitText == QLatin1String("millibar"))
        byHeader = QStringLiteral("hPa");
    else if (unitText == QLatin1String("kpa"))
        byHeader = QStringLiteral("kPa");
    else if (unitText == QLatin1String("pa"))
        byHeader = QStringLiteral("Pa");
    if (byMagnitude.isEmpty())
        return fileError(
            path, QStringLiteral("column “%1”").arg(pressure.name),
            QStringLiteral("values around %1 are not an air pressure in Pa, hPa or kPa").arg(typical));
    if (!byHeader.isEmpty() && byHeader != byMagnitude)
        return fileError(path, QStringLiteral("column “%1”").arg(pressure.name),
                         QStringLiteral("the header says %1 but the values (around %2) are in %3")
                             .arg(byHeader)
                             .arg(typical)
                             .arg(byMagnitude));
    const double toHpa = byMagnitude == QLatin1String("Pa")    ? 0.01
                         : byMagnitude == QLatin1String("kPa") ? 10.0
                                                               : 1.0;

    // The rows.
    PressureLog log;
    log.timeColumn = time.name;
    log.timeFormat = toString(timeKind);
    log.pressureColumn = pressure.name;
    log.pressureUnit = byMagnitude;
    log.temperatureColumn = temperature.index >= 0 ? temperature.name : QString();
    const bool absolute = timeKind != TimeKind::Seconds;
    const double scale = absolute ? timeScale(timeKind) : relativeScale;
    const int needed = std::max({time.index, pressure.index, temperature.index}) + 1;
    std::vector<double> times;
    std::vector<double> pressures;
    std::vector<double> temperatures;
    std::vector<int> lines;
    const std::size_t estimate = text.size() / std::max<std::size_t>(8, header.size() / 2 + 4);
    times.reserve(estimate);
    pressures.reserve(estimate);
    lines.reserve(estimate);
    if (temperature.index >= 0)
        temperatures.reserve(estimate);
    std::size_t missing = 0;
    auto note = [&](int line, const QString& message) {
        if (log.notes.size() < kMaxNotes)
            log.notes << QStringLiteral("line %1: %2").arg(line).arg(message);
    };
    bool temperatureInKelvin = false;
    bool temperatureDecided = false;
    double epochBase = 0.0; // absolute times are kept relative to the first row to keep precision
    bool haveBase = false;

    pos = dataStart;
    lineNumber = dataStartLine;
    std::string_view line;
    while (nextLine(line)) {
        // Fast path: no quotes, split by hand.
        if (line.empty() || (line.size() == 1 && line[0] == '\r'))
            continue;
        splitLine(line, delimiter, fields);
        if (fields.size() == 1 && fields[0].empty())
            continue;
        ++log.dataRows;
        if (int(fields.size()) < needed) {
            ++log.skippedRows;
            note(lineNumber,
                 QStringLiteral("%1 field(s), expected at least %2").arg(fields.size()).arg(needed));
            continue;
        }
        double p = 0;
        const NumberParse pp = parseNumber(fields[std::size_t(pressure.index)], decimalComma, p);
        if (pp == NumberParse::Missing) {
            ++log.skippedRows;
            ++missing;
            note(lineNumber, QStringLiteral("no pressure (empty or NaN)"));
            continue;
        }
        if (pp == NumberParse::Invalid) {
            ++log.skippedRows;
            note(lineNumber,
                 QStringLiteral("pressure “%1” is not a number")
                     .arg(QString::fromUtf8(fields[std::size_t(pressure.index)].data(),
                                            qsizetype(fields[std::size_t(pressure.index)].size()))));
            continue;
        }
        p *= toHpa;
        if (p < 300 || p > 1100) {
            ++log.skippedRows;
            note(lineNumber, QStringLiteral("pressure %1 hPa is outside 300–1100 hPa").arg(p));
            continue;
        }
        double t = 0;
        const std::string_view tf = fields[std::size_t(time.index)];
        if (timeKind == TimeKind::Iso) {
            const auto iso = parseIso8601(tf);
            if (!iso) {
                ++log.skippedRows;
                note(lineNumber, QStringLiteral("time “%1” is not an ISO 8601 timestamp")
                                     .arg(QString::fromUtf8(tf.data(), qsizetype(tf.size()))));
                continue;
            }
            t = *iso;
        } else if (parseNumber(tf, decimalComma, t) != NumberParse::Ok) {
            ++log.skippedRows;
            note(lineNumber, QStringLiteral("time “%1” is not a number")
                                 .arg(QString::fromUtf8(tf.data(), qsizetype(tf.size()))));
            continue;
        }
        if (!haveBase) {
            epochBase = t;
            haveBase = true;
        }
        times.push_back((t - epochBase) * scale);
        pressures.push_back(p);
        lines.push_back(lineNumber);
        if (temperature.index >= 0) {
            double c = std::numeric_limits<double>::quiet_NaN();
            if (parseNumber(fields[std::size_t(temperature.index)], decimalComma, c) != NumberParse::Ok)
                c = std::numeric_limits<double>::quiet_NaN();
            if (!temperatureDecided && std::isfinite(c)) {
                temperatureInKelvin = c > 150; // no indoor air is 150 °C
                temperatureDecided = true;
            }
            temperatures.push_back(temperatureInKelvin ? c - 273.15 : c);
        }
    }
    if (missing > 0 && log.notes.size() < kMaxNotes)
        log.notes << QStringLiteral("%1 row(s) without a pressure skipped").arg(missing);
    if (times.empty())
        return fileError(path, {},
                         QStringLiteral("no readable samples (%1 row(s) skipped)").arg(log.skippedRows));
    if (log.skippedRows * 10 > log.dataRows) {
        Error e = fileError(path, {},
                            QStringLiteral("%1 of %2 rows cannot be read; is this a pressure log?")
                                .arg(log.skippedRows)
                                .arg(log.dataRows));
        e.details = log.notes;
        return e;
    }

    // Order: sort small steps back, refuse large ones.
    std::vector<double> dts;
    dts.reserve(std::min<std::size_t>(times.size(), 10000));
    for (std::size_t i = 1; i < times.size() && dts.size() < 10000; ++i)
        if (times[i] > times[i - 1])
            dts.push_back(times[i] - times[i - 1]);
    double typicalDt = 0.0;
    if (!dts.empty()) {
        std::nth_element(dts.begin(), dts.begin() + std::ptrdiff_t(dts.size() / 2), dts.end());
        typicalDt = dts[dts.size() / 2];
    }
    const double tolerance = std::max(1.0, 5 * typicalDt);
    std::size_t backwards = 0;
    for (std::size_t i = 1; i < times.size(); ++i) {
        if (times[i] >= times[i - 1])
            continue;
        const double back = times[i - 1] - times[i];
        if (back > tolerance)
            return fileError(
                path, QStringLiteral("line %1").arg(lines[i]),
                QStringLiteral("time goes back by %1 s (from %2 s at line %3): two logs joined or "
                               "a clock reset? Split the file and read the parts separately")
                    .arg(back, 0, 'f', 3)
                    .arg(times[i - 1], 0, 'f', 3)
                    .arg(lines[i - 1]));
        if (backwards++ == 0 && log.notes.size() < kMaxNotes)
            log.notes << QStringLiteral("line %1: time goes back by %2 s; rows sorted by time")
                             .arg(lines[i])
                             .arg(back, 0, 'f', 3);
    }
    PressureSeries& s = log.series;
    if (backwards > 0) {
        std::vector<std::size_t> order(times.size());
        std::iota(order.begin(), order.end(), 0);
        std::stable_sort(order.begin(), order.end(),
                         [&](std::size_t a, std::size_t b) { return times[a] < times[b]; });
        auto permute = [&](std::vector<double>& v) {
            if (v.empty())
                return;
            std::vector<double> out(v.size());
            for (std::size_t i = 0; i < order.size(); ++i)
                out[i] = v[order[i]];
            v = std::move(out);
        };
        permute(times);
        permute(pressures);
        permute(temperatures);
        std::vector<int> sortedLines(lines.size());
        for (std::size_t i = 0; i < order.size(); ++i)
            sortedLines[i] = lines[order[i]];
        lines = std::move(sortedLines);
        log.notes << QStringLiteral("%1 row(s) were out of time order").arg(backwards);
    }
    // Gaps are kept: the segmentation spans them. Report them.
    const double gapLimit = std::max(5.0, 10 * typicalDt);
    std::size_t gaps = 0;
    for (std::size_t i = 1; i < times.size(); ++i)
        if (times[i] - times[i - 1] > gapLimit && gaps++ < 5 && log.notes.size() < kMaxNotes)
            log.notes << QStringLiteral("line %1: %2 s without samples before this row")
                             .arg(lines[i])
                             .arg(times[i] - times[i - 1], 0, 'f', 1);
    if (gaps > 5 && log.notes.size() < kMaxNotes)
        log.notes << QStringLiteral("%1 gaps of more than %2 s in all").arg(gaps).arg(gapLimit, 0, 'f', 1);

    const double first = times.front();
    for (double& t : times)
        t -= first;
    if (absolute)
        s.startEpochS = epochBase * scale + first;
    s.timeS = std::move(times);
    s.pressureHpa = std::move(pressures);
    if (temperature.index >= 0 && temperatureDecided)
        s.temperatureC = std::move(temperatures);
    return log;
}

Result<PressureLog> readPressureLog(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return Error::io(path, QStringLiteral("cannot open: %1").arg(file.errorString()));
    if (file.size() == 0)
        return Error{path, {}, QStringLiteral("empty file: expected a header line and samples"), {}};
    // Mapped, not read: a week of 10 Hz samples is a few hundred MB.
    if (const uchar* data = file.map(0, file.size()))
        return parsePressureLog(
            std::string_view(reinterpret_cast<const char*>(data), std::size_t(file.size())), path);
    const QByteArray bytes = file.readAll();
    return parsePressureLog(std::string_view(bytes.constData(), std::size_t(bytes.size())), path);
}

Status writePressureLog(const QString& path, const PressureSeries& series, PressureLogFormat format) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return Error::io(path, QStringLiteral("cannot write: %1").arg(file.errorString()));
    const bool temperature = series.hasTemperature() && format == PressureLogFormat::Waymark;
    std::string out;
    switch (format) {
    case PressureLogFormat::Waymark:
        out = temperature ? "time_s,pressure_hpa,temperature_c\n" : "time_s,pressure_hpa\n";
        break;
    case PressureLogFormat::Phyphox:
        out = "\"Time (s)\",\"Pressure (hPa)\"\n";
        break;
    case PressureLogFormat::SensorLogger:
        out = "time,seconds_elapsed,pressure\n";
        break;
    }
    out.reserve(series.size() * 40 + 64);
    char buffer[48];
    auto number = [&](double v, int precision) {
        const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, precision);
        out.append(buffer, r.ptr);
    };
    const double epoch = series.startEpochS.value_or(0.0);
    for (std::size_t i = 0; i < series.size(); ++i) {
        if (format == PressureLogFormat::SensorLogger) {
            const auto ns = static_cast<long long>(std::llround((epoch + series.timeS[i]) * 1e9));
            const auto r = std::to_chars(buffer, buffer + sizeof buffer, ns);
            out.append(buffer, r.ptr);
            out += ',';
        }
        number(series.timeS[i], 3);
        out += ',';
        number(series.pressureHpa[i], 4);
        if (temperature) {
            out += ',';
            number(series.temperatureC[i], 2);
        }
        out += '\n';
        if (out.size() > (1 << 22)) {
            file.write(out.data(), qint64(out.size()));
            out.clear();
        }
    }
    file.write(out.data(), qint64(out.size()));
    if (!file.commit())
        return Error::io(path, QStringLiteral("cannot write: %1").arg(file.errorString()));
    return std::nullopt;
}

} // namespace waymark
