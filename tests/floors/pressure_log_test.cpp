// Reading pressure logs: the phone apps' exports as they come, units, times, and bad input.
#include "io/csv_fields.h"
#include "io/pressure_log.h"

#include "support/test_files.h"

#include <QTemporaryDir>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <numeric>
#include <random>
#include <string>

using namespace waymark;

namespace {

Result<PressureLog> parse(const char* text) {
    return parsePressureLog(text, QStringLiteral("log.csv"));
}

} // namespace

TEST(PressureLog, ReadsAPhyphoxExport) {
    // phyphox "Pressure" experiment, export "CSV (Comma, decimal point)".
    auto log = parse("\"Time (s)\",\"Pressure (hPa)\"\n"
                     "1.010822917E-2,1.012513428E3\n"
                     "1.010458125E0,1.012506958E3\n"
                     "2.010431458E0,1.012520874E3\n");
    ASSERT_TRUE(log) << log.error().toString().toStdString();
    const PressureSeries& s = log.value().series;
    ASSERT_EQ(s.size(), 3u);
    EXPECT_EQ(log.value().timeColumn, QStringLiteral("Time (s)"));
    EXPECT_EQ(log.value().pressureUnit, QStringLiteral("hPa"));
    EXPECT_DOUBLE_EQ(s.timeS[0], 0.0);
    EXPECT_NEAR(s.timeS[2], 2.010431458 - 0.01010822917, 1e-12);
    EXPECT_NEAR(s.pressureHpa[1], 1012.506958, 1e-9);
    EXPECT_FALSE(s.startEpochS);
    EXPECT_FALSE(s.hasTemperature());
}

TEST(PressureLog, ReadsAPhyphoxExportWithSemicolonsAndDecimalCommas) {
    auto log = parse("\"Time (s)\";\"Pressure (hPa)\"\n0,0;1012,5\n1,0;1012,6\n");
    ASSERT_TRUE(log) << log.error().toString().toStdString();
    EXPECT_DOUBLE_EQ(log.value().series.timeS[1], 1.0);
    EXPECT_DOUBLE_EQ(log.value().series.pressureHpa[1], 1012.6);
}

TEST(PressureLog, ReadsASensorLoggerExport) {
    // Sensor Logger's Barometer.csv: time in nanoseconds since 1970, seconds_elapsed, relativeAltitude, hPa.
    auto log = parse("time,seconds_elapsed,relativeAltitude,pressure\n"
                     "1698406795123456789,0.114,0,1009.9176025390625\n"
                     "1698406796123456789,1.114,-0.0625,1009.9252319335938\n"
                     "1698406797123456789,2.114,0.125,1009.9047241210938\n");
    ASSERT_TRUE(log) << log.error().toString().toStdString();
    const PressureLog& l = log.value();
    EXPECT_EQ(l.timeColumn, QStringLiteral("time")); // the absolute clock wins over seconds_elapsed
    EXPECT_EQ(l.pressureColumn, QStringLiteral("pressure"));
    EXPECT_EQ(l.timeFormat, QStringLiteral("nanoseconds since 1970"));
    ASSERT_TRUE(l.series.startEpochS);
    EXPECT_NEAR(*l.series.startEpochS, 1698406795.123456789, 1e-6);
    EXPECT_NEAR(l.series.timeS[2], 2.0, 1e-6);
    EXPECT_NEAR(l.series.pressureHpa[2], 1009.9047241210938, 1e-9);
}

TEST(PressureLog, DetectsPascalsAndKilopascalsByMagnitude) {
    auto pa = parse("t,p\n0,101325\n1,101300\n");
    ASSERT_TRUE(pa);
    EXPECT_EQ(pa.value().pressureUnit, QStringLiteral("Pa"));
    EXPECT_DOUBLE_EQ(pa.value().series.pressureHpa[0], 1013.25);
    auto kpa = parse("timestamp,baro\n0,101.325\n1,101.3\n");
    ASSERT_TRUE(kpa);
    EXPECT_EQ(kpa.value().pressureUnit, QStringLiteral("kPa"));
    EXPECT_DOUBLE_EQ(kpa.value().series.pressureHpa[1], 1013.0);
}

