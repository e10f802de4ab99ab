#include "vtk_gl_window.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
#include <QOpenGLFramebufferObject>
#include <QWheelEvent>

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkOpenGLFramebufferObject.h>
#include <vtkOpenGLState.h>
#include <vtkRenderer.h>

#include <algorithm>

namespace waymark {

VtkGlWindow::VtkGlWindow()
    : QOpenGLWindow(QOpenGLWindow::NoPartialUpdate)
    , m_window(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New())
    , m_renderer(vtkSmartPointer<vtkRenderer>::New())
    , m_interactor(vtkSmartPointer<vtkGenericRenderWindowInteractor>::New())
    , m_wheelEnd(new QTimer(this)) {
    m_wheelEnd->setSingleShot(true);
    m_wheelEnd->setInterval(250);
    connect(m_wheelEnd, &QTimer::timeout, this, [this] { setInteracting(false); });
    // An opaque background leaves alpha 1 everywhere (blending keeps it), so frames and grabs are opaque.
    m_renderer->SetBackgroundAlpha(1.0);
    m_window->SetAlphaBitPlanes(1); // translucent maps: depth peeling needs destination alpha
    m_window->SetMultiSamples(0);
    m_window->AddRenderer(m_renderer);
    m_window->SetInteractor(m_interactor);
    m_interactor->SetRenderWindow(m_window);
    auto style = vtkSmartPointer<vtkInteractorStyleTrackballCamera>::New();
    m_interactor->SetInteractorStyle(style);
    m_interactor->Enable();
    m_interactor->EnableRenderOff(); // renders go through update() -> paintGL
    for (unsigned long event :
         {vtkCommand::WindowMakeCurrentEvent, vtkCommand::WindowIsCurrentEvent, vtkCommand::WindowFrameEvent})
        m_window->AddObserver(event, this, &VtkGlWindow::onWindowEvent);
    // The interactor asks for renders when the style moved the camera.
    m_interactor->AddObserver(vtkCommand::RenderEvent, this, &VtkGlWindow::onWindowEvent);
}

VtkGlWindow::~VtkGlWindow() {
    makeCurrent();
    m_window->Finalize();
    m_window->RemoveAllObservers();
    doneCurrent();
}

QSurfaceFormat VtkGlWindow::defaultFormat() {
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 2);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
    format.setRedBufferSize(8);
    format.setGreenBufferSize(8);
    format.setBlueBufferSize(8);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    format.setAlphaBufferSize(8);
    return format;
}

void VtkGlWindow::onWindowEvent(vtkObject*, unsigned long event, void* data) {
    switch (event) {
    case vtkCommand::WindowMakeCurrentEvent:
        // The context only: nothing may rebind framebuffers behind VTK's state cache.
        if (context())
            context()->makeCurrent(this);
        break;
    case vtkCommand::WindowIsCurrentEvent:
        *static_cast<bool*>(data) = context() && QOpenGLContext::currentContext() == context();
        break;
    case vtkCommand::WindowFrameEvent:
    case vtkCommand::RenderEvent:
        update();
        break;
    default:
        break;
    }
}

void VtkGlWindow::initializeGL() {
    m_window->SetOwnContext(false);
    m_window->SetReadyForRendering(true);
    m_window->SetFrameBlitModeToNoBlit(); // paintGL blits into the window's framebuffer itself
    m_window->SetForceMaximumHardwareLineWidth(1);
    m_window->OpenGLInitContext();
    m_initialized = true;
}

double VtkGlWindow::renderScale() const {
    return devicePixelRatio() * (m_interacting ? m_interactiveScale : 1.0);
}

void VtkGlWindow::applyRenderSize() {
    const double scale = renderScale();
    const int pw = std::max(1, int(width() * scale));
    const int ph = std::max(1, int(height() * scale));
    m_interactor->UpdateSize(pw, ph);
    m_window->SetSize(pw, ph);
}

void VtkGlWindow::resizeGL(int, int) {
    applyRenderSize();
}

void VtkGlWindow::setInteracting(bool interacting) {
    if (interacting == m_interacting)
        return;
    m_interacting = interacting;
    applyRenderSize();
    Q_EMIT interactingChanged(interacting);
    update();
}

void VtkGlWindow::setInteractiveScale(double scale) {
    m_interactiveScale = std::clamp(scale, 0.1, 1.0);
    if (m_interacting)
        applyRenderSize();
}

void VtkGlWindow::paintGL() {
    renderInto(defaultFramebufferObject());
}

