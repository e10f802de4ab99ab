#pragma once

#include "model/pressure_map.h"

#include <vtkSmartPointer.h>

class vtkActor;
class vtkScalarBarActor;

namespace waymark {

/// A pressure or temperature layer (thesis §4.5) on a map's plane of the floor stack: a plane over the
/// layer's cells in the map's frame (z 0, the stack places it with the map's matrix), textured with the
/// same viridis cells as the map editor's layer, opaque, the map showing where there is no value.
vtkSmartPointer<vtkActor> makeQuantityLayerActor(const QuantityGrid& grid);

/// The colour legend of a layer: the viridis bar from the grid's min to max with its unit as title.
vtkSmartPointer<vtkScalarBarActor> makeQuantityLegend(const QuantityGrid& grid, MapQuantity quantity);

} // namespace waymark
