#include "vtk_gl_widget.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLExtraFunctions>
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

VtkGlWidget::VtkGlWidget(QWidget* parent)
    : QOpenGLWidget(parent)
    , m_window(vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New())
    , m_renderer(vtkSmartPointer<vtkRenderer>::New())
    , m_interactor(vtkSmartPointer<vtkGenericRenderWindowInteractor>::New())
    , m_wheelEnd(new QTimer(this)) {
    m_wheelEnd->setSingleShot(true);
    m_wheelEnd->setInterval(250);
    connect(m_wheelEnd, &QTimer::timeout, this, [this] { setInteracting(false); });
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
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
        m_window->AddObserver(event, this, &VtkGlWidget::onWindowEvent);
    // The interactor asks for renders when the style moved the camera.
    m_interactor->AddObserver(vtkCommand::RenderEvent, this, &VtkGlWidget::onWindowEvent);
}

VtkGlWidget::~VtkGlWidget() {
    makeCurrent();
    m_window->Finalize();
    m_window->RemoveAllObservers();
    doneCurrent();
}

QSurfaceFormat VtkGlWidget::defaultFormat() {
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

void VtkGlWidget::onWindowEvent(vtkObject*, unsigned long event, void* data) {
    switch (event) {
    case vtkCommand::WindowMakeCurrentEvent:
        // Not QOpenGLWidget::makeCurrent(): that rebinds Qt's framebuffer behind VTK's state cache.
        if (context())
            context()->makeCurrent(context()->surface());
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

void VtkGlWidget::initializeGL() {
    m_window->SetOwnContext(false);
    m_window->SetReadyForRendering(true);
    m_window->SetFrameBlitModeToNoBlit(); // paintGL blits into Qt's framebuffer itself
    m_window->SetForceMaximumHardwareLineWidth(1);
    m_window->OpenGLInitContext();
    m_initialized = true;
}

double VtkGlWidget::renderScale() const {
    return devicePixelRatioF() * (m_interacting ? m_interactiveScale : 1.0);
}

void VtkGlWidget::applyRenderSize() {
    const double scale = renderScale();
    const int pw = std::max(1, int(width() * scale));
    const int ph = std::max(1, int(height() * scale));
    m_interactor->UpdateSize(pw, ph);
    m_window->SetSize(pw, ph);
}

void VtkGlWidget::resizeGL(int, int) {
    applyRenderSize();
}

void VtkGlWidget::setInteracting(bool interacting) {
    if (interacting == m_interacting)
        return;
    m_interacting = interacting;
    applyRenderSize();
    Q_EMIT interactingChanged(interacting);
    update();
}

void VtkGlWidget::setInteractiveScale(double scale) {
    m_interactiveScale = std::clamp(scale, 0.1, 1.0);
    if (m_interacting)
        applyRenderSize();
}

void VtkGlWidget::paintGL() {
    if (!m_initialized)
        return;
    m_window->Render();
    QOpenGLExtraFunctions* f = context()->extraFunctions();
    f->glBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
    const GLenum buffers[1] = {GL_COLOR_ATTACHMENT0};
    f->glDrawBuffers(1, buffers);
    const GLboolean scissor = f->glIsEnabled(GL_SCISSOR_TEST);
    if (scissor) {
        m_window->GetState()->vtkglDisable(GL_SCISSOR_TEST);
        f->glDisable(GL_SCISSOR_TEST);
    }
    const int* size = m_window->GetRenderFramebuffer()->GetLastSize();
    const int w = int(width() * devicePixelRatioF());
    const int h = int(height() * devicePixelRatioF());
    m_window->BlitDisplayFramebuffer(0, 0, 0, size[0], size[1], 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    // Opaque alpha, or grabs and some compositors show the widget through.
    f->glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    f->glClearColor(0, 0, 0, 1);
    f->glClear(GL_COLOR_BUFFER_BIT);
    f->glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    if (scissor) {
        m_window->GetState()->vtkglEnable(GL_SCISSOR_TEST);
        f->glEnable(GL_SCISSOR_TEST);
    }
}

void VtkGlWidget::renderNow() {
    makeCurrent();
    paintGL();
    context()->functions()->glFinish();
    doneCurrent();
}

void VtkGlWidget::setEventPosition(const QPointF& position, Qt::KeyboardModifiers modifiers, bool repeat) {
    const double scale = renderScale();
    m_interactor->SetEventInformationFlipY(int(position.x() * scale), int(position.y() * scale),
                                           modifiers.testFlag(Qt::ControlModifier) ? 1 : 0,
                                           modifiers.testFlag(Qt::ShiftModifier) ? 1 : 0, 0, repeat ? 1 : 0);
    m_interactor->SetAltKey(modifiers.testFlag(Qt::AltModifier) ? 1 : 0);
}

void VtkGlWidget::mousePressEvent(QMouseEvent* event) {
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

void VtkGlWidget::mouseMoveEvent(QMouseEvent* event) {
    if ((event->position() - m_pressPosition).manhattanLength() > 4)
        m_dragged = true;
    setEventPosition(event->position(), event->modifiers());
    m_interactor->InvokeEvent(vtkCommand::MouseMoveEvent, event);
}

void VtkGlWidget::mouseReleaseEvent(QMouseEvent* event) {
    setEventPosition(event->position(), event->modifiers());
    setInteracting(false);
    switch (event->button()) {
    case Qt::LeftButton:
        m_interactor->InvokeEvent(vtkCommand::LeftButtonReleaseEvent, event);
        if (!m_dragged) {
            const qreal dpr = devicePixelRatioF();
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

void VtkGlWidget::wheelEvent(QWheelEvent* event) {
    setInteracting(true);
    m_wheelEnd->start();
    setEventPosition(event->position(), event->modifiers());
    if (event->angleDelta().y() > 0)
        m_interactor->InvokeEvent(vtkCommand::MouseWheelForwardEvent, event);
    else if (event->angleDelta().y() < 0)
        m_interactor->InvokeEvent(vtkCommand::MouseWheelBackwardEvent, event);
}

void VtkGlWidget::enterEvent(QEnterEvent* event) {
    m_interactor->InvokeEvent(vtkCommand::EnterEvent, event);
}

void VtkGlWidget::leaveEvent(QEvent* event) {
    m_interactor->InvokeEvent(vtkCommand::LeaveEvent, event);
}

} // namespace waymark
