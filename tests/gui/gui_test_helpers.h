#pragma once

#include "app/gui/main_window.h"

#include <QTemporaryDir>

#include <memory>

namespace waymark::test {

/// A copy of the demo hospital in a temporary folder, so tests may save over it.
class DemoCopy {
public:
    DemoCopy();
    QString projectPath() const { return m_dir.filePath(QStringLiteral("bispebjerg.waymark")); }
    QString dir() const { return m_dir.path(); }

private:
    QTemporaryDir m_dir;
};

/// Prompts that answer as told and record what was shown.
struct RecordedPrompts {
    UserPrompts::Answer recover = UserPrompts::Answer::Yes;
    UserPrompts::Answer save = UserPrompts::Answer::No;
    QString chosenFile;
    QStringList errors;
    QStringList warnings;
    int saveQuestions = 0;
    int recoverQuestions = 0;

    UserPrompts prompts();
};

/// A shown main window with prompts that never block.
std::unique_ptr<MainWindow> makeWindow(RecordedPrompts& prompts);

/// The viewport position of a map-frame point in the window's map view.
QPoint viewPointOf(MainWindow& window, const Point2D& p);

} // namespace waymark::test
