#pragma once

#include <QList>
#include <QObject>

class QAction;
class QActionGroup;

namespace waymark {

class AbstractTool;
class MapView;

/// Owns the editing tools, hands out a checkable action per tool for menus and toolbars, and knows which
/// one is active.
class ToolManager : public QObject {
    Q_OBJECT

public:
    explicit ToolManager(QObject* parent = nullptr);

    /// Select, Move, Rotate, Add POI, Add switching node, Delete; Select is active.
    void addStandardTools();
    void addTool(AbstractTool* tool);
    void setView(MapView* view);

    AbstractTool* activeTool() const { return m_active; }
    void setActiveTool(AbstractTool* tool);
    const QList<QAction*>& actions() const { return m_actions; }
    const QList<AbstractTool*>& tools() const { return m_tools; }
    template <class T> T* tool() const {
        for (AbstractTool* t : m_tools)
            if (auto* typed = qobject_cast<T*>(t))
                return typed;
        return nullptr;
    }

Q_SIGNALS:
    void activeToolChanged(waymark::AbstractTool* tool);
    void statusMessage(const QString& message);

private:
    QList<AbstractTool*> m_tools;
    QList<QAction*> m_actions;
    QActionGroup* m_group;
    AbstractTool* m_active = nullptr;
    MapView* m_view = nullptr;
};

} // namespace waymark
