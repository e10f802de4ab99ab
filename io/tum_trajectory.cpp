#include "tum_trajectory.h"

#include "bounded_file.h"
#include "text_fields.h"

#include <QSaveFile>

#include <cmath>

namespace waymark {

namespace {

constexpr qint64 kMaxTrajectoryBytes = qint64(512) << 20;

} // namespace

Result<Trajectory> parseTumTrajectory(const QByteArray& text, const QString& path) {
    std::vector<StampedPose> samples;
    int lineNumber = 0;
    int previousLine = 0;
    for (const TextLine& line : splitTextLines(text)) {
        lineNumber = line.number;
        if (line.isBlankOrComment())
            continue;
        double v[8];
        const int n = parseNumbers(line.text, v, 8);
        const QString where = QStringLiteral("line %1").arg(lineNumber);
        if (n != 8)
            return Error{path,
                         where,
                         n < 0 ? QStringLiteral("not a number: expected 'timestamp tx ty tz qx qy qz qw'")
                               : QStringLiteral("expected 8 numbers 'timestamp tx ty tz qx qy qz qw', "
                                                "found %1")
                                     .arg(n),
                         {}};
        for (double d : v)
            if (!std::isfinite(d))
                return Error{path, where, QStringLiteral("a value is not finite"), {}};
        const Eigen::Quaterniond q(v[7], v[4], v[5], v[6]);
        const double norm = q.norm();
        if (std::abs(norm - 1.0) > 0.01)
            return Error{
                path,
                where,
                QStringLiteral("the quaternion (qx qy qz qw) has length %1, not 1").arg(norm, 0, 'g', 4),
                {}};
        if (!samples.empty() && v[0] <= samples.back().t)
            return Error{path,
                         where,
                         QStringLiteral("time %1 s does not come after %2 s (line %3): samples must be in "
                                        "increasing time order")
                             .arg(v[0], 0, 'f', 6)
                             .arg(samples.back().t, 0, 'f', 6)
                             .arg(previousLine),
                         {}};
        samples.push_back(StampedPose{v[0], Eigen::Vector3d(v[1], v[2], v[3]), q.normalized()});
        previousLine = lineNumber;
    }
    if (samples.size() < 2)
        return Error{path,
                     {},
                     QStringLiteral("has %1 pose sample(s); a path needs at least 2").arg(samples.size()),
                     {}};
    return Trajectory(std::move(samples));
}

Result<Trajectory> readTumTrajectory(const QString& path) {
    auto text = readBoundedFile(path, kMaxTrajectoryBytes, QStringLiteral("a TUM trajectory"));
    if (!text)
        return text.error();
    return parseTumTrajectory(text.value(), path);
}

Status writeTumTrajectory(const QString& path, const Trajectory& trajectory, const QString& comment) {
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return Error::io(path, QStringLiteral("cannot write: %1").arg(file.errorString()));
    QByteArray out;
    out += "# timestamp tx ty tz qx qy qz qw";
    if (!comment.isEmpty())
        out += " | " + comment.toUtf8();
    out += '\n';
    for (const StampedPose& s : trajectory.samples()) {
        const Eigen::Quaterniond& q = s.orientation;
        out += QByteArray::number(s.t, 'f', 6) + ' ' + QByteArray::number(s.position.x(), 'f', 6) + ' ' +
               QByteArray::number(s.position.y(), 'f', 6) + ' ' + QByteArray::number(s.position.z(), 'f', 6) +
               ' ' + QByteArray::number(q.x(), 'f', 9) + ' ' + QByteArray::number(q.y(), 'f', 9) + ' ' +
               QByteArray::number(q.z(), 'f', 9) + ' ' + QByteArray::number(q.w(), 'f', 9) + '\n';
    }
    file.write(out);
    if (!file.commit())
        return Error::io(path, QStringLiteral("cannot write: %1").arg(file.errorString()));
    return std::nullopt;
}

} // namespace waymark