TEST(PressureLog, RefusesAUnitTheValuesContradict) {
    auto log = parse("time_s,pressure (Pa)\n0,1013.2\n1,1013.1\n");
    ASSERT_FALSE(log);
    EXPECT_TRUE(log.error().message.contains(QStringLiteral("says Pa")))
        << log.error().toString().toStdString();
    EXPECT_TRUE(log.error().message.contains(QStringLiteral("hPa")));
    auto nonsense = parse("time,pressure\n0,5\n1,6\n");
    ASSERT_FALSE(nonsense);
    EXPECT_TRUE(nonsense.error().message.contains(QStringLiteral("not an air pressure")));
}

TEST(PressureLog, ReadsIso8601TimestampsWithZonesAndATemperatureColumn) {
    auto log = parse("timestamp,pressure_hpa,temperature_c\n"
                     "2026-03-02T08:00:00Z,1013.0,21.5\n"
                     "2026-03-02T09:00:00.5+01:00,1013.1,21.6\n" // 08:00:00.5 UTC
                     "2026-03-02 08:00:02,1013.2,\n");
    ASSERT_TRUE(log) << log.error().toString().toStdString();
    const PressureSeries& s = log.value().series;
    ASSERT_TRUE(s.startEpochS);
    EXPECT_DOUBLE_EQ(*s.startEpochS, 1772438400.0);
    EXPECT_DOUBLE_EQ(s.timeS[1], 0.5);
    EXPECT_DOUBLE_EQ(s.timeS[2], 2.0);
    ASSERT_TRUE(s.hasTemperature());
    EXPECT_DOUBLE_EQ(s.temperatureC[1], 21.6);
    EXPECT_TRUE(std::isnan(s.temperatureC[2]));
}

TEST(PressureLog, TakesKelvinTemperaturesByMagnitude) {
    auto log = parse("time,pressure,temperature\n0,1013,294.15\n1,1013,294.25\n");
    ASSERT_TRUE(log);
    EXPECT_NEAR(log.value().series.temperatureC[0], 21.0, 1e-9);
}

TEST(PressureLog, SkipsBadRowsAndNaNsNamingTheirLines) {
    QByteArray text = "time,pressure\n";
    for (int i = 0; i < 50; ++i) {
        if (i == 10)
            text += "10,NaN\n"; // line 12
        else if (i == 20)
            text += "20,10x3\n"; // line 22
        else if (i == 30)
            text += "30\n"; // line 32
        else if (i == 40)
            text += "40,\n"; // line 42
        else
            text += QByteArray::number(i) + ",1013." + QByteArray::number(i % 10) + "\n";
    }
    auto log = parsePressureLog(std::string_view(text.constData(), std::size_t(text.size())),
                                QStringLiteral("x.csv"));
    ASSERT_TRUE(log) << log.error().toString().toStdString();
    const PressureLog& l = log.value();
    EXPECT_EQ(l.series.size(), 46u);
    EXPECT_EQ(l.skippedRows, 4u);
    const QString notes = l.notes.join(QLatin1Char('\n'));
    EXPECT_TRUE(notes.contains(QStringLiteral("line 12: no pressure"))) << notes.toStdString();
    EXPECT_TRUE(notes.contains(QStringLiteral("line 22: pressure “10x3” is not a number")))
        << notes.toStdString();
    EXPECT_TRUE(notes.contains(QStringLiteral("line 32: 1 field(s)"))) << notes.toStdString();
    EXPECT_TRUE(notes.contains(QStringLiteral("line 42: no pressure"))) << notes.toStdString();
}

TEST(PressureLog, RefusesAFileOfMostlyBadRows) {
    auto log = parse("time,pressure\n0,1013\n1,abc\n2,abc\n3,1013\n");
    ASSERT_FALSE(log);
    EXPECT_TRUE(log.error().message.contains(QStringLiteral("2 of 4 rows")));
    EXPECT_TRUE(log.error().details.join(QLatin1Char(' ')).contains(QStringLiteral("line 3")));
}

