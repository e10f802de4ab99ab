#pragma once

#include "abstract_tool.h"

#include <QPointF>

namespace waymark {

class PoiItem;

/// Click to place a POI, or press and drag to give it its heading at once. The new POI is named
/// "New POI", "New POI 2", ... and selected, so the Properties dock can name it.
class AddPoiTool : public AbstractTool {
    Q_OBJECT

public:
    explicit AddPoiTool(QObject* parent = nullptr);
    QIcon icon() const override;
    QString statusTip() const override;
    Qt::CursorShape cursor() const override { return Qt::CrossCursor; }

    void deactivate(MapView* view) override;
    void mousePressed(MapView* view, QMouseEvent* event) override;
    void mouseMoved(MapView* view, QMouseEvent* event) override;
    void mouseReleased(MapView* view, QMouseEvent* event) override;

private:
    double sceneHeading(MapView* view, const QPoint& viewPos) const;

    PoiItem* m_preview = nullptr;
    QPoint m_pressView;
    QPointF m_pressScene;
};

} // namespace waymark
