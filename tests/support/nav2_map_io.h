#pragma once

// nav2's map semantics transcribed from nav2_map_server/src/map_io.cpp (loadMapFromFile and
// tryWriteMapToFile), pixel by pixel, as the test oracle: it shares nothing with io/ros_map.cpp. nav2
// reads images through GraphicsMagick built with 16-bit quanta (MaxRGB = 65535): an 8-bit sample v is
// the quantum 257 v, and pixelColor() of a grey pixel has red = green = blue.

#include <cmath>
#include <cstdint>
#include <vector>

namespace waymark::test::nav2 {

enum class Mode { Trinary, Scale, Raw };

struct LoadParameters {
    double occupied_thresh = 0.65;
    double free_thresh = 0.196;
    bool negate = false;
    Mode mode = Mode::Trinary;
};

constexpr double MaxRGB = 65535.0;

/// One 8-bit pixel; `matte` is GraphicsMagick's img.matte(): the image has an alpha channel.
struct Pixel8 {
    int red, green, blue;
    int alpha = 255; ///< 255 opaque
};

/// The cell loadMapFromFile() gives the pixel.
inline int loadCell(const Pixel8& px, bool matte, const LoadParameters& load_parameters) {
    auto quantum = [](int v) { return std::uint16_t(v * 257); };
    std::vector<std::uint16_t> channels = {quantum(px.red), quantum(px.green), quantum(px.blue)};
    if (load_parameters.mode == Mode::Trinary && matte)
        // map_io.cpp pushes MaxRGB - alphaQuantum(), GraphicsMagick's alpha being an opacity (0 opaque):
        // that is the ordinary alpha, opaque = MaxRGB.
        channels.push_back(quantum(px.alpha));
    double sum = 0;
    for (auto c : channels)
        sum += c;
    const double shade = (sum / double(channels.size())) / MaxRGB; // scaleQuantumToDouble
    const double occ = load_parameters.negate ? shade : 1.0 - shade;
    switch (load_parameters.mode) {
    case Mode::Trinary:
        if (load_parameters.occupied_thresh < occ)
            return 100;
        if (occ < load_parameters.free_thresh)
            return 0;
        return -1;
    case Mode::Scale:
        if (matte && px.alpha != 255)
            return -1;
        if (load_parameters.occupied_thresh < occ)
            return 100;
        if (occ < load_parameters.free_thresh)
            return 0;
        return int(std::rint((occ - load_parameters.free_thresh) /
                             (load_parameters.occupied_thresh - load_parameters.free_thresh) * 100.0));
    case Mode::Raw: {
        const double occ_percent = std::round(shade * 255);
        if (0 <= occ_percent && occ_percent <= 100)
            return int(occ_percent);
        return -1;
    }
    }
    return -2;
}

/// A grey pixel of an image without alpha (PGM, grey PNG).
inline int loadGrey(int v, const LoadParameters& p) {
    return loadCell(Pixel8{v, v, v}, false, p);
}

/// The grey tryWriteMapToFile() writes for a cell in trinary mode.
inline int saveTrinaryGrey(int map_cell, double free_thresh, double occupied_thresh) {
    const int free_thresh_int = int(std::rint(free_thresh * 100.0));
    const int occupied_thresh_int = int(std::rint(occupied_thresh * 100.0));
    if (map_cell < 0 || 100 < map_cell)
        return 205;
    if (map_cell <= free_thresh_int)
        return 254;
    if (occupied_thresh_int <= map_cell)
        return 0;
    return 205;
}

} // namespace waymark::test::nav2
