#include "vtk_gl_widget.h"

#include <QVBoxLayout>

namespace waymark {

VtkGlWidget::VtkGlWidget(QWidget* parent)
    : QWidget(parent)
    , m_glWindow(new VtkGlWindow) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    QWidget* container = QWidget::createWindowContainer(m_glWindow, this);
    container->setFocusPolicy(Qt::StrongFocus);
    layout->addWidget(container);
    connect(m_glWindow, &VtkGlWindow::interactingChanged, this, &VtkGlWidget::interactingChanged);
    connect(m_glWindow, &VtkGlWindow::clicked, this, &VtkGlWidget::clicked);
}

} // namespace waymark
