#pragma once

#include <QPointF>
#include <QRectF>
#include <QSizeF>

#include <vector>

namespace waymark {

/// Where a label may go around its marker, in the order a kind of marker prefers them.
enum class LabelSide { NorthEast, SouthEast, NorthWest, SouthWest, East, West, North, South };

/// A label that wants a place on screen (view pixels).
struct LabelRequest {
    QPointF anchor;   ///< the marker's centre
    QSizeF size;      ///< the label's box
    double clearance; ///< how far from the anchor the box keeps (the marker's radius)
    int rank = 0;     ///< lower ranks are placed first
    /// Shown even where no free place is left (the selection, the marker under the cursor); placed before
    /// every other rank.
    bool always = false;
    LabelSide preferred = LabelSide::NorthEast;
    /// The side it had in the last layout, tried next after the preferred one, so that a label that had
    /// to move stays put while the view zooms rather than trying each side in turn.
    int previous = -1;
};

/// The box of a label of `size` on `side` of `anchor`, `clearance` away from it.
QRectF labelBox(QPointF anchor, QSizeF size, double clearance, LabelSide side);

/// Places the labels so that no two boxes intersect: by rank (in the order given within one), each on
/// its preferred side, its previous side or the other sides in turn; the side taken for each request
/// (as an int of LabelSide), or -1 when it is hidden for want of room. A label that is `always` shown
/// and finds no free side goes on its preferred side (and may cover another `always` label). Occupied
/// boxes are kept in a grid of buckets, so a layout costs about a dozen rectangle tests per label.
std::vector<int> placeLabels(const std::vector<LabelRequest>& requests);

} // namespace waymark