void VtkGlWindow::renderInto(GLuint framebuffer) {
    if (!m_initialized)
        return;
    m_window->Render();
    QOpenGLExtraFunctions* f = context()->extraFunctions();
    f->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, framebuffer);
    const GLenum buffers[1] = {framebuffer == 0 ? GLenum(GL_BACK_LEFT) : GLenum(GL_COLOR_ATTACHMENT0)};
    f->glDrawBuffers(1, buffers);
    const GLboolean scissor = f->glIsEnabled(GL_SCISSOR_TEST);
    if (scissor) {
        m_window->GetState()->vtkglDisable(GL_SCISSOR_TEST);
        f->glDisable(GL_SCISSOR_TEST);
    }
    const int* size = m_window->GetRenderFramebuffer()->GetLastSize();
    const int w = int(width() * devicePixelRatio());
    const int h = int(height() * devicePixelRatio());
    m_window->BlitDisplayFramebuffer(0, 0, 0, size[0], size[1], 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    if (scissor) {
        m_window->GetState()->vtkglEnable(GL_SCISSOR_TEST);
        f->glEnable(GL_SCISSOR_TEST);
    }
}

QImage VtkGlWindow::grabFrame() {
    if (!isExposed() && !m_initialized)
        return {};
    makeCurrent();
    QOpenGLFramebufferObject target(size() * devicePixelRatio());
    renderInto(target.handle());
    QImage image = target.toImage();
    // The blit wrote the window's framebuffer binding into VTK's view of the state: restore it.
    context()->extraFunctions()->glBindFramebuffer(GL_FRAMEBUFFER, defaultFramebufferObject());
    doneCurrent();
    image.setDevicePixelRatio(devicePixelRatio());
    return image;
}

void VtkGlWindow::renderNow() {
    makeCurrent();
    paintGL();
    context()->functions()->glFinish();
    doneCurrent();
}

void VtkGlWindow::setEventPosition(const QPointF& position, Qt::KeyboardModifiers modifiers, bool repeat) {
    const double scale = renderScale();
    m_interactor->SetEventInformationFlipY(int(position.x() * scale), int(position.y() * scale),
                                           modifiers.testFlag(Qt::ControlModifier) ? 1 : 0,
                                           modifiers.testFlag(Qt::ShiftModifier) ? 1 : 0, 0, repeat ? 1 : 0);
    m_interactor->SetAltKey(modifiers.testFlag(Qt::AltModifier) ? 1 : 0);
}

void VtkGlWindow::mousePressEvent(QMouseEvent* event) {
    m_pressPosition = event->position();
    m_dragged = false;
    setInteracting(true);
    setEventPosition(event->position(), event->modifiers());
    switch (event->button()) {
    case Qt::LeftButton:
        m_interactor->InvokeEvent(vtkCommand::LeftButtonPressEvent, event);
        break;
    case Qt::MiddleButton:
        m_interactor->InvokeEvent(vtkCommand::MiddleButtonPressEvent, event);
        break;
    case Qt::RightButton:
        m_interactor->InvokeEvent(vtkCommand::RightButtonPressEvent, event);
        break;
    default:
        break;
    }
}

void VtkGlWindow::mouseMoveEvent(QMouseEvent* event) {
    if ((event->position() - m_pressPosition).manhattanLength() > 4)
        m_dragged = true;
    setEventPosition(event->position(), event->modifiers());
    m_interactor->InvokeEvent(vtkCommand::MouseMoveEvent, event);
}

void VtkGlWindow::mouseReleaseEvent(QMouseEvent* event) {
    setEventPosition(event->position(), event->modifiers());
    setInteracting(false);
    switch (event->button()) {
    case Qt::LeftButton:
        m_interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent, event);
        if (!m_dragged) {
            const qreal dpr = devicePixelRatio();
            Q_EMIT clicked(int(event->position().x() * dpr), int((height() - event->position().y()) * dpr));
        }
        break;
    case Qt::MiddleButton:
        m_interactor->InvokeEvent(vtkCommand::MiddleButtonReleaseEvent, event);
        break;
    case Qt::RightButton:
        m_interactor->InvokeEvent(vtkCommand::RightButtonReleaseEvent, event);
        break;
    default:
        break;
    }
}

void VtkGlWindow::wheelEvent(QWheelEvent* event) {
    setInteracting(true);
    m_wheelEnd->start();
    setEventPosition(event->position(), event->modifiers());
    if (event->angleDelta().y() > 0)
        m_interactor->InvokeEvent(vtkCommand::MouseWheelForwardEvent, event);
    else if (event->angleDelta().y() < 0)
        m_interactor->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, event);
}

bool VtkGlWindow::event(QEvent* event) {
    if (event->type() == QEvent::Enter)
        m_interactor->InvokeEvent(vtkCommand::EnterEvent, event);
    else if (event->type() == QEvent::Leave)
        m_interactor->InvokeEvent(vtkCommand::LeaveEvent, event);
    return QOpenGLWindow::event(event);
}

} // namespace waymark
