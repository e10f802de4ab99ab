#include "doorplate_verifier.h"

#include "aruco_marker.h"
#include "doorplate_renderer.h"

#include "model/doorplate_payload.h"

#include <QElapsedTimer>
#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>
#include <cmath>

namespace waymark {

namespace {

QString firstDifference(const QByteArray& got, const QByteArray& want) {
    qsizetype i = 0;
    while (i < got.size() && i < want.size() && got.at(i) == want.at(i))
        ++i;
    return QStringLiteral("read %1 bytes that differ from the %2-byte payload from byte %3 on")
        .arg(got.size())
        .arg(want.size())
        .arg(i);
}

} // namespace

QRectF verificationRegion(const Doorplate& plate) {
    const double extra = 4 * plate.moduleMm();
    return plate.quietZoneMm()
        .adjusted(-extra, -extra, extra, extra)
        .intersected(QRectF(QPointF(0, 0), plate.sizeMm));
}

QString describeReadingDistance(const Doorplate& plate, const ReferenceCamera& camera) {
    const ScanRange r = scanRange(plate.moduleMm(), plate.quietZoneMm().width(), camera);
    return QStringLiteral("module %1 mm; a %2×%3 camera with a %4° field of view reads it from %5 m to %6 m "
                          "(whole code in view; at least %7 px per module)")
        .arg(plate.moduleMm(), 0, 'f', 2)
        .arg(camera.widthPx)
        .arg(camera.heightPx)
        .arg(camera.horizontalFovDeg, 0, 'f', 0)
        .arg(r.nearestM, 0, 'f', 2)
        .arg(r.farthestM, 0, 'f', 2)
        .arg(camera.minPixelsPerModule, 0, 'g', 2);
}

void verifyPlate(Doorplate& plate, const VerifyOptions& options) {
    PlateVerification& v = plate.verification;
    v = PlateVerification{};
    if (!plate.printable()) {
        v.status = PlateVerification::Status::Failed;
        v.message =
            plate.errors.isEmpty() ? QStringLiteral("no code") : plate.errors.join(QStringLiteral("; "));
        return;
    }
    v.range = scanRange(plate.moduleMm(), plate.quietZoneMm().width(), options.camera);
    const QImage image = renderPlateRegion(plate, verificationRegion(plate), options.dpi);
    QElapsedTimer timer;
    timer.start();
    if (plate.symbology == Symbology::Aruco) {
        const std::vector<int> ids = detectArucoMarkers(image, plate.arucoDictionary);
        v.decodeMs = double(timer.nsecsElapsed()) / 1e6;
        const bool ok = ids.size() == 1 && ids.front() == plate.markerId;
        v.status = ok ? PlateVerification::Status::Passed : PlateVerification::Status::Failed;
        QStringList found;
        for (int id : ids)
            found << QString::number(id);
        v.message =
            ok ? QStringLiteral("OpenCV finds marker %1 at %2 dpi").arg(plate.markerId).arg(options.dpi)
            : ids.empty() ? QStringLiteral("OpenCV finds no marker at %1 dpi").arg(options.dpi)
                          : QStringLiteral("OpenCV finds marker(s) %1, expected %2 only")
                                .arg(found.join(QStringLiteral(", ")))
                                .arg(plate.markerId);
        return;
    }
    const auto read = readCode(image, plate.symbology, options.reader);
    v.decodeMs = double(timer.nsecsElapsed()) / 1e6;
    const QString reader = options.reader == CodeReader::Libdmtx && plate.symbology == Symbology::DataMatrix
                               ? QStringLiteral("libdmtx")
                               : QStringLiteral("zxing-cpp");
    if (!read) {
        v.status = PlateVerification::Status::Failed;
        v.message = QStringLiteral("%1 finds no readable code at %2 dpi").arg(reader).arg(options.dpi);
        if (plate.symbol.rows == 144 && reader == QLatin1String("zxing-cpp"))
            v.message +=
                QStringLiteral(": readers disagree on how a 144×144 Data Matrix interleaves its blocks "
                               "(zxing-cpp issue #259), so many phones would not read it either; shorten "
                               "the payload to 1302 bytes (132×132) or use QR");
    } else if (*read != plate.payload) {
        v.status = PlateVerification::Status::Failed;
        v.message = QStringLiteral("%1 %2").arg(reader, firstDifference(*read, plate.payload));
    } else {
        v.status = PlateVerification::Status::Passed;
        v.message = QStringLiteral("%1 reads the %2 payload bytes back at %3 dpi")
                        .arg(reader)
                        .arg(plate.payload.size())
                        .arg(options.dpi);
        if (plate.doorplateCard) {
            // What a robot will take from it: the POI and the width it must assume for the code.
            const auto card = parseDoorplatePayload(QString::fromUtf8(*read));
            if (!card) {
                v.status = PlateVerification::Status::Failed;
                v.message = QStringLiteral("%1, but they are not a doorplate vCard: %2")
                                .arg(v.message, card.error().toString());
            } else if (card.value().poiId != plate.itemId ||
                       std::abs(card.value().widthMm - plate.codeMm.width()) > 0.01) {
                v.status = PlateVerification::Status::Failed;
                v.message =
                    QStringLiteral("%1, but they name POI %2 at %3 mm; the plate is %4, its code %5 mm")
                        .arg(v.message, card.value().poiId, formatWidthMm(card.value().widthMm), plate.itemId,
                             formatWidthMm(plate.codeMm.width()));
            } else {
                v.message += QStringLiteral(" (X-WAYMARK-POI %1, X-WAYMARK-WIDTH-MM %2)")
                                 .arg(card.value().poiId, formatWidthMm(card.value().widthMm));
            }
        }
    }
}

void verifyPlates(std::vector<Doorplate>& plates, const VerifyOptions& options) {
    QtConcurrent::blockingMap(plates, [&](Doorplate& plate) { verifyPlate(plate, options); });
}

} // namespace waymark
