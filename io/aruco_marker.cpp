#include "aruco_marker.h"

#include <opencv2/aruco.hpp>
#include <opencv2/core.hpp>

namespace waymark {

namespace {

cv::Ptr<cv::aruco::Dictionary> dictionaryFor(const ArucoDictionaryInfo& info) {
    // arucoDictionaries() lists the dictionaries in the order of PREDEFINED_DICTIONARY_NAME.
    const auto& all = arucoDictionaries();
    return cv::aruco::getPredefinedDictionary(int(&info - all.data()));
}

} // namespace

Result<SymbolMatrix> encodeArucoMarker(const QString& dictionary, int id) {
    const ArucoDictionaryInfo* info = findArucoDictionary(dictionary);
    if (!info)
        return Error{{}, {}, QStringLiteral("unknown ArUco dictionary “%1”").arg(dictionary), {}};
    if (id < 0 || id >= info->markers)
        return Error{
            {},
            {},
            QStringLiteral("tag id %1 is not in the ArUco dictionary %2 (ids 0 to %3); choose a larger "
                           "dictionary")
                .arg(id)
                .arg(QLatin1String(info->name))
                .arg(info->markers - 1),
            {}};
    const int side = info->bits + 2;
    cv::Mat image;
    dictionaryFor(*info)->drawMarker(id, side, image, 1); // one pixel per module
    SymbolMatrix m;
    m.rows = m.cols = side;
    m.modules.resize(std::size_t(side) * std::size_t(side));
    for (int r = 0; r < side; ++r)
        for (int c = 0; c < side; ++c)
            m.modules[std::size_t(r) * std::size_t(side) + c] = image.at<std::uint8_t>(r, c) < 128 ? 1 : 0;
    m.description = QStringLiteral("ArUco %1 #%2").arg(QLatin1String(info->name)).arg(id);
    return m;
}

std::vector<int> detectArucoMarkers(const QImage& image, const QString& dictionary) {
    const ArucoDictionaryInfo* info = findArucoDictionary(dictionary);
    if (!info || image.isNull())
        return {};
    const QImage grey = image.convertToFormat(QImage::Format_Grayscale8);
    const cv::Mat view(grey.height(), grey.width(), CV_8UC1, const_cast<uchar*>(grey.constBits()),
                       std::size_t(grey.bytesPerLine()));
    std::vector<std::vector<cv::Point2f>> corners;
    std::vector<int> ids;
    cv::aruco::detectMarkers(view, dictionaryFor(*info), corners, ids);
    return ids;
}

std::vector<ArucoSighting> findArucoMarkers(const cv::Mat& grey, const QString& dictionary) {
    const ArucoDictionaryInfo* info = findArucoDictionary(dictionary);
    if (!info || grey.empty())
        return {};
    static const cv::Ptr<cv::aruco::DetectorParameters> parameters = [] {
        auto p = cv::aruco::DetectorParameters::create();
        p->cornerRefinementMethod = cv::aruco::CORNER_REFINE_NONE; // refined by the caller
        return p;
    }();
    std::vector<std::vector<cv::Point2f>> corners;
    std::vector<int> ids;
    cv::aruco::detectMarkers(grey, dictionaryFor(*info), corners, ids, parameters);
    std::vector<ArucoSighting> found;
    for (std::size_t i = 0; i < ids.size(); ++i) {
        ArucoSighting s;
        s.id = ids[i];
        for (int k = 0; k < 4; ++k)
            s.corners[std::size_t(k)] = {corners[i][std::size_t(k)].x, corners[i][std::size_t(k)].y};
        found.push_back(s);
    }
    return found;
}

} // namespace waymark
