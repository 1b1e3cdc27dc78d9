#include "hull_view.h"

#include <QSurfaceFormat>

#include "vtk_host.h"

#include <QGuiApplication>
#include <QLabel>
#include <QOpenGLContext>
#include <QPainter>
#include <QStackedLayout>

#include <vtkActor.h>
#include <vtkArrowSource.h>
#include <vtkAxesActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellPicker.h>
#include <vtkDoubleArray.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkGenericRenderWindowInteractor.h>
#include <vtkGlyph3D.h>
#include <vtkLineSource.h>
#include <vtkNew.h>
#include <vtkOrientationMarkerWidget.h>
#include <vtkPlaneSource.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVersion.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>

namespace davit::ui {

void setVtkSurfaceFormat()
{
    QSurfaceFormat fmt;
    fmt.setRenderableType(QSurfaceFormat::OpenGL);
    fmt.setVersion(3, 2);
    fmt.setProfile(QSurfaceFormat::CoreProfile);
    fmt.setRedBufferSize(8);
    fmt.setGreenBufferSize(8);
    fmt.setBlueBufferSize(8);
    fmt.setAlphaBufferSize(8);
    fmt.setDepthBufferSize(24);
    fmt.setSamples(0);
    QSurfaceFormat::setDefaultFormat(fmt);
}

namespace {

// Naval-architecture display colours (RGB 0-255).
constexpr unsigned char kWet[3] = {242, 204, 20};      // yellow
constexpr unsigned char kDry[3] = {60, 170, 70};       // green
constexpr unsigned char kAppendage[3] = {200, 40, 40}; // red
constexpr unsigned char kPropeller[3] = {40, 80, 210}; // blue
constexpr double kLidGrey[3] = {0.6, 0.6, 0.6};

const char* kindName(PanelKind k)
{
    switch (k) {
    case PanelKind::WetHull: return "wet";
    case PanelKind::DryHull: return "dry";
    case PanelKind::Lid: return "lid";
    }
    return "?";
}

/// Cells of one actor map back to panels of one object.
struct ActorPanels {
    int object = -1;
    std::vector<int> panels; ///< VTK cell id -> panel index
};

vtkSmartPointer<vtkPolyData> makePolyData(const PanelMesh& mesh, bool lids, HullRole role,
                                          std::vector<int>& panels)
{
    auto pts = vtkSmartPointer<vtkPoints>::New();
    pts->SetDataTypeToDouble();
    pts->SetNumberOfPoints(mesh.nVertices());
    for (int i = 0; i < mesh.nVertices(); ++i) {
        const Eigen::Vector3d& v = mesh.vertex(i);
        pts->SetPoint(i, v.x(), v.y(), v.z());
    }
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    auto colours = vtkSmartPointer<vtkUnsignedCharArray>::New();
    colours->SetNumberOfComponents(3);
    colours->SetName("colours");
    panels.clear();
    for (int p = 0; p < mesh.nPanels(); ++p) {
        const Panel& panel = mesh.panel(p);
        if ((panel.kind == PanelKind::Lid) != lids)
            continue;
        vtkIdType ids[4];
        const int n = panel.nVertices();
        for (int k = 0; k < n; ++k)
            ids[k] = panel.vertices[static_cast<std::size_t>(k)];
        cells->InsertNextCell(n, ids);
        const unsigned char* c = role == HullRole::Appendage        ? kAppendage
                                 : role == HullRole::Propeller      ? kPropeller
                                 : panel.kind == PanelKind::DryHull ? kDry
                                                                    : kWet;
        colours->InsertNextTypedTuple(c);
        panels.push_back(p);
    }
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(pts);
    pd->SetPolys(cells);
    if (!lids)
        pd->GetCellData()->SetScalars(colours);
    return pd;
}

} // namespace

QString PanelPick::describe() const
{
    if (!valid())
        return QStringLiteral("no panel here");
    QString s = QStringLiteral("%1 panel %2 (%3): area %4 m², normal (%5, %6, %7), centre "
                               "(%8, %9, %10) m")
                    .arg(objectName)
                    .arg(panel)
                    .arg(QLatin1String(kindName(kind)))
                    .arg(area, 0, 'g', 4)
                    .arg(normal.x(), 0, 'f', 3)
                    .arg(normal.y(), 0, 'f', 3)
                    .arg(normal.z(), 0, 'f', 3)
                    .arg(centroid.x(), 0, 'f', 2)
                    .arg(centroid.y(), 0, 'f', 2)
                    .arg(centroid.z(), 0, 'f', 2);
    if (!warning.isEmpty())
        s += QStringLiteral("; warning: ") + warning;
    return s;
}

struct HullView::Impl {
    HullView* q = nullptr;
    std::vector<HullObject> objects;
    std::optional<Eigen::Vector3d> craneTip, liftingPoint;
    bool edges = true, normals = false, water = true;
    bool cameraFitted = false;
    StandardView view = StandardView::Isometric;

