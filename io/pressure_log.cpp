#include "pressure_log.h"

#include "bounded_file.h"

#include "csv_fields.h"

#include "model/huge_pages.h"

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

using namespace csv;

constexpr int kMaxNotes = 20;
// Steps back in time that are sorted rather than refused: this many, or this fraction of all steps.
constexpr std::size_t kBackwardStepsAllowed = 3;
constexpr double kBackwardFractionAllowed = 0.01;

bool isTimeName(QString n) {
    n.remove(QLatin1String("altimeter")); // iOS SensorLog: altimeterPressure(kPa) is no time
    if (n.contains(QLatin1String("altitude")) || n.contains(QLatin1String("press")))
        return false;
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

bool isInteger(std::string_view s) {
    return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

/// The columns of a line of `ros2 topic echo --csv` of sensor_msgs/msg/FluidPressure (no header is
/// written; the fields in message order: header.stamp.sec, header.stamp.nanosec, header.frame_id,
/// fluid_pressure in Pa, variance), or nothing when the line is not one.
std::optional<QStringList> rosFluidPressureColumns(const std::vector<std::string_view>& fields) {
    double v = 0;
    if (fields.size() != 5 || !isInteger(fields[0]) || !isInteger(fields[1]) || fields[1].size() > 9 ||
        parseNumber(fields[2], false, v) == NumberParse::Ok ||
        parseNumber(fields[3], false, v) != NumberParse::Ok ||
        parseNumber(fields[4], false, v) != NumberParse::Ok)
        return std::nullopt;
    return QStringList{QStringLiteral("header.stamp.sec"), QStringLiteral("header.stamp.nanosec"),
                       QStringLiteral("header.frame_id"), QStringLiteral("fluid_pressure"),
                       QStringLiteral("variance")};
}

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
    std::size_t headerPos = 0;
    for (;;) {
        headerPos = pos;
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
    Column nanoseconds; // ROS 2 stamps: seconds and nanoseconds in two columns
    if (const auto rosNames = rosFluidPressureColumns(fields)) {
        // `ros2 topic echo --csv` writes no header: the data start on this line.
        names = *rosNames;
        pos = headerPos;
        --lineNumber;
        timeCandidates.push_back({0, names[0]});
        nanoseconds = {1, names[1]};
        pressure = {3, names[3]};
    } else if (double v = 0; fields.size() >= 2 && parseNumber(fields[0], false, v) == NumberParse::Ok &&
                             parseNumber(fields[1], false, v) == NumberParse::Ok) {
        return fileError(path, QStringLiteral("line %1").arg(headerLine),
                         QStringLiteral("no header line: the first line holds numbers (expected a header "
                                        "naming a time and a pressure column, or the output of `ros2 topic "
                                        "echo --csv` of sensor_msgs/FluidPressure: sec, nanosec, frame_id, "
                                        "fluid_pressure, variance)"));
    }
    for (int i = 0; i < names.size() && nanoseconds.index < 0; ++i) {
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

    // The time columns that can be read, absolute clocks first (they let a reference log be aligned by
    // clock); the next one is taken when a column turns out to be degenerate.
    struct TimeChoice {
        Column column;
        TimeKind kind;
    };
    std::vector<TimeChoice> timeChoices;
    for (const Column& c : timeCandidates) {
        for (const auto& row : firstRows)
            if (std::size_t(c.index) < row.size() && !row[std::size_t(c.index)].empty()) {
                if (const auto kind =
                        classifyTime(headerUnit(c.name.toLower()), row[std::size_t(c.index)], decimalComma))
                    timeChoices.push_back({c, *kind});
                break;
            }
    }
    std::stable_sort(timeChoices.begin(), timeChoices.end(), [](const TimeChoice& a, const TimeChoice& b) {
        return (a.kind != TimeKind::Seconds) > (b.kind != TimeKind::Seconds);
    });
    if (timeChoices.empty())
        return fileError(path, QStringLiteral("line %1").arg(dataStartLine),
                         QStringLiteral("the time column “%1” holds neither numbers nor ISO 8601 timestamps")
                             .arg(timeCandidates.front().name));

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

    // The rows, read again with the next time column when the first one is degenerate.
    PressureLog log;
    QStringList timeNotes;
    std::vector<double> times;
    std::vector<double> pressures;
    std::vector<double> temperatures;
    std::vector<int> lines;
    Column time;
    bool absolute = false;
    double epochBase = 0.0; // absolute times are kept relative to the first row to keep precision
    double epochScale = 1.0;
    bool temperatureDecided = false;
    for (std::size_t choice = 0;; ++choice) {
        time = timeChoices[choice].column;
        const TimeKind timeKind = timeChoices[choice].kind;
        log = PressureLog{};
        log.notes = timeNotes;
        log.timeColumn = time.name;
        log.timeFormat =
            nanoseconds.index >= 0 ? QStringLiteral("ROS stamp (sec, nanosec)") : toString(timeKind);
        log.pressureColumn = pressure.name;
        log.pressureUnit = byMagnitude;
        log.temperatureColumn = temperature.index >= 0 ? temperature.name : QString();
        absolute = timeKind != TimeKind::Seconds;
        const double relativeScale = // a relative time column in ms
            headerUnit(time.name.toLower()) == QLatin1String("ms") ? 1e-3 : 1.0;
        const double scale = absolute ? timeScale(timeKind) : relativeScale;
        epochScale = scale;
        const int needed = std::max({time.index, pressure.index, temperature.index, nanoseconds.index}) + 1;
        times.clear();
        pressures.clear();
        temperatures.clear();
        lines.clear();
        const std::size_t estimate = text.size() / std::max<std::size_t>(8, header.size() / 2 + 4);
        reserveHugePages(times, estimate);
        reserveHugePages(pressures, estimate);
        reserveHugePages(lines, estimate);
        if (temperature.index >= 0)
            reserveHugePages(temperatures, estimate);
        std::size_t missing = 0;
        auto note = [&](int line, const QString& message) {
            if (log.notes.size() < kMaxNotes)
                log.notes << QStringLiteral("line %1: %2").arg(line).arg(message);
        };
        bool temperatureInKelvin = false;
        temperatureDecided = false;
        bool haveBase = false;
        int otherUnitLine = 0; // the first row whose value is an air pressure in another unit
        double otherUnitValue = 0;

        pos = dataStart;
        lineNumber = dataStartLine;
        std::string_view line;
        while (pos < text.size()) {
            pos = splitNextLine(text, pos, delimiter, fields, line);
            ++lineNumber;
            if (line.empty() || (line.size() == 1 && line[0] == '\r'))
                continue;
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
            const double raw = p;
            p *= toHpa;
            if (p < 300 || p > 1100) {
                for (double other : {0.01, 1.0, 10.0})
                    if (other != toHpa && raw * other >= 300 && raw * other <= 1100 && otherUnitLine == 0) {
                        otherUnitLine = lineNumber;
                        otherUnitValue = raw;
                    }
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
            if (nanoseconds.index >= 0) {
                double ns = 0;
                if (parseNumber(fields[std::size_t(nanoseconds.index)], false, ns) != NumberParse::Ok) {
                    ++log.skippedRows;
                    note(lineNumber, QStringLiteral("nanosec is not a number"));
                    continue;
                }
                t += ns * 1e-9;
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
        if (otherUnitLine > 0)
            return fileError(path, QStringLiteral("line %1").arg(otherUnitLine),
                             QStringLiteral("pressure %1 is in another unit than the rows before it (%2): "
                                            "mixed units, two logs joined? Split the file or convert it")
                                 .arg(otherUnitValue)
                                 .arg(byMagnitude));
        if (log.skippedRows * 10 > log.dataRows) {
            Error e = fileError(path, {},
                                QStringLiteral("%1 of %2 rows cannot be read; is this a pressure log?")
                                    .arg(log.skippedRows)
                                    .arg(log.dataRows));
            e.details = log.notes;
            return e;
        }
        // A degenerate time column (one value, or rounded so that most rows share one: a spreadsheet
        // turned 1681643423393773000 into 1.68164E+18) is no clock: take the next time column.
        std::size_t repeats = 0;
        for (std::size_t i = 1; i < times.size(); ++i)
            repeats += times[i] == times[i - 1];
        if (times.size() < 2 || repeats * 2 < times.size() - 1)
            break;
        const QString what =
            repeats + 1 == times.size()
                ? QStringLiteral("the time column “%1” holds the same value on all %2 rows")
                      .arg(time.name)
                      .arg(times.size())
                : QStringLiteral("the time column “%1” repeats its value on %2 of %3 rows (rounded?)")
                      .arg(time.name)
                      .arg(repeats)
                      .arg(times.size());
        if (choice + 1 == timeChoices.size())
            return fileError(path, QStringLiteral("line %1").arg(lines.front()),
                             what + QStringLiteral(": no usable time; export the log with its times at full "
                                                   "precision (or with a seconds_elapsed column)"));
        timeNotes << what + QStringLiteral("; using “%1” instead").arg(timeChoices[choice + 1].column.name);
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
    std::size_t backwards = 0, firstBackwards = 0;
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
        if (backwards++ == 0) {
            firstBackwards = i;
            if (log.notes.size() < kMaxNotes)
                log.notes << QStringLiteral("line %1: time goes back by %2 s; rows sorted by time")
                                 .arg(lines[i])
                                 .arg(back, 0, 'f', 3);
        }
    }
    // A few rows out of order (two clocks merged, a buffered write) are sorted; when many steps go back
    // the rows are not a time series at all (shuffled, several logs interleaved), and the typical step the
    // tolerance above comes from means nothing either.
    const std::size_t backwardsAllowed =
        std::max(kBackwardStepsAllowed, std::size_t(kBackwardFractionAllowed * double(times.size() - 1)));
    if (backwards > backwardsAllowed)
        return fileError(path, QStringLiteral("line %1").arg(lines[firstBackwards]),
                         QStringLiteral("time goes back on %1 of %2 rows (more than %3 % of them): not a "
                                        "log in time order (shuffled, or several logs interleaved?); sort "
                                        "it by time, or split it, and read it again")
                             .arg(backwards)
                             .arg(times.size())
                             .arg(kBackwardFractionAllowed * 100, 0, 'f', 0));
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
        s.startEpochS = epochBase * epochScale + first;
    s.timeS = std::move(times);
    s.pressureHpa = std::move(pressures);
    if (temperature.index >= 0 && temperatureDecided)
        s.temperatureC = std::move(temperatures);
    return log;
}

Result<PressureLog> readPressureLog(const QString& path) {
    QFile file;
    // A regular file, so that its size bounds what is mapped or read.
    if (Status s = openRegularFile(file, path, QStringLiteral("a pressure log")))
        return *s;
    if (file.size() == 0)
        return Error{path, {}, QStringLiteral("empty file: expected a header line and samples"), {}};
    // Mapped, not read: a week of 10 Hz samples is a few hundred MB.
    if (const uchar* data = file.map(0, file.size()))
        return parsePressureLog(
            std::string_view(reinterpret_cast<const char*>(data), std::size_t(file.size())), path);
    const QByteArray bytes = file.read(file.size());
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
