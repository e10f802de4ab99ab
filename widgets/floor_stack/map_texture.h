#pragma once

#include "model/occupancy_grid.h"

#include <vtkImageData.h>
#include <vtkSmartPointer.h>

namespace waymark {

struct MapTextureOptions {
    /// Longest side of the texture, pixels; larger grids are reduced by whole blocks of cells.
    int maxSidePx = 2048;
    bool unknownTransparent = false;
};

/// An occupancy grid as an RGBA texture image (one pixel per cell, or per block of cells for large
/// grids), row 0 at the bottom as VTK and the grid both have it. A reduced block keeps its most
/// occupied cell, so thin walls survive the reduction.
vtkSmartPointer<vtkImageData> occupancyTexture(const OccupancyGrid& grid,
                                               const MapTextureOptions& options = {});

} // namespace waymark
