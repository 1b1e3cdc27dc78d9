#include "study_scene.h"

#include "base/error.h"
#include "base/paths.h"
#include "base/units.h"

#include "ops/lar_statistics.h"
#include "study/pipeline.h"

#include <Eigen/Geometry>

#include <cmath>

namespace davit::ui {

namespace {

/// A flat rectangular plate (two-sided display), centre c, half-extents along unit vectors u, v.
PanelMesh plate(const Eigen::Vector3d& c, const Eigen::Vector3d& u, const Eigen::Vector3d& v)
{
    std::vector<Eigen::Vector3d> pts = {c - u - v, c + u - v, c + u + v, c - u + v};
    Panel p;
    p.vertices = {0, 1, 2, 3};
    return PanelMesh(pts, {p});
}

/// A disc of diameter d in the y-z plane at c (propeller), 16 triangles.
PanelMesh disc(const Eigen::Vector3d& c, double d)
{
    std::vector<Eigen::Vector3d> pts = {c};
    std::vector<Panel> panels;
    const int n = 16;
    for (int k = 0; k < n; ++k) {
        const double a = 2 * kPi * k / n;
        pts.push_back(c + Eigen::Vector3d(0, 0.5 * d * std::cos(a), 0.5 * d * std::sin(a)));
    }
    for (int k = 0; k < n; ++k) {
        Panel p;
        p.vertices = {0, 1 + k, 1 + (k + 1) % n, -1};
        panels.push_back(p);
    }
    return PanelMesh(pts, panels);
}

/// Display geometry of a vessel's appendages (coefficient models, so drawn as plates of their
/// area and span at their centre of pressure; body axes before trim/heel).
void appendageObjects(const Vessel& v, const QString& owner, const Eigen::Matrix3d& R,
                      const Eigen::Vector3d& t, std::vector<HullObject>& out)
{
    PanelMesh fins, props;
    auto foil = [&](const Foil& f, bool vertical) {
        const double span = std::max(0.05, f.span);
        const double chord = std::max(0.05, f.area / span);
        const Eigen::Vector3d u(0.5 * chord, 0, 0);
        const Eigen::Vector3d dir =
            vertical ? Eigen::Vector3d(0, 0, 1)
                     : Eigen::Vector3d(0, std::cos(f.dihedral), std::sin(f.dihedral));
        fins.append(plate(f.position, u, 0.5 * span * dir));
    };
    if (v.appendages.skeg)
        foil(*v.appendages.skeg, true);
    for (const Foil& f : v.appendages.rudders)
        foil(f, true);
    for (const Foil& f : v.appendages.fins)
        foil(f, false);
    for (const BilgeKeel& k : v.appendages.bilgeKeels) {
        // Starboard keel at `position`, radial at 45° down-outboard; port keel mirrored.
        const Eigen::Vector3d u(0.5 * k.length, 0, 0);
        const Eigen::Vector3d w = 0.5 * k.breadth * Eigen::Vector3d(0, -1, -1).normalized();
        fins.append(plate(k.position, u, w));
        Eigen::Vector3d pm = k.position;
        pm.y() = -pm.y();
        fins.append(plate(pm, u, Eigen::Vector3d(0, -w.y(), w.z())));
    }
    for (const Propeller& p : v.appendages.propellers)
        props.append(disc(p.position, p.diameter));
    if (fins.nPanels() > 0) {
        fins.transform(R, t);
        out.push_back({owner + QStringLiteral(" appendages"), fins, HullRole::Appendage, {}});
    }
    if (props.nPanels() > 0) {
        props.transform(R, t);
        out.push_back({owner + QStringLiteral(" propellers"), props, HullRole::Propeller, {}});
    }
}

} // namespace

SceneData buildScene(const Study& study, const VesselOverrides& vessels, Feedback& feedback)
{
    SceneData scene;
    try {
        feedback.stage("loading vessels and hulls");
        // An unstable vessel is shown with its warning, so that it can be corrected; Run refuses
        // it.
        const StudySetup setup = prepareStudy(study, StabilityRule::Report, vessels);
        feedback.checkCancelled();
        feedback.progress(0.8);
        const Eigen::Matrix3d Rb =
            Eigen::AngleAxisd(setup.boatYaw, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        HullObject ship{QString::fromStdString(
                            setup.ship.vessel.name.empty() ? "ship" : setup.ship.vessel.name),
                        setup.ship.display(),
                        HullRole::Hull,
                        {}};
        HullObject boat{QString::fromStdString(
                            setup.boat.vessel.name.empty() ? "boat" : setup.boat.vessel.name),
                        setup.boat.display(),
                        HullRole::Hull,
                        {}};
        boat.mesh.transform(Rb, setup.boatPosition);
        const QString shipName = ship.name, boatName = boat.name;
        scene.objects.push_back(std::move(ship));
        scene.objects.push_back(std::move(boat));
        appendageObjects(setup.ship.vessel, shipName, Eigen::Matrix3d::Identity(),
                         Eigen::Vector3d::Zero(), scene.objects);
        appendageObjects(setup.boat.vessel, boatName, Rb, setup.boatPosition, scene.objects);
        scene.craneTip = setup.craneTip;
        scene.liftingPoint = Rb * setup.liftingPoint + setup.boatPosition;
        for (const std::string& w : setup.warnings)
            scene.warnings << QString::fromStdString(w);
        for (const std::string& w : setup.crane.warnings)
            scene.craneWarnings << QString::fromStdString(w);
        feedback.progress(1.0);
    } catch (const CancelledError&) {
        throw;
    } catch (const std::exception& e) {
        scene.error = QString::fromUtf8(e.what());
    }
    return scene;
}

CellCurves cellCurves(const StudyResults& results, int parameter, int speed, int heading)
{
    CellCurves c;
    const LarTransferFunctions& tf = results.transfer;
    if (parameter < 0 || parameter >= kLarParameterCount || speed < 0 || speed >= tf.nSpeeds() ||
        heading < 0 || heading >= tf.nHeadings())
        return c;
    const auto p = static_cast<LarParameter>(parameter);
    const LarParameterInfo& info = larParameterInfo(p);
    c.unit = QString::fromLatin1(info.siUnit);
    c.omega = tf.omegas;
    for (int k = 0; k < tf.nOmegas(); ++k) {
        c.raoAlone.push_back(std::abs(tf.at(Configuration::Alone, p, speed, heading, k)));
        c.raoInteraction.push_back(
            std::abs(tf.at(Configuration::Interaction, p, speed, heading, k)));
    }
    // The sea of the run, with its directional spreading (the pipeline's own
    // studySeaCondition): the spectrum integrates to the cell's RMS² exactly as the polar
    // grid's statistic. (It cannot fail for the study the results came from; should it, no
    // spectrum is drawn.)
    SeaCondition sea;
    try {
        sea = studySeaCondition(results.setup.study);
    } catch (const std::exception&) {
        return c;
    }
    c.spectrumAlone = larResponseSpectrum(tf, sea, Configuration::Alone, p, speed, heading);
    c.spectrumInteraction =
        larResponseSpectrum(tf, sea, Configuration::Interaction, p, speed, heading);
    c.title = QStringLiteral("%1 at %2 kn, μ %3°")
                  .arg(QString::fromLatin1(info.label))
                  .arg(msToKnots(tf.speeds[static_cast<std::size_t>(speed)]), 0, 'g', 3)
                  .arg(radToDeg(tf.headings[static_cast<std::size_t>(heading)]), 0, 'f', 0);
    return c;
}

} // namespace davit::ui
