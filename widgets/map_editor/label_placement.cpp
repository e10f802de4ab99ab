#include "label_placement.h"

#include <QHash>
#include <QVarLengthArray>

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>

namespace waymark {

namespace {

constexpr double kGap = 2.0;       ///< pixels kept free between two labels
constexpr double kBucketPx = 96.0; ///< a label is rarely wider, so it falls in few buckets
constexpr int kSides = 8;

/// The boxes placed so far, bucketed by the grid cells they touch.
class OccupiedBoxes {
public:
    bool isFree(const QRectF& box) const {
        bool free = true;
        forEachBucket(box, [&](qint64 key) {
            const auto it = m_buckets.constFind(key);
            if (it != m_buckets.cend())
                for (int i : *it)
                    if (m_boxes[std::size_t(i)].intersects(box)) {
                        free = false;
                        return false;
                    }
            return true;
        });
        return free;
    }

    void add(const QRectF& box) {
        const int index = int(m_boxes.size());
        m_boxes.push_back(box);
        forEachBucket(box, [&](qint64 key) {
            m_buckets[key].push_back(index);
            return true;
        });
    }

private:
    /// Calls `f(key)` for each bucket `box` touches until it returns false.
    template <class F> static void forEachBucket(const QRectF& box, F f) {
        const qint64 x0 = qint64(std::floor(box.left() / kBucketPx)),
                     x1 = qint64(std::floor(box.right() / kBucketPx));
        const qint64 y0 = qint64(std::floor(box.top() / kBucketPx)),
                     y1 = qint64(std::floor(box.bottom() / kBucketPx));
        for (qint64 y = y0; y <= y1; ++y)
            for (qint64 x = x0; x <= x1; ++x)
                if (!f((y << 32) ^ (x & 0xffffffff)))
                    return;
    }

    std::vector<QRectF> m_boxes;
    QHash<qint64, QVarLengthArray<int, 4>> m_buckets;
};

} // namespace

QRectF labelBox(QPointF anchor, QSizeF size, double clearance, LabelSide side) {
    const double w = size.width(), h = size.height(), c = clearance;
    QPointF topLeft;
    switch (side) {
    case LabelSide::NorthEast:
        topLeft = {c, -c - h};
        break;
    case LabelSide::SouthEast:
        topLeft = {c, c};
        break;
    case LabelSide::NorthWest:
        topLeft = {-c - w, -c - h};
        break;
    case LabelSide::SouthWest:
        topLeft = {-c - w, c};
        break;
    case LabelSide::East:
        topLeft = {c + 3, -h / 2};
        break;
    case LabelSide::West:
        topLeft = {-c - 3 - w, -h / 2};
        break;
    case LabelSide::North:
        topLeft = {-w / 2, -c - 3 - h};
        break;
    case LabelSide::South:
        topLeft = {-w / 2, c + 3};
        break;
    }
    return QRectF(anchor + topLeft, size);
}

std::vector<int> placeLabels(const std::vector<LabelRequest>& requests) {
    std::vector<std::size_t> order(requests.size());
    std::iota(order.begin(), order.end(), std::size_t(0));
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
        const LabelRequest &x = requests[a], &y = requests[b];
        return x.always != y.always ? x.always : x.rank < y.rank;
    });
    std::vector<int> sides(requests.size(), -1);
    OccupiedBoxes occupied;
    for (std::size_t i : order) {
        const LabelRequest& r = requests[i];
        std::array<int, kSides + 2> tried{};
        int count = 0;
        tried[std::size_t(count++)] = int(r.preferred);
        if (r.previous >= 0 && r.previous < kSides)
            tried[std::size_t(count++)] = r.previous;
        for (int side = 0; side < kSides; ++side)
            tried[std::size_t(count++)] = side;
        for (int k = 0; k < count && sides[i] < 0; ++k) {
            const QRectF box = labelBox(r.anchor, r.size, r.clearance, LabelSide(tried[std::size_t(k)]));
            if (occupied.isFree(box.adjusted(-kGap, -kGap, kGap, kGap))) {
                occupied.add(box);
                sides[i] = tried[std::size_t(k)];
            }
        }
        if (sides[i] < 0 && r.always) {
            occupied.add(labelBox(r.anchor, r.size, r.clearance, r.preferred));
            sides[i] = int(r.preferred);
        }
    }
    return sides;
}

} // namespace waymark
