#pragma once

#include <QDateTime>
#include <QString>

#include <functional>

class QWidget;

namespace waymark {

/// The questions and messages the main window puts to the user, replaceable so that tests can answer
/// them without a modal loop. The defaults use QMessageBox.
struct UserPrompts {
    enum class Answer { Yes, No, Cancel };

    /// "Recover the unsaved changes from <time>?" Yes recovers, No discards the autosave, Cancel opens
    /// nothing.
    std::function<Answer(QWidget*, const QString& file, const QDateTime& when)> askRecover;
    /// "Save the changes to <file>?" Yes saves, No discards, Cancel keeps the window open.
    std::function<Answer(QWidget*, const QString& file)> askSave;
    std::function<void(QWidget*, const QString& title, const QString& text)> showError;
    std::function<void(QWidget*, const QString& title, const QString& text)> showWarning;
    /// A file to open or save; empty when cancelled.
    std::function<QString(QWidget*, const QString& caption, const QString& dir, const QString& filter,
                          bool save)>
        chooseFile;

    static UserPrompts interactive();
};

} // namespace waymark
