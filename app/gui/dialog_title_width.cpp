#include "dialog_title_width.h"

#include <QApplication>
#include <QDialog>
#include <QEvent>
#include <QFontMetrics>
#include <QGridLayout>
#include <QMessageBox>
#include <QSpacerItem>

namespace waymark {

namespace {

const char* const kWidenedProperty = "waymarkTitleWidth";

void widen(QDialog* dialog) {
    const int needed = widthForTitle(dialog->windowTitle());
    if (dialog->width() >= needed)
        return;
    auto* box = qobject_cast<QMessageBox*>(dialog);
    auto* grid = box ? qobject_cast<QGridLayout*>(box->layout()) : nullptr;
    if (!grid) {
        dialog->setMinimumWidth(needed);
        return;
    }
    // A message box fixes its size to its layout's in its own show event (after this filter) and on
    // every layout change: a row as wide as the title in its layout is what it keeps to.
    if (dialog->property(kWidenedProperty).toInt() >= needed)
        return;
    dialog->setProperty(kWidenedProperty, needed);
    const QMargins m = grid->contentsMargins();
    grid->addItem(new QSpacerItem(needed - m.left() - m.right(), 0, QSizePolicy::Fixed, QSizePolicy::Minimum),
                  grid->rowCount(), 0, 1, grid->columnCount());
}

} // namespace

int widthForTitle(const QString& title) {
    QFont font = QApplication::font("QMdiSubWindowTitleBar");
    font.setBold(true);
    return QFontMetrics(font).horizontalAdvance(title) + DialogTitleWidth::kTitleBarControlsPx;
}

DialogTitleWidth::DialogTitleWidth(QObject* parent)
    : QObject(parent) {}

bool DialogTitleWidth::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::Show)
        if (auto* dialog = qobject_cast<QDialog*>(watched); dialog && dialog->isWindow()) {
            widen(dialog);
        }
    return QObject::eventFilter(watched, event);
}

} // namespace waymark
