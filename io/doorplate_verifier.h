#pragma once

#include "code_reader.h"
#include "doorplate.h"

#include "model/scan_range.h"

#include <QImage>
#include <QRectF>

#include <vector>

namespace waymark {

struct VerifyOptions {
    double dpi = 300.0;                    ///< the resolution the plate is rendered at for decoding
    CodeReader reader = CodeReader::Zxing; ///< zxing-cpp: faster than libdmtx and as reliable (bench/)
    ReferenceCamera camera;                ///< for the reading distances
};

/// The part of a plate the verification renders: the code, its quiet zone and four modules more on each
/// side (text and header included where they reach), as a phone or camera aimed at the code sees it.
QRectF verificationRegion(const Doorplate& plate);

/// Renders the plate's verification region at options.dpi with the renderer that prints it, decodes the
/// code and compares: a Data Matrix or QR must give back the payload byte for byte (and a doorplate's must
/// parse as a vCard naming its POI and the width its code is printed at), an ArUco marker its id and
/// nothing else. Sets plate.verification (status, what was read, decoding time, reading distances).
void verifyPlate(Doorplate& plate, const VerifyOptions& options = {});

/// verifyPlate for each printable plate, on all cores.
void verifyPlates(std::vector<Doorplate>& plates, const VerifyOptions& options = {});

/// "module 0.77 mm; read from 0.13 m to 0.15 m (VGA camera, 60°, ≥ 3 px per module)"
QString describeReadingDistance(const Doorplate& plate, const ReferenceCamera& camera);

} // namespace waymark
