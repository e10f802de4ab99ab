#pragma once

#include <QObject>

class QAction;
class QWidget;

namespace waymark {

/// Makes Ctrl+Z / Ctrl+Shift+Z (and Ctrl+Y) in any text field or spin box of a window mean the window's
/// Undo and Redo — the project's — instead of the field's own undo of its text, which left the project
/// edit in place and recorded a second edit when the field was left. Installed on the application.
class UndoShortcuts : public QObject {
    Q_OBJECT

public:
    UndoShortcuts(QWidget* window, QAction* undo, QAction* redo, QObject* parent = nullptr);
    ~UndoShortcuts() override;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    QAction* actionFor(QObject* watched, QEvent* event) const;

    QWidget* m_window;
    QAction* m_undo;
    QAction* m_redo;
};

} // namespace waymark
