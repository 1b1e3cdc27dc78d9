#include "study/setup.h"

#include "base/error.h"
#include "base/log.h"
#include "base/units.h"
#include "hydro/bem/placement.h"
#include "mesh/stability.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace davit {

namespace {

std::string fmt(double v)
{
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.3g", v);
    return buf;
}

Eigen::Matrix3d rotZ(double yaw)
{
    return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()).matrix();
}

HydroBody makeBody(const StudyVessel& v, const Eigen::Vector3d& position, double yaw, bool lids)
{
    HydroBody b;
    b.name = v.vessel.name;
    b.mesh = lids ? v.prepared.bem : v.prepared.bem.select({PanelKind::WetHull});
    b.position = position;
    b.yaw = yaw;
    return b;
}

/// The middle of the gap at station x: half-way between the ship's side and the boat's facing
/// side; the boat's reference station when its waterline does not reach x.
Eigen::Vector3d gapPoint(const bem::WaterlinePlan& ship, const bem::WaterlinePlan& boat, double x,
                         double xBoat, bool starboard)
{
    for (double station : {x, xBoat}) {
        const auto s = ship.sideAt(station, starboard);
        const auto b = boat.sideAt(station, !starboard);
        if (s && b)
            return {station, 0.5 * (*s + *b), 0.0};
    }
    throw InputError("the gap between ship and boat has no station where both waterlines exist",
                     "boat at x = " + fmt(xBoat) + " m", "the boat beside the ship",
                     "reduce placement.longitudinal_offset_m");
}

/// The vessel of the study's `key` ("ship" or "boat"): the override when given, else its file,
/// prepared, and under StabilityRule::Require checked for static stability (docs/cli.md). Errors
/// name the study file and the key before the vessel's own message (FileError stays a
/// FileError). Its warnings are not logged here (prepareStudy logs all of them once).
StudyVessel studyVessel(const Study& study, const char* key, const std::optional<Vessel>& given,
                        StabilityRule stability)
{
    const std::string file = study.file.empty() ? "the study" : study.file.string();
    const std::string where = std::string("key '") + key + "': ";
    try {
        StudyVessel v;
        v.vessel =
            given ? *given : readVessel(key == std::string("ship") ? study.ship : study.boat);
        v.prepared = prepareVessel(v.vessel, study.rho, study.g);
        if (stability == StabilityRule::Require)
            checkStaticStability(v.vessel, v.prepared);
        return v;
    } catch (const FileError& e) {
        throw FileError(file, 0, where + e.what());
    } catch (const InputError& e) {
        throw InputError(file + ": " + where + e.what());
    }
}

} // namespace

PanelMesh StudyVessel::display() const
{
    PanelMesh m = prepared.bem;
    m.append(prepared.dry);
    m.name = vessel.name;
    return m;
}

StudyVessel prepareStudyVessel(Vessel vessel, double rho, double g)
{
    StudyVessel v;
    v.vessel = std::move(vessel);
    v.prepared = prepareVessel(v.vessel, rho, g);
    for (const auto& w : v.prepared.warnings) // each names its vessel
        logWarning(w);
    return v;
}

StudyVessel loadStudyVessel(const std::filesystem::path& file, double rho, double g)
{
    return prepareStudyVessel(readVessel(file), rho, g);
}

double craneX(const CraneSpec& crane, const Vessel& ship)
{
    return crane.pedestal ? crane.pedestal->x() : ship.point("crane_tip").x();
}