TEST(PressureLog, SortsSlightlyUnorderedTimesAndReportsGaps) {
    auto log = parse("time,pressure\n0,1013.0\n2,1013.2\n1,1013.1\n3,1013.3\n60,1013.4\n61,1013.5\n");
    ASSERT_TRUE(log) << log.error().toString().toStdString();
    const PressureSeries& s = log.value().series;
    EXPECT_EQ(s.timeS, (std::vector<double>{0, 1, 2, 3, 60, 61}));
    EXPECT_DOUBLE_EQ(s.pressureHpa[1], 1013.1);
    const QString notes = log.value().notes.join(QLatin1Char('\n'));
    EXPECT_TRUE(notes.contains(QStringLiteral("line 4: time goes back"))) << notes.toStdString();
    EXPECT_TRUE(notes.contains(QStringLiteral("line 6: 57.0 s without samples"))) << notes.toStdString();
}

TEST(PressureLog, RefusesALargeStepBackInTime) {
    auto log = parse("time,pressure\n100,1013\n101,1013\n102,1013\n5,1013\n6,1013\n");
    ASSERT_FALSE(log);
    EXPECT_EQ(log.error().location, QStringLiteral("line 5"));
    EXPECT_TRUE(log.error().message.contains(QStringLiteral("goes back by 97")));
}

TEST(PressureLog, RefusesAShuffledLog) {
    // 1 Hz for 10 minutes, rows shuffled: every step back is within the range of the times, but half of
    // the steps go back.
    std::vector<int> rows(600);
    std::iota(rows.begin(), rows.end(), 0);
    std::shuffle(rows.begin(), rows.end(), std::mt19937(7));
    std::string text = "time,pressure\n";
    for (const int t : rows)
        text += std::to_string(t) + ",1013." + std::to_string(t % 10) + "\n";
    auto log = parsePressureLog(text, QStringLiteral("log.csv"));
    ASSERT_FALSE(log);
    EXPECT_TRUE(log.error().message.contains(QStringLiteral("not a log in time order")))
        << log.error().toString().toStdString();
    // The line of the first step back.
    std::size_t first = 1;
    while (rows[first] > rows[first - 1])
        ++first;
    EXPECT_EQ(log.error().location, QStringLiteral("line %1").arg(first + 2));
}

TEST(PressureLog, SortsAFewStepsBackInALongLog) {
    // Three swapped pairs in 1,000 rows: sorted, as one swap is in a short log.
    std::vector<int> rows(1000);
    std::iota(rows.begin(), rows.end(), 0);
    for (const int i : {100, 400, 800})
        std::swap(rows[std::size_t(i)], rows[std::size_t(i + 1)]);
    std::string text = "time,pressure\n";
    for (const int t : rows)
        text += std::to_string(t) + ",1013\n";
    auto log = parsePressureLog(text, QStringLiteral("log.csv"));
    ASSERT_TRUE(log) << log.error().toString().toStdString();
    EXPECT_TRUE(std::is_sorted(log.value().series.timeS.begin(), log.value().series.timeS.end()));
}

TEST(PressureLog, NamesWhatIsMissingInTheHeader) {
    auto noPressure = parse("time,altitude\n0,1\n");
    ASSERT_FALSE(noPressure);
    EXPECT_TRUE(noPressure.error().message.contains(QStringLiteral("no pressure column")));
    EXPECT_EQ(noPressure.error().location, QStringLiteral("line 1"));
    auto noTime = parse("# exported\npressure,x\n1013,1\n");
    ASSERT_FALSE(noTime);
    EXPECT_TRUE(noTime.error().message.contains(QStringLiteral("no time column")));
    EXPECT_EQ(noTime.error().location, QStringLiteral("line 2"));
    EXPECT_FALSE(parse(""));
    EXPECT_FALSE(parse("just one column\n1\n"));
}

