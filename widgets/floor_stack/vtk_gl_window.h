#pragma once

#include <QOpenGLWindow>
#include <QSurfaceFormat>
#include <QTimer>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

namespace waymark {

/// VTK in a Qt 6 QOpenGLWindow (VTK's own QVTKOpenGLNativeWidget is built for Qt 5 on Debian): a
/// vtkGenericOpenGLRenderWindow rendering in this window's context, one renderer, and an interactor fed
/// with the window's mouse and wheel events (trackball camera: left rotates, middle or shift+left pans,
/// right or the wheel zooms). A window rather than a QOpenGLWidget: its frames go straight to the
/// window, without Qt composing a widget texture into the top level — on a software renderer that
/// composition cost as much as the render itself. VtkGlWidget puts it into a widget layout.
///
/// The trap (BUILD-NOTES): when VTK asks for its context, only the context is made current — nothing may
/// rebind framebuffers behind VTK's GL state cache, or the scene renders black. paintGL renders, then
/// blits VTK's framebuffer into the window's.
///
/// Call QSurfaceFormat::setDefaultFormat(VtkGlWindow::defaultFormat()) before creating the QApplication.
class VtkGlWindow : public QOpenGLWindow {
    Q_OBJECT

public:
    VtkGlWindow();
    ~VtkGlWindow() override;

    /// OpenGL 3.2 core, depth and stencil buffers: what VTK's OpenGL2 backend needs.
    static QSurfaceFormat defaultFormat();

    vtkGenericOpenGLRenderWindow* renderWindow() const { return m_window; }
    vtkRenderer* renderer() const { return m_renderer; }
    vtkGenericRenderWindowInteractor* interactor() const { return m_interactor; }

    /// Renders now and waits for the GL to finish, without presenting: for benchmarks.
    void renderNow();
    /// Renders a frame into an image of the window's size (device pixels): tests and screenshots.
    QImage grabFrame();

    /// While the user drags or zooms, frames are rendered at `interactiveScale` of the resolution and
    /// scaled up (software OpenGL under Xvfb is fill-rate bound); the still frame after is full size.
    void setInteracting(bool interacting);
    bool isInteracting() const { return m_interacting; }
    void setInteractiveScale(double scale);

Q_SIGNALS:
    /// A drag or zoom began (true) or ended (false).
    void interactingChanged(bool interacting);
    /// A left click that did not drag, at a position in VTK display coordinates (device pixels, y up).
    void clicked(int x, int y);

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    bool event(QEvent* event) override;

private:
    void onWindowEvent(vtkObject* caller, unsigned long event, void* data);
    /// Renders the scene and blits it into `framebuffer` (of the window's size).
    void renderInto(GLuint framebuffer);
    void setEventPosition(const QPointF& position, Qt::KeyboardModifiers modifiers, bool repeat = false);
    void applyRenderSize();
    double renderScale() const;

    vtkSmartPointer<vtkGenericOpenGLRenderWindow> m_window;
    vtkSmartPointer<vtkRenderer> m_renderer;
    vtkSmartPointer<vtkGenericRenderWindowInteractor> m_interactor;
    bool m_initialized = false;
    QPointF m_pressPosition;
    bool m_dragged = false;
    bool m_interacting = false;
    double m_interactiveScale = 0.5;
    QTimer* m_wheelEnd;
};

} // namespace waymark
