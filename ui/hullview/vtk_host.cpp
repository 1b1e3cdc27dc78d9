#include "vtk_host.h"

// Qt's GL headers give the GL enums; vtk_glew.h must not be included here (notes/vtk-in-qt6.md).
#include <QMouseEvent>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QWheelEvent>

#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkInteractorStyleTrackballCamera.h>
#include <vtkNew.h>
#include <vtkOpenGLState.h>

#include <cmath>

namespace davit::ui::detail {

VtkHost::VtkHost(QWidget* parent) : QOpenGLWidget(parent)
{
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setMinimumSize(120, 90);

    m_window = vtkSmartPointer<vtkGenericOpenGLRenderWindow>::New();
    // Not ready until initializeGL() has a context; Qt does the final blit, not VTK.
    m_window->SetReadyForRendering(false);
    m_window->SetFrameBlitModeToNoBlit();
    m_window->SetMultiSamples(0);
    m_window->SetForceMaximumHardwareLineWidth(1);

    m_window->AddObserver(vtkCommand::WindowMakeCurrentEvent, this, &VtkHost::onMakeCurrent);
    m_window->AddObserver(vtkCommand::WindowIsCurrentEvent, this, &VtkHost::onIsCurrent);
    m_window->AddObserver(vtkCommand::WindowFrameEvent, this, &VtkHost::onFrame);
    m_window->AddObserver(vtkCommand::WindowIsDirectEvent, this, &VtkHost::onSupports);
    m_window->AddObserver(vtkCommand::WindowSupportsOpenGLEvent, this, &VtkHost::onSupports);

    m_interactor = vtkSmartPointer<vtkGenericRenderWindowInteractor>::New();
    m_interactor->SetRenderWindow(m_window);
    // The interactor never renders by itself: its requests become update() (see paintGL()).
    m_interactor->EnableRenderOff();
    m_interactor->AddObserver(vtkCommand::RenderEvent, this, &VtkHost::onRenderRequest);
    vtkNew<vtkInteractorStyleTrackballCamera> style;
    m_interactor->SetInteractorStyle(style);
    m_interactor->Initialize();
}

VtkHost::~VtkHost()
{
    // ~QOpenGLWidget destroys the context after this body and the members: its
    // aboutToBeDestroyed must not reach the handler below then (the object is no longer a
    // VtkHost and m_window is gone; UBSan: "member call ... not an object of type VtkHost").
    disconnect(m_contextConnection);
    if (context()) {
        makeCurrent();
        finalizeVtk();
        doneCurrent();
    }
    m_interactor->SetInteractorStyle(nullptr);
    m_interactor->SetRenderWindow(nullptr);
    m_window->RemoveAllObservers();
}

void VtkHost::finalizeVtk()
{
    if (m_initialized) {
        m_window->SetReadyForRendering(false);
        m_window->Finalize();
        m_initialized = false;
    }
}

void VtkHost::onMakeCurrent(vtkObject*, unsigned long, void*)
{
    // The raw context, not QOpenGLWidget::makeCurrent(): the latter re-binds Qt's framebuffer
    // behind VTK's cached state.
    QOpenGLContext* ctx = context();
    if (ctx && QOpenGLContext::currentContext() != ctx)
        ctx->makeCurrent(ctx->surface());
}

void VtkHost::onIsCurrent(vtkObject*, unsigned long, void* callData)
{
    *static_cast<bool*>(callData) = context() && QOpenGLContext::currentContext() == context();
}

void VtkHost::onFrame(vtkObject*, unsigned long, void*)
{
    // VTK rendered outside paintGL() (e.g. a widget of its own): show it at the next paint.
    if (!m_inPaint)
        update();
}

void VtkHost::onSupports(vtkObject*, unsigned long, void* callData)
{
    *static_cast<int*>(callData) = 1;
}

void VtkHost::onRenderRequest(vtkObject*, unsigned long, void*)
{
    if (!m_inPaint)
        update();
}

void VtkHost::initializeGL()
{
    if (m_initialized)
        finalizeVtk();
    vtkOpenGLState* state = m_window->GetState();
    state->Reset();
    m_window->SetOwnContext(0);
    m_window->OpenGLInitContext();
    m_window->SetReadyForRendering(true);
    m_window->SetMapped(1);
    m_window->SetIsDirect(1);
    m_initialized = true;
    updateVtkSize();
    // Free VTK's GL objects while the context still exists. A reparented widget gets a new
    // context (and initializeGL() again): watch the current one only.
    disconnect(m_contextConnection);
    m_contextConnection = connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, [this] {
        makeCurrent();
        finalizeVtk();
        doneCurrent();
    });
}

void VtkHost::updateVtkSize()
{
    const double dpr = devicePixelRatioF();
    const int w = static_cast<int>(std::lround(width() * dpr));
    const int h = static_cast<int>(std::lround(height() * dpr));
    m_interactor->UpdateSize(w, h); // also sizes the render window
    m_window->SetSize(w, h);
    m_window->SetDPI(static_cast<int>(std::lround(72 * dpr)));
}

void VtkHost::resizeGL(int, int)
{
    updateVtkSize();
}

