#pragma once

#include "vtk_gl_window.h"

#include <QWidget>

namespace waymark {

/// The VTK view as a widget: a VtkGlWindow in a window container, with its API passed through.
class VtkGlWidget : public QWidget {
    Q_OBJECT

public:
    explicit VtkGlWidget(QWidget* parent = nullptr);

    /// OpenGL 3.2 core, depth and stencil buffers: what VTK's OpenGL2 backend needs.
    static QSurfaceFormat defaultFormat() { return VtkGlWindow::defaultFormat(); }

    VtkGlWindow* glWindow() const { return m_glWindow; }
    vtkGenericOpenGLRenderWindow* renderWindow() const { return m_glWindow->renderWindow(); }
    vtkRenderer* renderer() const { return m_glWindow->renderer(); }
    vtkGenericRenderWindowInteractor* interactor() const { return m_glWindow->interactor(); }

    /// Asks for a new frame (the scene changed).
    void requestRender() { m_glWindow->update(); }
    void renderNow() { m_glWindow->renderNow(); }
    /// The current frame as an image (device pixels): what QWidget::grab cannot see of a native window.
    QImage grabFrame() { return m_glWindow->grabFrame(); }

    void setInteracting(bool interacting) { m_glWindow->setInteracting(interacting); }
    bool isInteracting() const { return m_glWindow->isInteracting(); }
    void setInteractiveScale(double scale) { m_glWindow->setInteractiveScale(scale); }

Q_SIGNALS:
    void interactingChanged(bool interacting);
    void clicked(int x, int y);

private:
    VtkGlWindow* m_glWindow; ///< owned by its container
};

} // namespace waymark
