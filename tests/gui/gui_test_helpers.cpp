#include "gui_test_helpers.h"

#include "support/test_files.h"

#include "widgets/map_editor/map_scene.h"
#include "widgets/map_editor/map_view.h"

#include <QDir>
#include <QDirIterator>
#include <QFile>
#include <QTest>

#include <gtest/gtest.h>

namespace waymark::test {

DemoCopy::DemoCopy() {
    const QString source = sourcePath(QStringLiteral("resources/demo"));
    for (QDirIterator it(source, QDir::Files, QDirIterator::Subdirectories); it.hasNext();) {
        const QString file = it.next();
        const QString target = m_dir.filePath(QDir(source).relativeFilePath(file));
        QDir().mkpath(QFileInfo(target).absolutePath());
        QFile::copy(file, target);
    }
}

UserPrompts RecordedPrompts::prompts() {
    UserPrompts p;
    p.askRecover = [this](QWidget*, const QString&, const QDateTime&) {
        ++recoverQuestions;
        return recover;
    };
    p.askSave = [this](QWidget*, const QString&) {
        ++saveQuestions;
        return save;
    };
    p.showError = [this](QWidget*, const QString&, const QString& text) { errors << text; };
    p.showWarning = [this](QWidget*, const QString&, const QString& text) { warnings << text; };
    p.chooseFile = [this](QWidget*, const QString&, const QString&, const QString&, bool) {
        return chosenFile;
    };
    return p;
}

std::unique_ptr<MainWindow> makeWindow(RecordedPrompts& prompts) {
    auto window = std::make_unique<MainWindow>();
    window->setPrompts(prompts.prompts());
    window->resize(1400, 900);
    window->show();
    window->activateWindow();
    EXPECT_TRUE(QTest::qWaitForWindowExposed(window.get()));
    return window;
}

QPoint viewPointOf(MainWindow& window, const Point2D& p) {
    return window.mapView()->mapFromScene(window.mapScene()->toScene(p));
}

} // namespace waymark::test
