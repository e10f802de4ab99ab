#include "tool_manager.h"

#include "add_poi_tool.h"
#include "add_switching_node_tool.h"
#include "delete_tool.h"
#include "move_rotate_tools.h"
#include "select_tool.h"

#include "../map_view.h"

#include <QAction>
#include <QActionGroup>

namespace waymark {

ToolManager::ToolManager(QObject* parent)
    : QObject(parent)
    , m_group(new QActionGroup(this)) {
    m_group->setExclusive(true);
}

void ToolManager::addStandardTools() {
    addTool(new SelectTool(this));
    addTool(new MoveTool(this));
    addTool(new RotateTool(this));
    addTool(new AddPoiTool(this));
    addTool(new AddSwitchingNodeTool(this));
    addTool(new DeleteTool(this));
    setActiveTool(m_tools.first());
}

void ToolManager::addTool(AbstractTool* tool) {
    tool->setParent(this);
    auto* action = new QAction(tool->icon(), tool->name(), this);
    action->setCheckable(true);
    action->setShortcut(tool->shortcut());
    action->setStatusTip(tool->statusTip());
    action->setToolTip(QStringLiteral("%1 (%2)").arg(tool->name(), tool->shortcut().toString()));
    m_group->addAction(action);
    connect(action, &QAction::triggered, this, [this, tool] { setActiveTool(tool); });
    connect(tool, &AbstractTool::statusMessage, this, &ToolManager::statusMessage);
    m_tools << tool;
    m_actions << action;
}

void ToolManager::setView(MapView* view) {
    if (m_active && m_view)
        m_active->deactivate(m_view);
    m_view = view;
    if (m_active && m_view)
        m_active->activate(m_view);
}

void ToolManager::setActiveTool(AbstractTool* tool) {
    if (tool == m_active)
        return;
    if (m_active && m_view)
        m_active->deactivate(m_view);
    m_active = tool;
    const int index = int(m_tools.indexOf(tool));
    if (index >= 0)
        m_actions[index]->setChecked(true);
    if (m_active && m_view)
        m_active->activate(m_view);
    if (m_active)
        Q_EMIT statusMessage(m_active->statusTip());
    Q_EMIT activeToolChanged(tool);
}

} // namespace waymark
