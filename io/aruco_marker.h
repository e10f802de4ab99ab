#pragma once

#include "code_symbol.h"

#include "model/result.h"

#include <QImage>
#include <QString>

#include <array>
#include <vector>

namespace cv {
class Mat;
}

namespace waymark {

/// The ArUco marker `id` of an OpenCV predefined dictionary ("4x4_50", see arucoDictionaries()), as a
/// module matrix including its one-module black border. Fails when the dictionary is unknown or has no
/// marker with this id.
Result<SymbolMatrix> encodeArucoMarker(const QString& dictionary, int id);

/// The ids of the markers of `dictionary` OpenCV's detector finds in a greyscale image.
std::vector<int> detectArucoMarkers(const QImage& image, const QString& dictionary);

/// A marker OpenCV's detector found: its id and its outer corners (top-left, top-right, bottom-right,
/// bottom-left of the marker as printed), in the pixels of the image searched.
struct ArucoSighting {
    int id = -1;
    std::array<std::array<float, 2>, 4> corners{};
};

/// The markers of `dictionary` in an 8-bit greyscale image (OpenCV's detector, its corners unrefined).
std::vector<ArucoSighting> findArucoMarkers(const cv::Mat& grey, const QString& dictionary);

} // namespace waymark
