#include "segmentation_matrix.h"

#include <algorithm>
#include <cmath>

namespace waymark::sim {

QString toString(Transport transport) {
    return transport == Transport::Stairs ? QStringLiteral("stairs") : QStringLiteral("elevator");
}

bool MatrixCell::passed(double boundaryToleranceS) const {
    return error.isEmpty() && floorsFound == floorsTrue && visitsRight && maxBoundaryErrorS >= 0 &&
           maxBoundaryErrorS <= std::max(boundaryToleranceS, 0.1 * longestRideS) &&
           maxPressureErrorHpa >= 0 && maxPressureErrorHpa < 0.05;
}

MatrixCell evaluateCell(MatrixCell cell, const SegmentationParameters& parameters) {
    PressureSimOptions o = phoneOptions(cell.seed);
    o.rateHz = cell.rateHz;
    o.transport = cell.transport;
    o.driftHpaPerDay = cell.driftHpaPerDay;
    o.logTemperature = false;
    const Building building = evenBuilding(6, 0.3);
    const SimulatedRun run = simulateClimb(building, cell.stayS * 0.8, cell.stayS * 1.2, o);
    cell.samples = run.log.size();
    cell.floorsTrue = int(building.floors.size());
    for (const auto& [start, end] : run.rides)
        cell.longestRideS = std::max(cell.longestRideS, end - start);
    auto segmented = segmentPressure(run.log, parameters);
    if (!segmented) {
        cell.error = segmented.error().message;
        return cell;
    }
    const Segmentation& s = segmented.value();
    cell.floorsFound = int(s.floors.size());
    // Visits climb, so visit i is the floor of rank i (0 = highest pressure).
    cell.visitsRight = true;
    for (std::size_t v = 0; v < run.stays.size(); ++v) {
        const double mid = (run.stays[v].first + run.stays[v].second) / 2;
        int found = -1;
        for (const DetectedFloor& f : s.floors)
            for (const auto& [a, b] : f.spans)
                if (mid >= a && mid <= b)
                    found = f.order;
        cell.visitsRight = cell.visitsRight && found == int(v);
        if (found >= 0) {
            const double e = std::abs(s.floors[std::size_t(found)].meanHpa - run.stayPressureHpa[v]);
            cell.maxPressureErrorHpa = std::max(cell.maxPressureErrorHpa, e);
        }
    }
    if (s.transitions.size() == run.rides.size()) {
        cell.maxBoundaryErrorS = 0;
        for (std::size_t i = 0; i < run.rides.size(); ++i)
            cell.maxBoundaryErrorS =
                std::max({cell.maxBoundaryErrorS, std::abs(s.transitions[i].startS - run.rides[i].first),
                          std::abs(s.transitions[i].endS - run.rides[i].second)});
    }
    return cell;
}

std::vector<MatrixCell> evaluateMatrix(const MatrixSpec& spec, const SegmentationParameters& parameters) {
    std::vector<MatrixCell> cells;
    for (double rate : spec.ratesHz)
        for (double stay : spec.staysS)
            for (Transport transport : spec.transports)
                for (double drift : spec.driftsHpaPerDay) {
                    MatrixCell c;
                    c.rateHz = rate;
                    c.stayS = stay;
                    c.transport = transport;
                    c.driftHpaPerDay = drift;
                    c.seed = spec.seed;
                    cells.push_back(evaluateCell(c, parameters));
                }
    return cells;
}

QString matrixTable(const std::vector<MatrixCell>& cells, double boundaryToleranceS) {
    QString out = QStringLiteral("rate Hz    stay s  transport  drift hPa/d    samples  floors  visits  "
                                 "boundary err s  pressure err hPa  result\n");
    int passed = 0;
    for (const MatrixCell& c : cells) {
        const bool ok = c.passed(boundaryToleranceS);
        passed += ok;
        out += QStringLiteral("%1%2  %3%4%5%6  %7%8%9  %10\n")
                   .arg(c.rateHz, 7, 'f', 0)
                   .arg(c.stayS, 10, 'f', 0)
                   .arg(toString(c.transport), -9)
                   .arg(c.driftHpaPerDay, 12, 'f', 1)
                   .arg(qulonglong(c.samples), 11)
                   .arg(QStringLiteral("%1/%2").arg(c.floorsFound).arg(c.floorsTrue), 8)
                   .arg(c.visitsRight ? QStringLiteral("right") : QStringLiteral("wrong"), 8)
                   .arg(c.maxBoundaryErrorS < 0 ? QStringLiteral("–")
                                                : QString::number(c.maxBoundaryErrorS, 'f', 2),
                        16)
                   .arg(c.maxPressureErrorHpa < 0 ? QStringLiteral("–")
                                                  : QString::number(c.maxPressureErrorHpa, 'f', 3),
                        18)
                   .arg(ok ? QStringLiteral("pass") : QStringLiteral("FAIL ") + c.error);
    }
    out += QStringLiteral("%1 of %2 cells pass (6 floors, every stay on its floor, floor means within "
                          "0.05 hPa of the truth, transition ends within %3 s or 10 % of the longest "
                          "transition)\n")
               .arg(passed)
               .arg(cells.size())
               .arg(boundaryToleranceS);
    return out;
}

} // namespace waymark::sim
