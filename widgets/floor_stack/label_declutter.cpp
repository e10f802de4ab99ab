#include "label_declutter.h"

#include <QRectF>

#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkStdString.h>
#include <vtkTextProperty.h>
#include <vtkTextRenderer.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace waymark {

namespace {

constexpr double kGap = 3.0; ///< pixels kept free between two labels

struct Sized {
    LabelCandidate label;
    double distance = 0;
};

/// The rectangle at the anchor (no offset); empty when the anchor is behind the camera.
QRectF rectAtAnchor(vtkRenderer* renderer, vtkBillboardTextActor3D* actor) {
    double p[3];
    actor->GetPosition(p);
    renderer->SetWorldPoint(p[0], p[1], p[2], 1.0);
    renderer->WorldToDisplay();
    double d[3];
    renderer->GetDisplayPoint(d);
    if (d[2] < 0.0 || d[2] > 1.0 || !actor->GetInput())
        return {};
    int bbox[4] = {0, 0, 0, 0};
    const int dpi = renderer->GetRenderWindow() ? renderer->GetRenderWindow()->GetDPI() : 72;
    vtkTextRenderer* text = vtkTextRenderer::GetInstance();
    if (!text || !text->GetBoundingBox(actor->GetTextProperty(), vtkStdString(actor->GetInput()), bbox, dpi))
        return {};
    const double w = bbox[1] - bbox[0] + 1 + 4, h = bbox[3] - bbox[2] + 1 + 4; // the frame's padding
    const vtkTextProperty* t = actor->GetTextProperty();
    double x = d[0], y = d[1];
    switch (const_cast<vtkTextProperty*>(t)->GetJustification()) {
    case VTK_TEXT_CENTERED:
        x -= w / 2;
        break;
    case VTK_TEXT_RIGHT:
        x -= w;
        break;
    default:
        break;
    }
    switch (const_cast<vtkTextProperty*>(t)->GetVerticalJustification()) {
    case VTK_TEXT_CENTERED:
        y -= h / 2;
        break;
    case VTK_TEXT_TOP:
        y -= h;
        break;
    default:
        break;
    }
    return QRectF(x, y, w, h);
}

} // namespace

void declutterLabels(vtkRenderer* renderer, std::vector<LabelCandidate> labels) {
    vtkCamera* camera = renderer->GetActiveCamera();
    double eye[3];
    camera->GetPosition(eye);
    const int* size = renderer->GetSize();
    const QRectF view(0, 0, size[0], size[1]);
    std::vector<Sized> sized;
    sized.reserve(labels.size());
    for (LabelCandidate& c : labels) {
        double p[3];
        c.actor->GetPosition(p);
        c.anchors.insert(c.anchors.begin(), {p[0], p[1], p[2]});
        sized.push_back({std::move(c), std::hypot(p[0] - eye[0], p[1] - eye[1], p[2] - eye[2])});
    }
    std::stable_sort(sized.begin(), sized.end(), [](const Sized& a, const Sized& b) {
        return a.label.priority != b.label.priority ? a.label.priority < b.label.priority
                                                    : a.distance < b.distance;
    });
    double nearest = std::numeric_limits<double>::infinity(), farthest = 0;
    for (const Sized& s : sized)
        if (s.label.color) {
            nearest = std::min(nearest, s.distance);
            farthest = std::max(farthest, s.distance);
        }
    std::vector<QRectF> placed;
    for (const Sized& s : sized) {
        vtkBillboardTextActor3D* actor = s.label.actor;
        bool shown = false;
        for (const auto& anchor : s.label.anchors) {
            actor->SetPosition(anchor[0], anchor[1], anchor[2]);
            const QRectF at = rectAtAnchor(renderer, actor);
            if (at.isEmpty())
                continue;
            const double w = at.width(), h = at.height();
            // At the anchor, then below it, right of it, left of it, above it, and a line farther.
            for (const QPointF offset : {QPointF(0, 0), QPointF(0, -h - kGap), QPointF(w / 2 + kGap, -h / 2),
                                         QPointF(-w / 2 - kGap, -h / 2), QPointF(0, h + kGap),
                                         QPointF(0, -2 * (h + kGap)), QPointF(0, 2 * (h + kGap))}) {
                const QRectF r = at.translated(offset);
                if (!view.contains(r))
                    continue;
                const QRectF padded = r.adjusted(-kGap, -kGap, kGap, kGap);
                if (std::any_of(placed.begin(), placed.end(),
                                [&](const QRectF& o) { return o.intersects(padded); }))
                    continue;
                placed.push_back(r);
                actor->SetDisplayOffset(int(std::lround(offset.x())), int(std::lround(offset.y())));
                shown = true;
                break;
            }
            if (shown)
                break;
        }
        if (!shown) // back where the scene put it
            actor->SetPosition(s.label.anchors.front()[0], s.label.anchors.front()[1],
                               s.label.anchors.front()[2]);
        actor->SetVisibility(shown);
        if (shown && s.label.color) {
            const double t = farthest > nearest ? 0.55 * (s.distance - nearest) / (farthest - nearest) : 0.0;
            const double* c = s.label.color;
            const auto toWhite = [t](double v) { return v + (1.0 - v) * t; };
            vtkTextProperty* text = actor->GetTextProperty();
            double now[3];
            text->GetColor(now);
            if (std::abs(now[0] - toWhite(c[0] * 0.6)) + std::abs(now[1] - toWhite(c[1] * 0.6)) +
                    std::abs(now[2] - toWhite(c[2] * 0.6)) >
                0.02) {
                text->SetColor(toWhite(c[0] * 0.6), toWhite(c[1] * 0.6), toWhite(c[2] * 0.6));
                text->SetFrameColor(toWhite(c[0]), toWhite(c[1]), toWhite(c[2]));
            }
        }
    }
}

} // namespace waymark
