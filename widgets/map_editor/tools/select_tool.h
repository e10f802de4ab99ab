#pragma once

#include "abstract_tool.h"
#include "drag_operations.h"

class QGraphicsRectItem;

namespace waymark {

/// Click to select, shift-click to add or remove, drag on empty space for a rubber band; drag a
/// selected annotation to move the selection, its heading handle to turn it (shift snaps to 15°);
/// arrow keys nudge by a cell (shift: ten), Escape clears.
class SelectTool : public AbstractTool {
    Q_OBJECT

public:
    explicit SelectTool(QObject* parent = nullptr);

    QIcon icon() const override;
    QString statusTip() const override;

    void deactivate(MapView* view) override;
    void mousePressed(MapView* view, QMouseEvent* event) override;
    void mouseMoved(MapView* view, QMouseEvent* event) override;
    void mouseReleased(MapView* view, QMouseEvent* event) override;
    bool keyPressed(MapView* view, QKeyEvent* event) override;

private:
    void finishRubberBand(MapView* view, bool additive);

    MoveDrag m_move;
    RotateDrag m_rotate;
    QGraphicsRectItem* m_rubberBand = nullptr;
    QPointF m_pressScene;
    bool m_pressed = false;
};

} // namespace waymark