    QStackedLayout* stack = nullptr;
    QLabel* placeholder = nullptr;
    QLabel* error = nullptr;
    QLabel* warning = nullptr; ///< placement warnings (crane out of reach, tip not over the boat)
    detail::VtkHost* host = nullptr;

    vtkSmartPointer<vtkRenderer> renderer;
    std::vector<vtkSmartPointer<vtkActor>> meshActors;
    std::vector<vtkSmartPointer<vtkActor>> normalActors;
    std::vector<std::pair<vtkActor*, ActorPanels>> pickMap;
    vtkSmartPointer<vtkPlaneSource> waterSource;
    vtkSmartPointer<vtkActor> waterActor;
    vtkSmartPointer<vtkSphereSource> pSource, qSource;
    vtkSmartPointer<vtkActor> pActor, qActor, pqActor;
    vtkSmartPointer<vtkLineSource> pqSource;
    vtkSmartPointer<vtkBillboardTextActor3D> pLabel, qLabel;
    vtkSmartPointer<vtkActor> highlightActor;
    vtkSmartPointer<vtkOrientationMarkerWidget> triad;
    vtkSmartPointer<vtkCellPicker> picker;

    void setupVtk();
    void rebuildMeshes();
    void updateWater();
    void updatePoints();
    void updatePlaceholder();
    void highlight(const PanelPick& pick);
    void applyView();
    std::pair<Eigen::Vector3d, Eigen::Vector3d> sceneBounds() const;
    PanelPick pickDisplay(int x, int y);
    void requestRender()
    {
        if (host)
            host->update();
        updatePlaceholder();
    }
};

std::pair<Eigen::Vector3d, Eigen::Vector3d> HullView::Impl::sceneBounds() const
{
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
    Eigen::Vector3d hi = -lo;
    for (const HullObject& o : objects) {
        if (o.mesh.nVertices() == 0)
            continue;
        const auto [a, b] = o.mesh.bounds();
        lo = lo.cwiseMin(a);
        hi = hi.cwiseMax(b);
    }
    for (const auto& p : {craneTip, liftingPoint})
        if (p) {
            lo = lo.cwiseMin(*p);
            hi = hi.cwiseMax(*p);
        }
    if (!std::isfinite(lo.x())) {
        lo = Eigen::Vector3d(-5, -5, -2);
        hi = Eigen::Vector3d(5, 5, 2);
    }
    return {lo, hi};
}

void HullView::Impl::setupVtk()
{
    host = new detail::VtkHost(q);
    stack->addWidget(host);
    renderer = vtkSmartPointer<vtkRenderer>::New();
    renderer->GradientBackgroundOn();
    renderer->SetBackground(0.70, 0.76, 0.84);  // bottom
    renderer->SetBackground2(0.93, 0.95, 0.98); // top
    host->renderWindow()->AddRenderer(renderer);

    waterSource = vtkSmartPointer<vtkPlaneSource>::New();
    vtkNew<vtkPolyDataMapper> wm;
    wm->SetInputConnection(waterSource->GetOutputPort());
    waterActor = vtkSmartPointer<vtkActor>::New();
    waterActor->SetMapper(wm);
    waterActor->GetProperty()->SetColor(0.25, 0.5, 0.85);
    waterActor->GetProperty()->SetOpacity(0.22);
    waterActor->GetProperty()->LightingOff();
    waterActor->PickableOff();
    renderer->AddActor(waterActor);

    auto makeMarker = [&](vtkSmartPointer<vtkSphereSource>& src, vtkSmartPointer<vtkActor>& act,
                          double r, double g, double b) {
        src = vtkSmartPointer<vtkSphereSource>::New();
        src->SetThetaResolution(24);
        src->SetPhiResolution(16);
        vtkNew<vtkPolyDataMapper> m;
        m->SetInputConnection(src->GetOutputPort());
        act = vtkSmartPointer<vtkActor>::New();
        act->SetMapper(m);
        act->GetProperty()->SetColor(r, g, b);
        act->PickableOff();
        renderer->AddActor(act);
    };
    makeMarker(pSource, pActor, 0.85, 0.1, 0.75); // P magenta
    makeMarker(qSource, qActor, 0.0, 0.75, 0.85); // Q cyan
    pqSource = vtkSmartPointer<vtkLineSource>::New();
    vtkNew<vtkPolyDataMapper> lm;
    lm->SetInputConnection(pqSource->GetOutputPort());
    pqActor = vtkSmartPointer<vtkActor>::New();
    pqActor->SetMapper(lm);
    pqActor->GetProperty()->SetColor(0.1, 0.1, 0.1);
    pqActor->GetProperty()->SetLineWidth(2.0);
    pqActor->PickableOff();
    renderer->AddActor(pqActor);
    auto makeLabel = [&](vtkSmartPointer<vtkBillboardTextActor3D>& l, const char* text) {
        l = vtkSmartPointer<vtkBillboardTextActor3D>::New();
        l->SetInput(text);
        l->GetTextProperty()->SetFontSize(14);
        l->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
        l->GetTextProperty()->SetBold(true);
        l->SetDisplayOffset(8, 8);
        l->PickableOff();
        renderer->AddActor(l);
    };
    makeLabel(pLabel, "P crane tip");
    makeLabel(qLabel, "Q lifting point");

    highlightActor = vtkSmartPointer<vtkActor>::New();
    highlightActor->GetProperty()->SetRepresentationToWireframe();
    highlightActor->GetProperty()->SetColor(1.0, 0.2, 0.0);
    highlightActor->GetProperty()->SetLineWidth(3.0);
    highlightActor->GetProperty()->LightingOff();
    highlightActor->PickableOff();
    highlightActor->VisibilityOff();
    renderer->AddActor(highlightActor);

    vtkNew<vtkAxesActor> axes;
    axes->SetTotalLength(1, 1, 1);
    axes->SetXAxisLabelText("x");
    axes->SetYAxisLabelText("y");
    axes->SetZAxisLabelText("z");
    triad = vtkSmartPointer<vtkOrientationMarkerWidget>::New();
    triad->SetOrientationMarker(axes);
    triad->SetInteractor(host->interactor());
    triad->SetDefaultRenderer(renderer);
    triad->SetViewport(0.0, 0.0, 0.2, 0.2);
    triad->SetEnabled(1);
    triad->InteractiveOff();

    picker = vtkSmartPointer<vtkCellPicker>::New();
    picker->SetTolerance(0.0005);
    host->onClick = [this](int x, int y) {
        const PanelPick p = pickDisplay(x, y);
        highlight(p);
        emit q->panelPicked(p);
    };
    updateWater();
    updatePoints();
    applyView();
}

void HullView::Impl::rebuildMeshes()
{
    if (!renderer) {
        updatePlaceholder();
        return;
    }
    for (auto& a : meshActors)
        renderer->RemoveActor(a);
    for (auto& a : normalActors)
        renderer->RemoveActor(a);
    meshActors.clear();
    normalActors.clear();
    pickMap.clear();
    highlightActor->VisibilityOff();

    for (std::size_t oi = 0; oi < objects.size(); ++oi) {
        const HullObject& o = objects[oi];
        for (bool lids : {false, true}) {
            ActorPanels map;
            map.object = static_cast<int>(oi);
            vtkSmartPointer<vtkPolyData> pd = makePolyData(o.mesh, lids, o.role, map.panels);
            if (map.panels.empty())
                continue;
            vtkNew<vtkPolyDataMapper> m;
            m->SetInputData(pd);
            auto actor = vtkSmartPointer<vtkActor>::New();
            actor->SetMapper(m);
            vtkProperty* prop = actor->GetProperty();
            prop->SetAmbient(0.3);
            prop->SetDiffuse(0.7);
            prop->SetSpecular(0.0);
            prop->SetEdgeColor(0.15, 0.15, 0.15);
            prop->SetEdgeVisibility(edges);
            if (lids) {
                prop->SetColor(kLidGrey[0], kLidGrey[1], kLidGrey[2]);
                prop->SetOpacity(0.35);
            } else {
                m->SetScalarModeToUseCellData();
                m->SetColorModeToDirectScalars();
                m->ScalarVisibilityOn();
            }
            renderer->AddActor(actor);
            pickMap.emplace_back(actor.Get(), std::move(map));
            meshActors.push_back(actor);
        }

        // Normals: one arrow per panel at its centroid, length ~ the typical panel size.
        if (o.mesh.nPanels() > 0) {
            auto pts = vtkSmartPointer<vtkPoints>::New();
            auto vec = vtkSmartPointer<vtkDoubleArray>::New();
            vec->SetNumberOfComponents(3);
            vec->SetName("normals");
            double size = 0;
            for (int p = 0; p < o.mesh.nPanels(); ++p) {
                const PanelGeometry& g = o.mesh.geometry(p);
                pts->InsertNextPoint(g.centroid.x(), g.centroid.y(), g.centroid.z());
                vec->InsertNextTuple3(g.normal.x(), g.normal.y(), g.normal.z());
                size += std::sqrt(std::max(0.0, g.area));
            }
            size /= o.mesh.nPanels();
            auto pd = vtkSmartPointer<vtkPolyData>::New();
            pd->SetPoints(pts);
            pd->GetPointData()->SetVectors(vec);
            vtkNew<vtkArrowSource> arrow;
            arrow->SetShaftResolution(6);
            arrow->SetTipResolution(8);
            vtkNew<vtkGlyph3D> glyph;
            glyph->SetSourceConnection(arrow->GetOutputPort());
            glyph->SetInputData(pd);
            glyph->SetVectorModeToUseVector();
            glyph->SetScaleModeToDataScalingOff();
            glyph->OrientOn();
            glyph->SetScaleFactor(std::max(1e-3, 0.8 * size));
            vtkNew<vtkPolyDataMapper> m;
            m->SetInputConnection(glyph->GetOutputPort());
            m->ScalarVisibilityOff();
            auto actor = vtkSmartPointer<vtkActor>::New();
            actor->SetMapper(m);
            actor->GetProperty()->SetColor(0.1, 0.2, 0.6);
            actor->PickableOff();
            actor->SetVisibility(normals);
            renderer->AddActor(actor);
            normalActors.push_back(actor);
        }
    }
    updateWater();
    updatePoints();
    if (!cameraFitted && !objects.empty()) {
        applyView();
        cameraFitted = true;
    } else {
        renderer->ResetCameraClippingRange();
    }
    requestRender();
}

void HullView::Impl::updateWater()
{
    if (!waterSource)
        return;
    const auto [lo, hi] = sceneBounds();
    const double m = 0.15 * std::max((hi - lo).head<2>().maxCoeff(), 1.0);
    waterSource->SetOrigin(lo.x() - m, lo.y() - m, 0.0);
    waterSource->SetPoint1(hi.x() + m, lo.y() - m, 0.0);
    waterSource->SetPoint2(lo.x() - m, hi.y() + m, 0.0);
    waterActor->SetVisibility(water);
}

void HullView::Impl::updatePoints()
{
    if (!pSource)
        return;
    const auto [lo, hi] = sceneBounds();
    const double r = std::max(0.05, 0.008 * (hi - lo).norm());
    auto place = [&](const std::optional<Eigen::Vector3d>& p, vtkSphereSource* s, vtkActor* a,
                     vtkBillboardTextActor3D* l) {
        a->SetVisibility(p.has_value());
        l->SetVisibility(p.has_value());
        if (p) {
            s->SetCenter(p->x(), p->y(), p->z());
            s->SetRadius(r);
            l->SetPosition(p->x(), p->y(), p->z());
        }
    };
    place(craneTip, pSource, pActor, pLabel);
    place(liftingPoint, qSource, qActor, qLabel);
    pqActor->SetVisibility(craneTip && liftingPoint);
    if (craneTip && liftingPoint) {
        pqSource->SetPoint1(craneTip->x(), craneTip->y(), craneTip->z());
        pqSource->SetPoint2(liftingPoint->x(), liftingPoint->y(), liftingPoint->z());
    }
}

void HullView::Impl::updatePlaceholder()
{
    if (!placeholder)
        return;
    int panels = 0;
    QStringList names;
    for (const HullObject& o : objects) {
        panels += o.mesh.nPanels();
        names << QStringLiteral("%1 (%2 panels: %3 wet, %4 dry, %5 lid)")
                     .arg(o.name)
                     .arg(o.mesh.nPanels())
                     .arg(o.mesh.count(PanelKind::WetHull))
                     .arg(o.mesh.count(PanelKind::DryHull))
                     .arg(o.mesh.count(PanelKind::Lid));
    }
    QString t = QStringLiteral("3D view unavailable on the '%1' platform (needs OpenGL 3.2).\n\n")
                    .arg(QGuiApplication::platformName());
    t += objects.empty() ? QStringLiteral("No hulls loaded.") : names.join('\n');
    placeholder->setText(t);
}

void HullView::Impl::applyView()
{
    if (!renderer)
        return;
    const auto [lo, hi] = sceneBounds();
    const Eigen::Vector3d c = 0.5 * (lo + hi);
    Eigen::Vector3d dir(1, -1, 0.8); // from ahead, starboard, above
    Eigen::Vector3d up(0, 0, 1);
    switch (view) {
    case StandardView::Bow: dir = {1, 0, 0}; break;
    case StandardView::Beam: dir = {0, -1, 0}; break;
    case StandardView::Plan:
        dir = {0, 0, 1};
        up = {1, 0, 0}; // bow up on the screen, like the polar plots
        break;
    case StandardView::Isometric: break;
    }
    vtkCamera* cam = renderer->GetActiveCamera();
    const double dist = std::max(1.0, (hi - lo).norm());
    const Eigen::Vector3d pos = c + dir.normalized() * dist * 2.0;
    cam->SetFocalPoint(c.x(), c.y(), c.z());
    cam->SetPosition(pos.x(), pos.y(), pos.z());
    cam->SetViewUp(up.x(), up.y(), up.z());
    cam->ParallelProjectionOff();
    renderer->ResetCamera(lo.x(), hi.x(), lo.y(), hi.y(), lo.z(), hi.z());
    renderer->ResetCameraClippingRange();
}

PanelPick HullView::Impl::pickDisplay(int x, int y)
{
    PanelPick pick;
    if (!renderer || !picker)
        return pick;
    if (!picker->Pick(x, y, 0.0, renderer))
        return pick;
    vtkActor* actor = picker->GetActor();
    const vtkIdType cell = picker->GetCellId();
    for (const auto& [a, map] : pickMap) {
        if (a != actor || cell < 0 || cell >= static_cast<vtkIdType>(map.panels.size()))
            continue;
        const HullObject& o = objects[static_cast<std::size_t>(map.object)];
        pick.object = map.object;
        pick.panel = map.panels[static_cast<std::size_t>(cell)];
        pick.objectName = o.name;
        pick.kind = o.mesh.panel(pick.panel).kind;
        const PanelGeometry& g = o.mesh.geometry(pick.panel);
        pick.area = g.area;
        pick.normal = g.normal;
        pick.centroid = g.centroid;
        const auto w = o.warnings.find(pick.panel);
        if (w != o.warnings.end())
            pick.warning = w->second;
    }
    return pick;
}

void HullView::Impl::highlight(const PanelPick& p)
{
    if (!highlightActor)
        return;
    if (!p.valid()) {
        highlightActor->VisibilityOff();
        requestRender();
        return;
    }
    const PanelMesh& mesh = objects[static_cast<std::size_t>(p.object)].mesh;
    auto pts = vtkSmartPointer<vtkPoints>::New();
    auto cells = vtkSmartPointer<vtkCellArray>::New();
    const std::vector<Eigen::Vector3d> c = mesh.corners(p.panel);
    vtkIdType ids[4];
    for (std::size_t k = 0; k < c.size(); ++k)
        ids[k] = pts->InsertNextPoint(c[k].x(), c[k].y(), c[k].z());
    cells->InsertNextCell(static_cast<vtkIdType>(c.size()), ids);
    auto pd = vtkSmartPointer<vtkPolyData>::New();
    pd->SetPoints(pts);
    pd->SetPolys(cells);
    vtkNew<vtkPolyDataMapper> m;
    m->SetInputData(pd);
    highlightActor->SetMapper(m);
    highlightActor->VisibilityOn();
    requestRender();
}

QString HullView::vtkVersion()
{
    return QString::fromLatin1(::vtkVersion::GetVTKVersion());
}

bool HullView::platformSupportsGL()
{
    if (std::getenv("DAVIT_NO_GL"))
        return false;
    const QString p = QGuiApplication::platformName();
    if (p == QLatin1String("offscreen") || p == QLatin1String("minimal") ||
        p == QLatin1String("vnc") || p.isEmpty())
        return false;
    static const bool ok = [] {
        QOpenGLContext ctx;
        if (!ctx.create())
            return false;
        const QSurfaceFormat f = ctx.format();
        return f.renderableType() == QSurfaceFormat::OpenGL &&
               f.majorVersion() * 10 + f.minorVersion() >= 32;
    }();
    return ok;
}

HullView::HullView(QWidget* parent) : QWidget(parent), d(std::make_unique<Impl>())
{
    d->q = this;
    d->stack = new QStackedLayout(this);
    d->stack->setContentsMargins(0, 0, 0, 0);
    if (platformSupportsGL()) {
        d->setupVtk();
    } else {
        d->placeholder = new QLabel(this);
        d->placeholder->setAlignment(Qt::AlignCenter);
        d->placeholder->setWordWrap(true);
        d->placeholder->setObjectName(QStringLiteral("hullViewPlaceholder"));
        d->placeholder->setStyleSheet(
            QStringLiteral("background: #c8d2de; color: #223; padding: 12px;"));
        d->stack->addWidget(d->placeholder);
        d->updatePlaceholder();
    }
    d->error = new QLabel(this);
    d->error->setObjectName(QStringLiteral("hullViewError"));
    d->error->setStyleSheet(QStringLiteral(
        "background: rgba(190, 20, 20, 220); color: white; padding: 6px; font-weight: bold;"));
    d->error->setWordWrap(true);
    d->error->hide();
    d->error->move(8, 8);
    d->error->raise();
    d->warning = new QLabel(this);
    d->warning->setObjectName(QStringLiteral("hullViewWarning"));
    d->warning->setStyleSheet(
        QStringLiteral("background: rgba(255, 170, 40, 220); color: black; padding: 6px;"));
    d->warning->setWordWrap(true);
    d->warning->hide();
    d->warning->raise();
}

HullView::~HullView()
{
    if (d->triad) {
        d->triad->SetEnabled(0);
        d->triad->SetInteractor(nullptr);
    }
}

bool HullView::hasGL() const
{
    return d->host != nullptr;
}

void HullView::setObjects(std::vector<HullObject> objects)
{
    d->objects = std::move(objects);
    d->rebuildMeshes();
}

const std::vector<HullObject>& HullView::objects() const
{
    return d->objects;
}

void HullView::setPoints(std::optional<Eigen::Vector3d> craneTip,
                         std::optional<Eigen::Vector3d> liftingPoint)
{
    d->craneTip = craneTip;
    d->liftingPoint = liftingPoint;
    d->updatePoints();
    d->requestRender();
}

void HullView::setShowEdges(bool on)
{
    d->edges = on;
    for (auto& a : d->meshActors)
        a->GetProperty()->SetEdgeVisibility(on);
    d->requestRender();
}

void HullView::setShowNormals(bool on)
{
    d->normals = on;
    for (auto& a : d->normalActors)
        a->SetVisibility(on);
    d->requestRender();
}

void HullView::setShowWaterplane(bool on)
{
    d->water = on;
    d->updateWater();
    d->requestRender();
}

bool HullView::showEdges() const
{
    return d->edges;
}
bool HullView::showNormals() const
{
    return d->normals;
}
bool HullView::showWaterplane() const
{
    return d->water;
}

void HullView::setErrorText(const QString& text)
{
    d->error->setText(text);
    d->error->setVisible(!text.isEmpty());
    d->error->setMaximumWidth(std::max(200, width() - 16));
    d->error->adjustSize();
    d->error->raise();
}

QString HullView::errorText() const
{
    return d->error->text();
}

void HullView::setWarningText(const QString& text)
{
    d->warning->setText(text);
    d->warning->setVisible(!text.isEmpty());
    d->warning->setMaximumWidth(std::max(200, width() - 16));
    d->warning->adjustSize();
    // Along the bottom edge, clear of the error text at the top.
    d->warning->move(8, std::max(8, height() - d->warning->height() - 8));
    d->warning->raise();
}

QString HullView::warningText() const
{
    return d->warning->text();
}

void HullView::setStandardView(StandardView view)
{
    d->view = view;
    d->applyView();
    d->requestRender();
}

void HullView::fitCamera()
{
    if (d->renderer) {
        const auto [lo, hi] = d->sceneBounds();
        d->renderer->ResetCamera(lo.x(), hi.x(), lo.y(), hi.y(), lo.z(), hi.z());
        d->renderer->ResetCameraClippingRange();
    }
    d->requestRender();
}

PanelPick HullView::pickAt(const QPoint& pos)
{
    if (!d->host)
        return {};
    const double dpr = d->host->devicePixelRatioF();
    const QPoint local = d->host->mapFrom(this, pos);
    const int x = static_cast<int>(std::lround(local.x() * dpr));
    const int y = static_cast<int>(std::lround((d->host->height() - 1 - local.y()) * dpr));
    return d->pickDisplay(x, y);
}

QImage HullView::renderImage()
{
    if (d->host) {
        QImage img = d->host->grabFramebuffer();
        for (QLabel* label : {d->error, d->warning})
            if (label->isVisible()) {
                QPainter p(&img);
                label->render(&p, label->pos());
            }
        return img;
    }
    return grab().toImage();
}

QString HullView::sceneSummary() const
{
    int panels = 0;
    for (const HullObject& o : d->objects)
        panels += o.mesh.nPanels();
    return QStringLiteral("%1 objects, %2 panels%3")
        .arg(d->objects.size())
        .arg(panels)
        .arg(d->host ? QString() : QStringLiteral(" (no 3D on this platform)"));
}

} // namespace davit::ui
