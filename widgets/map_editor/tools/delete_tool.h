#pragma once

#include "abstract_tool.h"

namespace waymark {

/// Click an annotation to delete it: a POI goes; a switching node loses its placement on this map (and
/// goes when that was its last).
class DeleteTool : public AbstractTool {
    Q_OBJECT

public:
    explicit DeleteTool(QObject* parent = nullptr);
    QIcon icon() const override;
    QString statusTip() const override;
    Qt::CursorShape cursor() const override { return Qt::PointingHandCursor; }

    void mouseReleased(MapView* view, QMouseEvent* event) override;
};

} // namespace waymark
