#pragma once

#include "abstract_tool.h"

#include "model/project.h"

#include <functional>
#include <optional>

namespace waymark {

/// Which tag a new placement uses: an existing switching node (placed on other maps already) or a new
/// tag id.
struct TagChoice {
    QString existingNodeId; ///< empty for a new switching node
    int newTagId = 0;
};

/// Asks the user for the tag of a placement on `mapId`; nullopt when cancelled.
using TagChooser =
    std::function<std::optional<TagChoice>(QWidget* parent, const Project& project, const QString& mapId)>;

/// Click to place a switching node. The tag comes from a dialog that proposes the next free id and
/// lists the tags already placed on other maps (and where) — placing one of those links the maps.
class AddSwitchingNodeTool : public AbstractTool {
    Q_OBJECT

public:
    explicit AddSwitchingNodeTool(QObject* parent = nullptr);
    QIcon icon() const override;
    QString statusTip() const override;
    Qt::CursorShape cursor() const override { return Qt::CrossCursor; }

    /// Replaces the dialog (tests use this to answer without a modal loop).
    void setTagChooser(TagChooser chooser) { m_chooser = std::move(chooser); }

    void mouseReleased(MapView* view, QMouseEvent* event) override;

private:
    TagChooser m_chooser;
};

} // namespace waymark
