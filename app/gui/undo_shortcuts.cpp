#include "undo_shortcuts.h"

#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QKeyEvent>
#include <QLineEdit>
#include <QPlainTextEdit>
#include <QTextEdit>

namespace waymark {

UndoShortcuts::UndoShortcuts(QWidget* window, QAction* undo, QAction* redo, QObject* parent)
    : QObject(parent)
    , m_window(window)
    , m_undo(undo)
    , m_redo(redo) {
    qApp->installEventFilter(this);
}

UndoShortcuts::~UndoShortcuts() {
    qApp->removeEventFilter(this);
}

QAction* UndoShortcuts::actionFor(QObject* watched, QEvent* event) const {
    if (event->type() != QEvent::ShortcutOverride && event->type() != QEvent::KeyPress)
        return nullptr;
    auto* widget = qobject_cast<QWidget*>(watched);
    if (!widget || widget->window() != m_window)
        return nullptr;
    // The editing widgets that keep an undo of their own text (a spin box's is its line edit's).
    if (!qobject_cast<QLineEdit*>(widget) && !qobject_cast<QAbstractSpinBox*>(widget) &&
        !qobject_cast<QTextEdit*>(widget) && !qobject_cast<QPlainTextEdit*>(widget))
        return nullptr;
    auto* key = static_cast<QKeyEvent*>(event);
    if (key->matches(QKeySequence::Undo))
        return m_undo;
    if (key->matches(QKeySequence::Redo) || key->keyCombination() == QKeyCombination(Qt::CTRL, Qt::Key_Y))
        return m_redo;
    return nullptr;
}

bool UndoShortcuts::eventFilter(QObject* watched, QEvent* event) {
    QAction* action = actionFor(watched, event);
    if (!action)
        return false;
    if (event->type() == QEvent::ShortcutOverride) {
        // Taken here so that the field's own undo never sees the key; the press below does the step.
        event->accept();
        return true;
    }
    if (action->isEnabled())
        action->trigger();
    return true;
}

} // namespace waymark
