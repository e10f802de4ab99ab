#pragma once

#include <QOpenGLWidget>
#include <QSurfaceFormat>
#include <QTimer>

#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>

namespace waymark {

/// VTK hosted in a Qt 6 QOpenGLWidget (VTK's own QVTKOpenGLNativeWidget is built for Qt 5 on Debian).
/// The widget owns a vtkGenericOpenGLRenderWindow that renders into Qt's context, one renderer, and an
/// interactor fed with the widget's mouse and wheel events (trackball camera: left rotates, middle or
/// shift+left pans, right or the wheel zooms).
///
/// The trap (BUILD-NOTES): when VTK asks for its context, it is made current on the context's own
/// surface — QOpenGLWidget::makeCurrent() would rebind Qt's framebuffer behind VTK's GL state cache and
/// the scene would render black. paintGL renders, then blits VTK's framebuffer into Qt's and sets alpha
/// to 1 so grabs are opaque.
///
/// Call QSurfaceFormat::setDefaultFormat(VtkGlWidget::defaultFormat()) before creating the QApplication.
class VtkGlWidget : public QOpenGLWidget {
    Q_OBJECT

public:
    explicit VtkGlWidget(QWidget* parent = nullptr);
    ~VtkGlWidget() override;

    /// OpenGL 3.2 core, depth and stencil buffers: what VTK's OpenGL2 backend needs.
    static QSurfaceFormat defaultFormat();

    vtkGenericOpenGLRenderWindow* renderWindow() const { return m_window; }
    vtkRenderer* renderer() const { return m_renderer; }
    vtkGenericRenderWindowInteractor* interactor() const { return m_interactor; }

    /// Renders now (in this widget's context) and waits for the GL to finish: for benchmarks.
    void renderNow();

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
    void enterEvent(QEnterEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    void onWindowEvent(vtkObject* caller, unsigned long event, void* data);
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
