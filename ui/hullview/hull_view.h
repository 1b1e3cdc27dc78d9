#pragma once
// HullView: the 3D view of panelled hulls (the only Davit code that touches VTK, which stays
// PRIVATE behind this header: no VTK type appears here).
//
// Shows PanelMesh objects in the study frame (conventions.md: x forward, y to port, z up,
// metres): wet hull panels yellow, dry hull panels green, lids grey and translucent,
// appendages red and propellers blue; panel edges and outward normals (arrows) on demand; the
// calm waterplane z = 0; the crane tip P and lifting point Q with a line between them (placement
// warnings, e.g. the tip not over the boat, in an amber text along the bottom); an axes
// triad; standard views. A left click on a panel emits panelPicked() with its number, area,
// normal and warning.
//
// Needs a desktop OpenGL 3.2 core context (set QSurfaceFormat::setDefaultFormat() before the
// QApplication, see app/gui_main.cpp). On platforms that cannot give one (offscreen, minimal,
// or DAVIT_NO_GL=1) it shows a text placeholder instead and never touches VTK.

#include "mesh/panel_mesh.h"

#include <Eigen/Core>

#include <QImage>
#include <QString>
#include <QWidget>

#include <map>
#include <memory>
#include <optional>
#include <vector>

namespace davit::ui {

/// Sets the default surface format VTK needs (desktop OpenGL 3.2 core, RGBA8, depth 24, no
/// multisampling). Call before constructing the QApplication (notes/vtk-in-qt6.md).
void setVtkSurfaceFormat();

enum class HullRole {
    Hull,      ///< coloured by panel kind (wet yellow, dry green, lid grey)
    Appendage, ///< red (keels, skegs, rudders, bilge keels)
    Propeller, ///< blue
};

/// One displayed object: a mesh already placed in the study frame.
struct HullObject {
    QString name;
    PanelMesh mesh;
    HullRole role = HullRole::Hull;
    std::map<int, QString> warnings; ///< panel index -> warning text (mesh quality checks)
};

/// What a click on a panel found.
struct PanelPick {
    int object = -1; ///< index into objects(), -1: nothing hit
    int panel = -1;  ///< panel index in that object's mesh
    QString objectName;
    PanelKind kind = PanelKind::WetHull;
    double area = 0.0; ///< m²
    Eigen::Vector3d normal = Eigen::Vector3d::Zero();
    Eigen::Vector3d centroid = Eigen::Vector3d::Zero(); ///< m, study frame
    QString warning;
    bool valid() const { return object >= 0 && panel >= 0; }
    /// "frigate panel 412 (wet): area 0.52 m², normal (0.00, -1.00, 0.00), ..." one line.
    QString describe() const;
};

enum class StandardView {
    Bow,       ///< from ahead, looking aft
    Beam,      ///< from starboard (−y), looking to port
    Plan,      ///< from above, bow up
    Isometric, ///< from ahead, starboard and above
};

class HullView : public QWidget {
    Q_OBJECT
public:
    explicit HullView(QWidget* parent = nullptr);
    ~HullView() override;

    /// True when this platform can host the OpenGL view (not offscreen/minimal, a GL 3.2
    /// context can be created, DAVIT_NO_GL unset). Needs a QGuiApplication.
    static bool platformSupportsGL();
    /// The VTK version this view is built with, e.g. "9.1.0".
    static QString vtkVersion();
    /// True when this instance renders with VTK (false: text placeholder).
    bool hasGL() const;

    /// Replaces the displayed objects. The camera is fitted the first time objects appear.
    void setObjects(std::vector<HullObject> objects);
    const std::vector<HullObject>& objects() const;

    /// Crane tip P and lifting point Q in the study frame (m); nullopt hides the marker.
    void setPoints(std::optional<Eigen::Vector3d> craneTip,
                   std::optional<Eigen::Vector3d> liftingPoint);

    void setShowEdges(bool on);
    void setShowNormals(bool on);
    void setShowWaterplane(bool on);
    bool showEdges() const;
    bool showNormals() const;
    bool showWaterplane() const;

    /// A red error text over the view (e.g. "boat overlaps the ship"); empty hides it.
    void setErrorText(const QString& text);
    QString errorText() const;
    /// An amber warning text along the bottom (e.g. "the crane tip is 2 m from over the lifting
    /// point"); empty hides it.
    void setWarningText(const QString& text);
    QString warningText() const;

    void setStandardView(StandardView view);
    /// Fits the camera to the scene, keeping the direction of view.
    void fitCamera();

    /// The panel under a widget position (logical pixels), as a click would report it.
    PanelPick pickAt(const QPoint& pos);

    /// The current picture (3D content included) as an image of the widget's size.
    QImage renderImage();

    /// Number of VTK actors for each displayed part (for tests and the status bar).
    QString sceneSummary() const;

signals:
    void panelPicked(const davit::ui::PanelPick& pick);

private:
    struct Impl;
    std::unique_ptr<Impl> d;
};

} // namespace davit::ui
