#pragma once

#include "abstract_tool.h"
#include "drag_operations.h"

namespace waymark {

/// Drag any annotation (and, if it is selected, the rest of the selection with it); arrow keys nudge the
/// selection by a cell (shift: ten).
class MoveTool : public AbstractTool {
    Q_OBJECT

public:
    explicit MoveTool(QObject* parent = nullptr);
    QIcon icon() const override;
    QString statusTip() const override;
    Qt::CursorShape cursor() const override { return Qt::SizeAllCursor; }

    void deactivate(MapView* view) override;
    void mousePressed(MapView* view, QMouseEvent* event) override;
    void mouseMoved(MapView* view, QMouseEvent* event) override;
    void mouseReleased(MapView* view, QMouseEvent* event) override;
    bool keyPressed(MapView* view, QKeyEvent* event) override;

private:
    MoveDrag m_drag;
};

/// Press on an annotation and drag: its heading follows the cursor; shift snaps to 15°.
class RotateTool : public AbstractTool {
    Q_OBJECT

public:
    explicit RotateTool(QObject* parent = nullptr);
    QIcon icon() const override;
    QString statusTip() const override;
    Qt::CursorShape cursor() const override { return Qt::CrossCursor; }

    void deactivate(MapView* view) override;
    void mousePressed(MapView* view, QMouseEvent* event) override;
    void mouseMoved(MapView* view, QMouseEvent* event) override;
    void mouseReleased(MapView* view, QMouseEvent* event) override;

private:
    RotateDrag m_drag;
};

} // namespace waymark
