#pragma once

#include "floor_stack_scene.h"

#include "model/project.h"
#include "model/result.h"

#include <QImage>
#include <QSize>

namespace waymark {

struct StackImageOptions {
    QSize size{1600, 1000};
    CameraPreset camera = CameraPreset::Isometric;
    FloorStackOptions scene;
    std::vector<StackRouteLeg> route;
    bool caption = true; ///< project name, camera and exaggeration in a corner
};

/// True when an X server answers at $DISPLAY (VTK renders through GLX; with none it aborts).
bool xDisplayAvailable();

/// Renders the floor stack of a project offscreen with VTK (the picture `waymark render-stack` writes).
/// Needs an X display (Debian's VTK renders through GLX only): fails with a clear error without one.
Result<QImage> renderFloorStackImage(const Project& project, const StackImageOptions& options = {});

} // namespace waymark
