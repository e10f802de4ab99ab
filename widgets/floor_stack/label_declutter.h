#pragma once

#include <array>
#include <vector>

class vtkBillboardTextActor3D;
class vtkRenderer;

namespace waymark {

/// A text label of the floor stack that wants to be shown, and how much it matters.
struct LabelCandidate {
    vtkBillboardTextActor3D* actor = nullptr;
    int priority = 0; ///< 0 first: floors, then the selection and robots, POIs, tags, maps
    const double* color =
        nullptr; ///< fades towards white with distance (text 0.6 × it, frame it); null: never
    /// Other places the label may go, world coordinates, tried in turn after its own position (a
    /// floor's name at any corner of its frame that is in view).
    std::vector<std::array<double, 3>> anchors{};
};

/// Places the labels for the renderer's camera so that none covers another: by priority, the nearer
/// first within one; each at its anchor or, if that is taken, just below, right or left of it (then at
/// its other anchors); hidden when there is no room (or it is behind the camera or off the view). Labels
/// with a colour fade towards white with distance (full colour nearest, 55 % of the way farthest) —
/// colours, not opacity: VTK does not draw the text of a translucent billboard. Labels not passed are
/// left alone.
void declutterLabels(vtkRenderer* renderer, std::vector<LabelCandidate> labels);

} // namespace waymark