void VtkHost::paintGL()
{
    if (!m_initialized)
        return;
    m_inPaint = true;
    vtkOpenGLState* state = m_window->GetState();
    state->Reset();
    state->Push();
    // Qt leaves GL_LESS; VTK expects GL_LEQUAL.
    state->vtkglDepthFunc(GL_LEQUAL);
    m_window->Render();

    // Rendering may have run callbacks that made another context current.
    if (QOpenGLContext::currentContext() != context())
        makeCurrent();
    const double dpr = devicePixelRatioF();
    const int w = static_cast<int>(std::lround(width() * dpr));
    const int h = static_cast<int>(std::lround(height() * dpr));
    state->ResetFramebufferBindings();
    state->vtkglBindFramebuffer(GL_DRAW_FRAMEBUFFER, defaultFramebufferObject());
    state->vtkglViewport(0, 0, w, h);
    state->vtkglScissor(0, 0, w, h);
    m_window->BlitDisplayFramebuffer(0, 0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    // Opaque result whatever VTK left in alpha (Qt composes the widget with its alpha).
    state->vtkglColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    state->vtkglClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    state->vtkglClear(GL_COLOR_BUFFER_BIT);
    state->vtkglColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    state->Pop();
    m_inPaint = false;
}

void VtkHost::setEventPosition(const QPointF& pos, Qt::KeyboardModifiers mods, char key,
                               const char* keySym)
{
    const double dpr = devicePixelRatioF();
    const int x = static_cast<int>(std::lround(pos.x() * dpr));
    const int y = static_cast<int>(std::lround(pos.y() * dpr));
    m_interactor->SetEventInformationFlipY(x, y, (mods & Qt::ControlModifier) ? 1 : 0,
                                           (mods & Qt::ShiftModifier) ? 1 : 0, key, 0, keySym);
    m_interactor->SetAltKey((mods & Qt::AltModifier) ? 1 : 0);
}

void VtkHost::mousePressEvent(QMouseEvent* e)
{
    setEventPosition(e->position(), e->modifiers());
    m_pressPos = e->position().toPoint();
    m_dragged = false;
    switch (e->button()) {
    case Qt::LeftButton: m_interactor->LeftButtonPressEvent(); break;
    case Qt::MiddleButton: m_interactor->MiddleButtonPressEvent(); break;
    case Qt::RightButton: m_interactor->RightButtonPressEvent(); break;
    default: break;
    }
    e->accept();
}

void VtkHost::mouseReleaseEvent(QMouseEvent* e)
{
    setEventPosition(e->position(), e->modifiers());
    switch (e->button()) {
    case Qt::LeftButton: m_interactor->LeftButtonReleaseEvent(); break;
    case Qt::MiddleButton: m_interactor->MiddleButtonReleaseEvent(); break;
    case Qt::RightButton: m_interactor->RightButtonReleaseEvent(); break;
    default: break;
    }
    if (e->button() == Qt::LeftButton && !m_dragged && onClick) {
        int* p = m_interactor->GetEventPosition();
        onClick(p[0], p[1]);
    }
    e->accept();
}

void VtkHost::mouseMoveEvent(QMouseEvent* e)
{
    if ((e->position().toPoint() - m_pressPos).manhattanLength() > 4)
        m_dragged = true;
    setEventPosition(e->position(), e->modifiers());
    m_interactor->MouseMoveEvent();
    e->accept();
}

void VtkHost::mouseDoubleClickEvent(QMouseEvent* e)
{
    mousePressEvent(e);
}

void VtkHost::wheelEvent(QWheelEvent* e)
{
    // One VTK wheel step per 120 units (a notch); touchpads send smaller deltas.
    const QPoint d = e->angleDelta();
    m_wheelAccumulator += std::abs(d.y()) >= std::abs(d.x()) ? d.y() : d.x();
    setEventPosition(e->position(), e->modifiers());
    while (m_wheelAccumulator >= 120) {
        m_interactor->MouseWheelForwardEvent();
        m_wheelAccumulator -= 120;
    }
    while (m_wheelAccumulator <= -120) {
        m_interactor->MouseWheelBackwardEvent();
        m_wheelAccumulator += 120;
    }
    e->accept();
}

void VtkHost::keyPressEvent(QKeyEvent* e)
{
    // Only the safe single-letter commands of the trackball style: r (reset camera), w
    // (wireframe), s (surface). 'e'/'q' would ask the interactor to quit, 'f' to fly.
    const QString t = e->text().toLower();
    if (t == QLatin1String("r") || t == QLatin1String("w") || t == QLatin1String("s")) {
        const char c = t.at(0).toLatin1();
        const char sym[2] = {c, 0};
        setEventPosition(mapFromGlobal(QCursor::pos()), e->modifiers(), c, sym);
        m_interactor->KeyPressEvent();
        m_interactor->CharEvent();
        e->accept();
        return;
    }
    QOpenGLWidget::keyPressEvent(e);
}

void VtkHost::keyReleaseEvent(QKeyEvent* e)
{
    QOpenGLWidget::keyReleaseEvent(e);
}

void VtkHost::enterEvent(QEnterEvent* e)
{
    m_interactor->EnterEvent();
    QOpenGLWidget::enterEvent(e);
}

void VtkHost::leaveEvent(QEvent* e)
{
    m_interactor->LeaveEvent();
    QOpenGLWidget::leaveEvent(e);
}

} // namespace davit::ui::detail