CranePlacement placeCrane(const CraneSpec& crane, BoatSide side,
                          const Eigen::Vector3d& liftingPointStudy, const Vessel& ship)
{
    CranePlacement c;
    c.liftingPoint = liftingPointStudy;
    const bool starboard = side == BoatSide::Starboard;
    const char* sideName = starboard ? "starboard" : "port";
    c.sideServed = crane.serves(side);
    if (!c.sideServed)
        c.warnings.push_back(std::string("the crane does not serve the ") + sideName +
                             " side (crane.sides): the tip is placed as if it did; add \"" +
                             sideName + "\" to crane.sides or move the boat");
    const double height = crane.tipHeight ? *crane.tipHeight : ship.point("crane_tip").z();
    const Eigen::Vector2d q = liftingPointStudy.head<2>();
    if (crane.pinnedTip) {
        c.pinned = true;
        c.tip = *crane.pinnedTip;
    } else {
        Eigen::Vector2d tip = q;
        if (crane.pedestal) {
            const Eigen::Vector3d axis(crane.pedestal->x(),
                                       (starboard ? -1.0 : 1.0) * std::abs(crane.pedestal->y()),
                                       crane.pedestal->z());
            c.pedestal = axis;
            const Eigen::Vector2d d = q - axis.head<2>();
            c.reachNeeded = d.norm();
            const double r = std::clamp(c.reachNeeded, crane.outreachMin, crane.outreachMax);
            c.withinReach = r == c.reachNeeded;
            if (!c.withinReach) {
                // Nearest reachable point on the line from the axis towards Q (outboard when Q
                // is on the axis itself).
                const Eigen::Vector2d u = c.reachNeeded > 1e-12
                                              ? Eigen::Vector2d(d / c.reachNeeded)
                                              : Eigen::Vector2d(0.0, starboard ? -1.0 : 1.0);
                tip = axis.head<2>() + r * u;
            }
        }
        c.tip = Eigen::Vector3d(tip.x(), tip.y(), height);
    }
    c.horizontalOffset = (c.tip.head<2>() - q).norm();
    if (!c.withinReach)
        c.warnings.push_back(
            "the lifting point is " + fmt(c.reachNeeded) + " m from the crane's slewing axis, " +
            "outside its outreach " + fmt(crane.outreachMin) + " .. " + fmt(crane.outreachMax) +
            " m: the crane tip is placed at the nearest reach, " + fmt(c.horizontalOffset) +
            " m from over the lifting point; change the gap, the offset or crane.outreach_m");
    if (c.pinned && c.horizontalOffset > 0.05)
        c.warnings.push_back("the pinned crane tip (crane.tip_m) is " + fmt(c.horizontalOffset) +
                             " m from over the lifting point: the hook is not over the boat; "
                             "remove crane.tip_m to put the tip over the boat");
    return c;
}

double linearRollLimit(const StudyVessel& v, std::string* warning)
{
    const double inf = std::numeric_limits<double>::infinity();
    const auto fail = [&](const std::string& why) {
        if (warning)
            *warning =
                v.vessel.name + ": no linear-roll limit for the large_roll flag (" + why + ")";
        return inf;
    };
    PanelMesh hull = v.prepared.bem.select({PanelKind::WetHull});
    hull.append(v.prepared.dry);
    if (v.prepared.dry.nPanels() == 0)
        return fail("the hull has no dry part above the waterline");
    try {
        const GzCurve c = computeGzCurve(hull, v.vessel.centreOfGravity,
                                         symmetricHeelAngles(degToRad(40.0), degToRad(1.0)));
        if (!c.warnings.empty())
            return fail(c.warnings.front());
        const double gm = c.uprightSlope;
        if (!(gm > 0.0))
            return fail("GM = " + fmt(gm) + " m");
        double limit = inf;
        for (std::size_t k = 0; k < c.heel.size(); ++k) {
            const double phi = c.heel[k], linear = gm * phi;
            if (phi != 0.0 && std::abs(c.gz[k] - linear) > 0.1 * std::abs(linear))
                limit = std::min(limit, std::abs(phi));
        }
        return limit;
    } catch (const Error& e) {
        return fail(e.what());
    }
}

CellFlagInputs cellFlagInputs(const StudySetup& s, std::vector<std::string>& warnings)
{
    CellFlagInputs in;
    for (double u : s.study.speeds) {
        const auto froude = [&](const Vessel& v) {
            return v.particulars.lpp > 0.0 ? u / std::sqrt(s.study.g * v.particulars.lpp) : 0.0;
        };
        in.shipFroude.push_back(froude(s.ship.vessel));
        in.boatFroude.push_back(froude(s.boat.vessel));
    }
    std::string w;
    in.shipRollLimit = linearRollLimit(s.ship, &w);
    if (!w.empty())
        warnings.push_back(w);
    w.clear();
    in.boatRollLimit = linearRollLimit(s.boat, &w);
    if (!w.empty())
        warnings.push_back(w);
    return in;
}

const char* toString(HydroProblem p)
{
    switch (p) {
    case HydroProblem::Pair: return "pair";
    case HydroProblem::ShipAlone: return "ship alone";
    case HydroProblem::BoatAlone: return "boat alone";
    }
    return "?";
}

std::vector<double> hydroFrequencyGrid(const Study& s)
{
    // Uniform grid k·Δω up to the larger of the highest encounter frequency and the highest
    // wave frequency; the motion module interpolates A, B at ω_e and F at ω on it.
    const double step = s.hydro.omegaEStep;
    const double top = std::max(s.hydro.omegaEMax, s.omegas.back());
    std::vector<double> w;
    const int n = static_cast<int>(std::ceil(top / step - 1e-9));
    for (int k = 1; k <= n; ++k)
        w.push_back(std::round(k * step * 1e9) / 1e9);
    return w;
}

