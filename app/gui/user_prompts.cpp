#include "user_prompts.h"

#include <QFileDialog>
#include <QMessageBox>
#include <QPushButton>

namespace waymark {

UserPrompts UserPrompts::interactive() {
    UserPrompts p;
    p.askRecover = [](QWidget* parent, const QString& file, const QDateTime& when) {
        QMessageBox box(
            QMessageBox::Question, QStringLiteral("Recover unsaved changes?"),
            QStringLiteral("Waymark found changes to %1 that were never saved, autosaved at %2 — most likely "
                           "Waymark ended unexpectedly.\n\nRecover them?")
                .arg(file, when.toString(QStringLiteral("yyyy-MM-dd HH:mm"))),
            QMessageBox::NoButton, parent);
        QPushButton* recover = box.addButton(QStringLiteral("Recover"), QMessageBox::AcceptRole);
        QPushButton* discard = box.addButton(QStringLiteral("Discard them"), QMessageBox::DestructiveRole);
        box.addButton(QMessageBox::Cancel);
        box.exec();
        if (box.clickedButton() == recover)
            return Answer::Yes;
        if (box.clickedButton() == discard)
            return Answer::No;
        return Answer::Cancel;
    };
    p.askSave = [](QWidget* parent, const QString& file) {
        const auto button = QMessageBox::warning(
            parent, QStringLiteral("Unsaved changes"),
            QStringLiteral("Save the changes to %1 before closing?").arg(file),
            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
        return button == QMessageBox::Save      ? Answer::Yes
               : button == QMessageBox::Discard ? Answer::No
                                                : Answer::Cancel;
    };
    p.showError = [](QWidget* parent, const QString& title, const QString& text) {
        QMessageBox::critical(parent, title, text);
    };
    p.showWarning = [](QWidget* parent, const QString& title, const QString& text) {
        QMessageBox::warning(parent, title, text);
    };
    p.chooseFile = [](QWidget* parent, const QString& caption, const QString& dir, const QString& filter,
                      bool save) {
        return save ? QFileDialog::getSaveFileName(parent, caption, dir, filter)
                    : QFileDialog::getOpenFileName(parent, caption, dir, filter);
    };
    return p;
}

} // namespace waymark
