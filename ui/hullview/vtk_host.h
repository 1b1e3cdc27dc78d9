#pragma once
// INTERNAL to davit_hullview (includes VTK): a QOpenGLWidget that hosts a
// vtkGenericOpenGLRenderWindow, the design of notes/vtk-in-qt6.md (VTK 9.1's own Qt widget is
// built for Qt 5 and cannot be loaded into this Qt 6 process).
//
// All VTK rendering happens inside paintGL(): the interactor's own rendering is switched off
// and its render requests become QWidget::update(). VTK renders into its own framebuffers; the
// display framebuffer is blitted into Qt's framebuffer object at the end of paintGL().

#include <QOpenGLWidget>
#include <QPoint>

#include <vtkSmartPointer.h>

#include <functional>

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;
class vtkObject;

namespace davit::ui::detail {

class VtkHost final : public QOpenGLWidget {
public:
    explicit VtkHost(QWidget* parent = nullptr);
    ~VtkHost() override;

    vtkGenericOpenGLRenderWindow* renderWindow() const { return m_window; }
    vtkGenericRenderWindowInteractor* interactor() const { return m_interactor; }

    /// Called with the position in VTK display coordinates (device pixels, y up) when the left
    /// button is pressed and released without dragging.
    std::function<void(int x, int y)> onClick;

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;

    void mousePressEvent(QMouseEvent* e) override;
    void mouseReleaseEvent(QMouseEvent* e) override;
    void mouseMoveEvent(QMouseEvent* e) override;
    void mouseDoubleClickEvent(QMouseEvent* e) override;
    void wheelEvent(QWheelEvent* e) override;
    void keyPressEvent(QKeyEvent* e) override;
    void keyReleaseEvent(QKeyEvent* e) override;
    void enterEvent(QEnterEvent* e) override;
    void leaveEvent(QEvent* e) override;

private:
    void onMakeCurrent(vtkObject*, unsigned long, void*);
    void onIsCurrent(vtkObject*, unsigned long, void* callData);
    void onFrame(vtkObject*, unsigned long, void*);
    void onSupports(vtkObject*, unsigned long, void* callData);
    void onRenderRequest(vtkObject*, unsigned long, void*);
    void finalizeVtk();
    void updateVtkSize();
    /// Sets the interactor's event position from a widget position (device pixels, y flipped).
    void setEventPosition(const QPointF& pos, Qt::KeyboardModifiers mods, char key = 0,
                          const char* keySym = nullptr);

    vtkSmartPointer<vtkGenericOpenGLRenderWindow> m_window;
    vtkSmartPointer<vtkGenericRenderWindowInteractor> m_interactor;
    bool m_inPaint = false;
    bool m_initialized = false;
    /// aboutToBeDestroyed of the current context -> finalizeVtk(); cut in the destructor.
    QMetaObject::Connection m_contextConnection;
    int m_wheelAccumulator = 0;
    QPoint m_pressPos;
    bool m_dragged = false;
};

} // namespace davit::ui::detail
