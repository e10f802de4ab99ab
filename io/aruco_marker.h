#pragma once

#include "code_symbol.h"

#include "model/result.h"

#include <QImage>
#include <QString>

#include <vector>

namespace waymark {

/// The ArUco marker `id` of an OpenCV predefined dictionary ("4x4_50", see arucoDictionaries()), as a
/// module matrix including its one-module black border. Fails when the dictionary is unknown or has no
/// marker with this id.
Result<SymbolMatrix> encodeArucoMarker(const QString& dictionary, int id);

/// The ids of the markers of `dictionary` OpenCV's detector finds in a greyscale image.
std::vector<int> detectArucoMarkers(const QImage& image, const QString& dictionary);

} // namespace waymark
