#include "map_texture.h"

#include "io/grid_image.h"

#include <vtkPointData.h>
#include <vtkUnsignedCharArray.h>

#include <algorithm>

namespace waymark {

vtkSmartPointer<vtkImageData> occupancyTexture(const OccupancyGrid& grid, const MapTextureOptions& options) {
    const int longest = std::max(grid.width(), grid.height());
    const int block = std::max(1, (longest + options.maxSidePx - 1) / options.maxSidePx);
    const int w = (grid.width() + block - 1) / block;
    const int h = (grid.height() + block - 1) / block;
    const std::array<QRgb, 256> palette = cellPalette(ColorScheme::Map);

    auto image = vtkSmartPointer<vtkImageData>::New();
    image->SetDimensions(w, h, 1);
    auto pixels = vtkSmartPointer<vtkUnsignedCharArray>::New();
    pixels->SetNumberOfComponents(4);
    pixels->SetNumberOfTuples(vtkIdType(w) * h);
    unsigned char* out = pixels->GetPointer(0);
    std::vector<std::int8_t> reduced(std::size_t(w), OccupancyGrid::Unknown);
    for (int by = 0; by < h; ++by) {
        std::fill(reduced.begin(), reduced.end(), OccupancyGrid::Unknown);
        const int rowEnd = std::min(grid.height(), (by + 1) * block);
        for (int row = by * block; row < rowEnd; ++row) {
            const std::int8_t* cells = grid.row(row);
            for (int col = 0; col < grid.width(); ++col) {
                std::int8_t& r = reduced[std::size_t(col / block)];
                r = std::max(r, cells[col]); // -1 < free 0 < partial < occupied 100
            }
        }
        for (int bx = 0; bx < w; ++bx) {
            const std::int8_t v = reduced[std::size_t(bx)];
            const QRgb c = palette[std::uint8_t(v)];
            *out++ = static_cast<unsigned char>(qRed(c));
            *out++ = static_cast<unsigned char>(qGreen(c));
            *out++ = static_cast<unsigned char>(qBlue(c));
            *out++ = options.unknownTransparent && v == OccupancyGrid::Unknown ? 0 : 255;
        }
    }
    pixels->SetName("occupancy");
    image->GetPointData()->SetScalars(pixels);
    return image;
}

} // namespace waymark