TEST(PressureLog, WritesAndReadsBackEveryFormat) {
    PressureSeries s;
    s.startEpochS = 1772438400.0;
    for (int i = 0; i < 100; ++i) {
        s.timeS.push_back(i * 0.1);
        s.pressureHpa.push_back(1012.0 + 0.001 * i);
        s.temperatureC.push_back(20.0 + 0.01 * i);
    }
    QTemporaryDir dir;
    for (PressureLogFormat f :
         {PressureLogFormat::Waymark, PressureLogFormat::Phyphox, PressureLogFormat::SensorLogger}) {
        const QString path = dir.filePath(QStringLiteral("log-%1.csv").arg(int(f)));
        ASSERT_FALSE(writePressureLog(path, s, f));
        auto back = readPressureLog(path);
        ASSERT_TRUE(back) << back.error().toString().toStdString();
        const PressureSeries& r = back.value().series;
        ASSERT_EQ(r.size(), s.size());
        for (std::size_t i = 0; i < s.size(); ++i) {
            EXPECT_NEAR(r.timeS[i], s.timeS[i], 1e-6);
            EXPECT_NEAR(r.pressureHpa[i], s.pressureHpa[i], 1e-4);
        }
        EXPECT_EQ(r.hasTemperature(), f == PressureLogFormat::Waymark);
        EXPECT_EQ(bool(r.startEpochS), f == PressureLogFormat::SensorLogger);
    }
    EXPECT_TRUE(readPressureLog(dir.filePath(QStringLiteral("missing.csv"))).error().ioFailure);
}

TEST(PressureLog, TakesSecondsElapsedWhenASpreadsheetRoundedTheClock) {
    // A Sensor Logger Barometer.csv saved again by a spreadsheet: `time` (ns since 1970) became
    // 1.68164E+18 on every row; `seconds_elapsed` kept its precision.
    QByteArray text = "time,seconds_elapsed,relativeAltitude,pressure\n";
    for (int i = 0; i < 40; ++i)
        text += "1.68164E+18," + QByteArray::number(0.0937 + i * 1.0012, 'f', 4) + ",0," +
                QByteArray::number(1009.0886 - (i >= 20 ? 0.31 : 0.0), 'f', 4) + "\n";
    auto log = parsePressureLog(std::string_view(text.constData(), std::size_t(text.size())),
                                QStringLiteral("Barometer.csv"));
    ASSERT_TRUE(log) << log.error().toString().toStdString();
    const PressureLog& l = log.value();
    EXPECT_EQ(l.timeColumn, QStringLiteral("seconds_elapsed"));
    EXPECT_EQ(l.timeFormat, QStringLiteral("seconds"));
    ASSERT_EQ(l.series.size(), 40u);
    EXPECT_NEAR(l.series.timeS[39], 39 * 1.0012, 1e-9);
    EXPECT_FALSE(l.series.startEpochS); // the rounded clock is no clock
    const QString notes = l.notes.join(QLatin1Char('\n'));
    EXPECT_TRUE(notes.contains(QStringLiteral("“time” holds the same value on all 40 rows")))
        << notes.toStdString();
    EXPECT_TRUE(notes.contains(QStringLiteral("using “seconds_elapsed” instead"))) << notes.toStdString();
}

TEST(PressureLog, AClockRoundedSoThatMostRowsShareAValueIsNotUsedEither) {
    // Rounded to 6 significant digits, 10 s apart at most: most rows repeat the previous one.
    QByteArray text = "time,seconds_elapsed,pressure\n";
    for (int i = 0; i < 30; ++i)
        text += (i < 25 ? "1.68164E+18," : "1.68165E+18,") + QByteArray::number(i) + ",1009.1\n";
    auto log = parsePressureLog(std::string_view(text.constData(), std::size_t(text.size())),
                                QStringLiteral("Barometer.csv"));
    ASSERT_TRUE(log) << log.error().toString().toStdString();
    EXPECT_EQ(log.value().timeColumn, QStringLiteral("seconds_elapsed"));
    EXPECT_TRUE(
        log.value().notes.join(QLatin1Char(' ')).contains(QStringLiteral("repeats its value on 28 of 30")))
        << log.value().notes.join(QLatin1Char('\n')).toStdString();
}

TEST(PressureLog, RefusesConstantTimesWithoutAnotherTimeColumn) {
    auto log =
        parse("# exported\ntime,pressure\n1.68164E+18,1013.1\n1.68164E+18,1013.2\n1.68164E+18,1013.1\n");
    ASSERT_FALSE(log);
    EXPECT_EQ(log.error().location, QStringLiteral("line 3"));
    EXPECT_TRUE(log.error().message.contains(QStringLiteral("holds the same value on all 3 rows")))
        << log.error().toString().toStdString();
    EXPECT_TRUE(log.error().message.contains(QStringLiteral("full precision")));
}