std::vector<HydroBody> StudySetup::bodies(HydroProblem problem) const
{
    const bool lids = study.hydro.lids;
    switch (problem) {
    case HydroProblem::Pair:
        return {makeBody(ship, Eigen::Vector3d::Zero(), 0.0, lids),
                makeBody(boat, boatPosition, boatYaw, lids)};
    case HydroProblem::ShipAlone: return {makeBody(ship, Eigen::Vector3d::Zero(), 0.0, lids)};
    case HydroProblem::BoatAlone: return {makeBody(boat, boatPosition, boatYaw, lids)};
    }
    return {};
}

HydroOptions StudySetup::hydroOptions(HydroProblem problem) const
{
    HydroOptions o;
    o.omegas = hydroOmegas;
    o.headings = study.headings;
    o.rho = study.rho;
    o.g = study.g;
    o.depth = study.depth;
    o.useLids = study.hydro.lids;
    o.useSymmetry = true;
    o.computeLimits = true;
    o.gapDamping = problem == HydroProblem::Pair ? study.hydro.gapDamping : 0.0;
    if (problem == HydroProblem::Pair)
        o.fieldPoints = {gapSurfacePoint};
    else if (problem == HydroProblem::ShipAlone)
        o.fieldPoints = {surfacePointBelowP};
    if (scattering)
        useScatteringPlan(o, scattering);
    return o;
}

StudySetup prepareStudy(const Study& study, StabilityRule stability, const VesselOverrides& vessels)
{
    study.validate();
    StudySetup s;
    s.study = study;
    s.ship = studyVessel(study, "ship", vessels.ship, stability);
    s.boat = studyVessel(study, "boat", vessels.boat, stability);
    for (const StudyVessel* v : {&s.ship, &s.boat}) // each names its vessel
        s.warnings.insert(s.warnings.end(), v->prepared.warnings.begin(),
                          v->prepared.warnings.end());
    s.liftingPoint = s.boat.vessel.point("lifting_point");

    const bool starboard = study.placement.side == BoatSide::Starboard;
    s.boatYaw = study.placement.yaw;
    const double xBoat = craneX(study.crane, s.ship.vessel) + study.placement.longitudinalOffset;
    s.boatPosition = bem::placeAlongside(s.ship.prepared.bem, s.boat.prepared.bem, starboard,
                                         study.placement.gap, xBoat, s.boatYaw);
    const Eigen::Vector3d q = rotZ(s.boatYaw) * s.liftingPoint + s.boatPosition;
    s.crane = placeCrane(study.crane, study.placement.side, q, s.ship.vessel);
    s.craneTip = s.crane.tip;
    for (const auto& w : s.crane.warnings)
        s.warnings.push_back(w);

    const bem::WaterlinePlan shipWl(s.ship.prepared.bem);
    const bem::WaterlinePlan boatWl(s.boat.prepared.bem, s.boatYaw, s.boatPosition.head<2>());
    const Eigen::Vector2d below = s.craneTip.head<2>();
    if (shipWl.contains(below))
        throw InputError("the point below the crane tip lies inside the ship's own waterplane",
                         "P = (" + fmt(below.x()) + ", " + fmt(below.y()) + ") m",
                         "outboard of the ship's side",
                         "check crane.outreach_m and crane.tip_m (the tip must be over the water)");
    s.surfacePointBelowP = Eigen::Vector3d(below.x(), below.y(), 0.0);
    s.gapSurfacePoint = gapPoint(shipWl, boatWl, q.x(), s.boatPosition.x(), starboard);

    s.hydroOmegas = hydroFrequencyGrid(study);
    s.scattering = std::make_shared<const ScatteringPlan>(planScattering(
        s.hydroOmegas, study.headings, study.omegas,
        *std::max_element(study.speeds.begin(), study.speeds.end()), study.g, 0.0, study.depth));
    // Overlap and gap checks of the solver (names both bodies on overlap).
    std::vector<bem::PlacedHull> placed;
    for (const HydroBody& b : s.bodies(HydroProblem::Pair)) {
        bem::PlacedHull h;
        h.name = b.name;
        h.wetHull = b.mesh.select({PanelKind::WetHull});
        h.wetHull.transform(rotZ(b.yaw), b.position);
        placed.push_back(std::move(h));
    }
    for (const auto& w : bem::checkPlacement(placed))
        s.warnings.push_back(w);
    for (const auto& w : s.warnings)
        logWarning(w);
    return s;
}

} // namespace davit
