#pragma once

#include "model/camera_model.h"

#include <Eigen/Core>

#include <QByteArray>
#include <QString>

#include <array>
#include <vector>

namespace cv {
class Mat;
}

namespace waymark {

/// The codes a camera frame can show.
enum class CodeSymbology { DataMatrix, Qr, Aruco };
QString toString(CodeSymbology symbology);

/// The four corners of a code in the order top-left, top-right, bottom-right, bottom-left of the
/// symbol as printed (seen from its front), in pixels with pixel centres at whole numbers.
using CodeCorners = std::array<Eigen::Vector2d, 4>;

/// One code found in a frame.
struct DetectedCode {
    CodeSymbology symbology = CodeSymbology::DataMatrix;
    QByteArray text;            ///< the decoded bytes (Data Matrix, QR); empty for a marker
    int markerId = -1;          ///< the ArUco id
    CodeCorners corners;        ///< refined to sub-pixel accuracy on the image's edges
    CodeCorners decoderCorners; ///< as the decoder found them (zxing-cpp's are whole pixels)
    bool refined = false;       ///< false when the edges were too weak to fit (corners = decoder's)
    /// The edge points each side's line was fitted to (image pixels), kept so that the corners can be
    /// fitted again on undistorted points (idealCorners).
    std::array<std::vector<Eigen::Vector2d>, 4> edgePoints;

    /// The printed side length in image pixels (mean of the four sides).
    double sidePixels() const;
};

struct DetectorOptions {
    bool dataMatrix = true;
    bool qr = true;
    QString arucoDictionary = QStringLiteral("4x4_50"); ///< empty: no ceiling markers
    bool refineCorners = true;
    /// Skip the decoders on frames whose cheap texture test finds no region that could hold a code.
    bool prefilter = true;
    /// When nothing decodes, try again region by region (a small code in a large frame), on the image
    /// with its contrast equalised (CLAHE: glare, low contrast, uneven light) and at half size (blur):
    /// for photographs, where time matters less.
    bool retryHarder = false;
};

/// Finds Data Matrix and QR codes (zxing-cpp) and ArUco markers (OpenCV) in greyscale frames and refines
/// their corners on the image: each outer side of the symbol is located by sub-pixel edge search along
/// its normal and a robust line fit (the timing sides of a Data Matrix have edges only at their dark
/// modules; the fit keeps the outermost edges), the corners are the intersections of adjacent sides.
/// Thread-safe: one detector can serve several threads.
class CodeDetector {
public:
    explicit CodeDetector(DetectorOptions options = {});

    std::vector<DetectedCode> detect(const cv::Mat& grey) const;

    /// The regions of a frame whose texture could be a code (what the decoders are run on); empty when
    /// none could: such frames are rejected in well under a millisecond.
    std::vector<std::array<int, 4>> candidateRegions(const cv::Mat& grey) const;

    const DetectorOptions& options() const { return m_options; }

private:
    DetectorOptions m_options;
};

/// Refines a quadrilateral's corners on a greyscale image (the code dark, its surround light). Returns
/// false and leaves `code` unchanged when fewer than two sides give enough edge points.
bool refineCodeCorners(const cv::Mat& grey, DetectedCode& code);

/// The corners in ideal (undistorted) pixels of `camera`: the edge points undistorted and the side
/// lines fitted again (straight lines stay straight only without distortion), or the corners
/// undistorted when there are no edge points.
CodeCorners idealCorners(const DetectedCode& code, const CameraModel& camera);

/// A PNG or JPEG file as 8-bit grey pixels (at most 256 MiB, a regular file); an empty image and the
/// reason in `problem` when it cannot be read.
cv::Mat readGreyImage(const QString& path, QString& problem);

/// Ideal (undistorted) pixels of image pixels.
std::vector<Eigen::Vector2d> undistortPixels(const std::vector<Eigen::Vector2d>& pixels,
                                             const CameraModel& camera);

} // namespace waymark