TEST(PressureLog, ReadsRos2TopicEchoCsvOfFluidPressure) {
    // `ros2 topic echo --csv /baro sensor_msgs/msg/FluidPressure`: no header; sec, nanosec, frame_id,
    // fluid_pressure (Pa), variance.
    auto log = parse("1772438400,5000000,baro_link,101325.0,0.0\n"
                     "1772438400,105000000,baro_link,101324.5,0.0\n"
                     "1772438400,205000000,baro_link,101324.75,0.0\n");
    ASSERT_TRUE(log) << log.error().toString().toStdString();
    const PressureLog& l = log.value();
    EXPECT_EQ(l.pressureUnit, QStringLiteral("Pa"));
    EXPECT_EQ(l.pressureColumn, QStringLiteral("fluid_pressure"));
    ASSERT_EQ(l.series.size(), 3u);
    EXPECT_DOUBLE_EQ(l.series.pressureHpa[1], 1013.245);
    EXPECT_NEAR(l.series.timeS[2], 0.2, 1e-6);
    ASSERT_TRUE(l.series.startEpochS);
    EXPECT_NEAR(*l.series.startEpochS, 1772438400.005, 1e-6);
    // Another headerless file is refused with its line.
    auto other = parse("1,1013\n2,1013\n");
    ASSERT_FALSE(other);
    EXPECT_EQ(other.error().location, QStringLiteral("line 1"));
    EXPECT_TRUE(other.error().message.contains(QStringLiteral("no header line")));
}

TEST(PressureLog, ReadsRos1RostopicEchoPlotFormat) {
    // `rostopic echo -p /baro`: %time in ns, the message's fields prefixed with "field.".
    auto log = parse("%time,field.header.seq,field.header.stamp,field.header.frame_id,field.fluid_pressure,"
                     "field.variance\n"
                     "1772438400000000000,1,1772438400000000000,baro,101325.0,0.0\n"
                     "1772438400100000000,2,1772438400100000000,baro,101320.0,0.0\n");
    ASSERT_TRUE(log) << log.error().toString().toStdString();
    EXPECT_EQ(log.value().timeColumn, QStringLiteral("%time"));
    EXPECT_NEAR(log.value().series.timeS[1], 0.1, 1e-6);
    EXPECT_DOUBLE_EQ(log.value().series.pressureHpa[1], 1013.2);
}

TEST(PressureLog, ReadsAnIosSensorLogExport) {
    // SensorLog (iOS): local time with its zone, a GPS clock repeating between fixes, the altimeter in kPa.
    auto log = parse("loggingTime(txt),loggingSample(N),locationTimestamp_since1970(s),"
                     "altimeterTimestamp_sinceReboot(s),altimeterReset(bool),altimeterRelativeAltitude(m),"
                     "altimeterPressure(kPa)\n"
                     "2026-03-02 09:00:00.000 +0100,0,1772438399.5,5123.25,0,0.0,101.32510\n"
                     "2026-03-02 09:00:01.000 +0100,1,1772438399.5,5124.25,0,0.1,101.32400\n"
                     "2026-03-02 09:00:02.000 +0100,2,1772438401.5,5125.25,0,0.2,101.32300\n");
    ASSERT_TRUE(log) << log.error().toString().toStdString();
    const PressureLog& l = log.value();
    EXPECT_EQ(l.timeColumn, QStringLiteral("loggingTime(txt)"));
    EXPECT_EQ(l.pressureColumn, QStringLiteral("altimeterPressure(kPa)"));
    EXPECT_EQ(l.pressureUnit, QStringLiteral("kPa"));
    ASSERT_TRUE(l.series.startEpochS);
    EXPECT_DOUBLE_EQ(*l.series.startEpochS, 1772438400.0);
    EXPECT_DOUBLE_EQ(l.series.timeS[2], 2.0);
    EXPECT_NEAR(l.series.pressureHpa[2], 1013.23, 1e-9);
}

