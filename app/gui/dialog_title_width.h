#pragma once

#include <QObject>

class QString;

namespace waymark {

/// A window manager elides a title wider than its window ("Simula…obots" for "Simulated robots"). The
/// width a window needs for its whole title: the text in the title bar's font (Qt's, as QMessageBox
/// takes it), bold as most window managers draw it, and room for the window menu and its three buttons.
int widthForTitle(const QString& title);

/// Makes every dialog the application shows at least widthForTitle(its title) wide, as it is shown: an
/// event filter on the application, so that dialogs of every library (and Qt's own) are covered.
class DialogTitleWidth : public QObject {
    Q_OBJECT

public:
    static constexpr int kTitleBarControlsPx = 150; ///< window menu icon, three buttons, paddings

    explicit DialogTitleWidth(QObject* parent = nullptr);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
};

} // namespace waymark
