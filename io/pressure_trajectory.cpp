#include "pressure_trajectory.h"

#include "csv_fields.h"

#include <QFile>
#include <QSaveFile>

#include <charconv>
#include <cmath>
#include <string>

namespace waymark {

Result<TimedPath> parsePressureTrajectory(std::string_view text, const QString& path) {
    TimedPath out;
    std::size_t pos = 0;
    int lineNumber = 0;
    std::vector<std::string_view> fields;
    while (pos < text.size()) {
        const std::size_t end = std::min(text.find('\n', pos), text.size());
        std::string_view line = text.substr(pos, end - pos);
        pos = end + 1;
        ++lineNumber;
        line = csv::trim(line);
        if (line.empty() || line.front() == '#')
            continue;
        fields.clear();
        std::size_t start = 0;
        for (std::size_t i = 0; i <= line.size(); ++i)
            if (i == line.size() || line[i] == ' ' || line[i] == '\t' || line[i] == ',') {
                if (i > start)
                    fields.push_back(line.substr(start, i - start));
                start = i + 1;
            }
        const QString where = QStringLiteral("line %1").arg(lineNumber);
        if (fields.size() != 8)
            return Error{
                path,
                where,
                QStringLiteral("expected 8 numbers (timestamp tx ty tz qx qy qz qw), found %1 field(s)")
                    .arg(fields.size()),
                {}};
        double v[8];
        for (std::size_t k = 0; k < 8; ++k)
            if (csv::parseNumber(fields[k], false, v[k]) != csv::NumberParse::Ok)
                return Error{path,
                             where,
                             QStringLiteral("field %1 “%2” is not a number")
                                 .arg(k + 1)
                                 .arg(QString::fromUtf8(fields[k].data(), qsizetype(fields[k].size()))),
                             {}};
        if (!out.points.empty() && v[0] < out.points.back().timeS - 1e-3)
            return Error{path,
                         where,
                         QStringLiteral("time %1 s goes back from %2 s: the poses must be in time order")
                             .arg(v[0], 0, 'f', 3)
                             .arg(out.points.back().timeS, 0, 'f', 3),
                         {}};
        out.points.push_back(
            {std::max(v[0], out.points.empty() ? v[0] : out.points.back().timeS), v[1], v[2]});
    }
    if (out.points.size() < 2)
        return Error{
            path,
            {},
            QStringLiteral("a trajectory needs at least two poses (found %1)").arg(out.points.size()),
            {}};
    out.absoluteTimes = out.points.front().timeS > 1e8; // seconds since 1970, not since the run's start
    return out;
}

Result<TimedPath> readPressureTrajectory(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return Error::io(path, QStringLiteral("cannot open: %1").arg(file.errorString()));
    const QByteArray bytes = file.readAll();
    return parsePressureTrajectory(std::string_view(bytes.constData(), std::size_t(bytes.size())), path);
}

Status writePressureTrajectory(const QString& path, const TimedPath& trajectory) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return Error::io(path, QStringLiteral("cannot write: %1").arg(file.errorString()));
    std::string out = "# timestamp tx ty tz qx qy qz qw\n";
    char buffer[48];
    auto number = [&](double v, int precision) {
        const auto r = std::to_chars(buffer, buffer + sizeof buffer, v, std::chars_format::fixed, precision);
        out.append(buffer, r.ptr);
    };
    for (const PathPoint& p : trajectory.points) {
        number(p.timeS, 6);
        out += ' ';
        number(p.x, 4);
        out += ' ';
        number(p.y, 4);
        out += " 0 0 0 0 1\n";
    }
    if (file.write(out.data(), qint64(out.size())) != qint64(out.size()) || !file.commit())
        return Error::io(path, QStringLiteral("cannot write: %1").arg(file.errorString()));
    return std::nullopt;
}

} // namespace waymark