TEST(PressureLog, RefusesMixedUnitsWithTheLine) {
    auto log = parse("time,pressure\n0,1013.2\n1,1013.1\n2,101310\n3,1013.0\n");
    ASSERT_FALSE(log);
    EXPECT_EQ(log.error().location, QStringLiteral("line 4"));
    EXPECT_TRUE(log.error().message.contains(QStringLiteral("mixed units")))
        << log.error().toString().toStdString();
}

TEST(CsvFields, NumbersParseExactlyAsStrtodDoes) {
    // The fast path for plain decimals must give the same double as the C library (the oracle), bit for
    // bit: loggers' pressures, nanosecond clocks, negative and long fractions, and what falls back.
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> pressure(300.0, 1100.0);
    std::vector<std::string> texts{"1009.9176025390625",
                                   "1772438400123456789",
                                   "-0.0625",
                                   "0",
                                   "12345678901234567890",
                                   "1.68164E+18",
                                   "101325",
                                   "0.1",
                                   "1e-3",
                                   "9007199254740993.5"};
    char buffer[64];
    for (int i = 0; i < 2000; ++i) {
        std::snprintf(buffer, sizeof buffer, "%.*f", int(rng() % 12), pressure(rng));
        texts.emplace_back(buffer);
        std::snprintf(buffer, sizeof buffer, "%llu", static_cast<unsigned long long>(rng() >> (rng() % 40)));
        texts.emplace_back(buffer);
    }
    for (const std::string& t : texts) {
        double v = 0;
        ASSERT_EQ(csv::parseNumber(t, false, v), csv::NumberParse::Ok) << t;
        EXPECT_EQ(v, std::strtod(t.c_str(), nullptr)) << t;
    }
    double v = 0;
    EXPECT_EQ(csv::parseNumber("1.2.3", false, v), csv::NumberParse::Invalid);
    EXPECT_EQ(csv::parseNumber("-", false, v), csv::NumberParse::Invalid);
    EXPECT_EQ(csv::parseNumber("1013,25", true, v), csv::NumberParse::Ok);
    EXPECT_EQ(v, 1013.25);
}

TEST(CsvFields, SplittingEightBytesAtATimeGivesWhatACharacterByCharacterSplitGives) {
    // The oracle: the definition done the slow way — lines end at '\n', fields at delimiters outside
    // quotes, each trimmed of blanks, '\r' and one pair of quotes. Random lines of every length around
    // the eight-byte words, with quotes, carriage returns and the three delimiters.
    auto slow = [](std::string_view line, char delimiter) {
        std::vector<std::string_view> fields;
        std::size_t start = 0;
        bool quoted = false;
        for (std::size_t i = 0; i < line.size(); ++i) {
            if (line[i] == '"')
                quoted = !quoted;
            else if (line[i] == delimiter && !quoted) {
                fields.push_back(csv::trim(line.substr(start, i - start)));
                start = i + 1;
            }
        }
        fields.push_back(csv::trim(line.substr(start)));
        return fields;
    };
    std::mt19937 rng(3);
    const std::string alphabet = "0123456789.,;\t \"\r-eE+xyz";
    for (char delimiter : {',', ';', '\t'}) {
        std::string text;
        for (int line = 0; line < 400; ++line) {
            const int length = int(rng() % 41);
            for (int k = 0; k < length; ++k)
                text += alphabet[rng() % alphabet.size()];
            text += '\n';
        }
        text += "1,2;3\t4 \"5"; // no newline at the end
        std::size_t pos = 0, slowPos = 0;
        std::vector<std::string_view> fields;
        std::string_view line;
        while (pos < text.size()) {
            const std::size_t next = csv::splitNextLine(text, pos, delimiter, fields, line);
            const std::size_t end = std::min(text.find('\n', slowPos), text.size());
            const std::string_view expected(text.data() + slowPos, end - slowPos);
            ASSERT_EQ(line, expected);
            ASSERT_EQ(fields, slow(expected, delimiter)) << "line “" << std::string(expected) << "”";
            slowPos = end == text.size() ? end : end + 1;
            ASSERT_EQ(next, slowPos);
            pos = next;
        }
    }
}
