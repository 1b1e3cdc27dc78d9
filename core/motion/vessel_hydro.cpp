#include "motion/vessel_hydro.h"

#include "base/error.h"
#include "base/text.h"
#include "mesh/lid.h"
#include "mesh/mesh_io.h"
#include "mesh/waterline.h"
#include "motion/vessel_model.h"

#include <cmath>
#include <cstdio>

namespace davit {

namespace {

std::string metres(double v)
{
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.3f m", v);
    return buf;
}

/// "vessel 'x' is statically unstable in roll (KG = ..., KM_T = ...; C44 = ...)"; with the
/// metacentric heights when `withGm`.
std::string stabilityText(const Vessel& v, const StaticStability& s, bool withGm)
{
    const char* axes = !(s.c44 > 0.0) && !(s.c55 > 0.0) ? "roll and pitch"
                       : !(s.c44 > 0.0)                 ? "roll"
                                                        : "pitch";
    char gm[100] = "";
    if (withGm)
        std::snprintf(gm, sizeof gm, "GM_T = %.3f m, GM_L = %.3f m, ", s.gmT, s.gmL);
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "vessel '%s' is statically unstable in %s (%sKG = %.3f m, KM_T = %.3f m, "
                  "KM_L = %.3f m above the keel; total restoring C44 = %.4g N m/rad, "
                  "C55 = %.4g N m/rad)",
                  v.name.c_str(), axes, gm, s.kg, s.kmT, s.kmL, s.c44, s.c55);
    return buf;
}

/// Reads a mesh the vessel names (key 'hull' or 'lid'); an error names the vessel and the key
/// before the reader's own "file:line: problem".
PanelMesh readVesselMesh(const Vessel& v, const std::filesystem::path& path, const char* key)
{
    try {
        return readMesh(path);
    } catch (const InputError& e) {
        throw InputError("vessel '" + v.name + "': key '" + key + "': " + e.problem(), e.value(),
                         e.limit(), e.fix());
    }
}

} // namespace

PreparedVessel prepareVessel(const Vessel& v, double rho, double g)
{
    PreparedVessel p;
    p.rho = rho;
    p.g = g;
    const Eigen::Vector3d toReference(-v.referencePoint.x(), -v.referencePoint.y(), 0.0);
    PanelMesh hull = readVesselMesh(v, v.hullPath(), "hull");
    hull.transform(Eigen::Matrix3d::Identity(), toReference);
    const auto [lo, hi] = hull.bounds();
    if (!(v.draft <= hi.z() - lo.z()))
        throw InputError("vessel '" + v.name + "': key 'draft' is larger than the hull '" +
                             v.hullPath().string() + "' is high",
                         metres(v.draft), "<= " + metres(hi.z() - lo.z()) + " (keel to top)",
                         "give the depth of the waterline above the keel");
    HullPosition pos;
    pos.draft = v.draft;
    pos.trimRad = v.trim;
    pos.heelRad = v.heel;
    BemBodyOptions options;
    options.hullName = v.hullPath().string();
    PanelMesh lid;
    if (!v.lidFile.empty()) {
        lid = readVesselMesh(v, v.lidPath(), "lid");
        lid.transform(Eigen::Matrix3d::Identity(), toReference);
        options.lid = &lid;
        options.lidName = v.lidPath().string();
    }
    BemBody body;
    try {
        body = prepareBodyForBem(hull, pos, options);
    } catch (const FileError&) {
        throw;
    } catch (const InputError& e) { // name the vessel whose hull it is
        throw InputError("vessel '" + v.name + "': " + e.problem(), e.value(), e.limit(), e.fix());
    }
    p.bem = std::move(body.mesh);
    p.dry = std::move(body.dry);
    p.lidSource = body.lidSource;
    p.notes = body.notes;
    p.warnings = body.warnings;
    p.hydrostatics = computeHydrostatics(p.bem);
    MassProperties none; // zero mass: buoyancy part only
    p.buoyancy = hydrostaticStiffness(p.hydrostatics, none, rho, g);

    const double displacement = rho * p.hydrostatics.volume;
    char buf[300];
    if (std::abs(displacement - v.mass) > 0.01 * v.mass) {
        std::snprintf(buf, sizeof buf,
                      "%s: displacement at draft %.3f m is %.6g kg but the mass is %.6g kg "
                      "(%.1f %%): the vessel is not floating at this draft",
                      v.name.c_str(), v.draft, displacement, v.mass,
                      100.0 * (displacement - v.mass) / v.mass);
        p.warnings.emplace_back(buf);
    }
    const Eigen::Vector3d gw = v.bodyToWater() * v.centreOfGravity;
    const Eigen::Vector3d& b = p.hydrostatics.centreOfBuoyancy;
    const double lpp = v.particulars.lpp > 0.0 ? v.particulars.lpp : 1.0;
    if (std::hypot(gw.x() - b.x(), gw.y() - b.y()) > 0.005 * lpp) {
        std::snprintf(buf, sizeof buf,
                      "%s: centre of gravity (%.3f, %.3f) and of buoyancy (%.3f, %.3f) m are "
                      "not on one vertical: the vessel is not in equilibrium at this trim/heel",
                      v.name.c_str(), gw.x(), gw.y(), b.x(), b.y());
        p.warnings.emplace_back(buf);
    }
    const StaticStability st = staticStability(v, p);
    if (!st.stable())
        p.warnings.push_back(stabilityText(v, st, true) +
                             ": studies and `motions` refuse it until the centre of gravity is "
                             "lowered below the metacentre");
    return p;
}

StaticStability staticStability(const Vessel& v, const PreparedVessel& p)
{
    StaticStability s;
    const Hydrostatics& h = p.hydrostatics;
    const double zG = vesselMassProperties(v).cog.z();
    s.kg = zG + v.draft;
    s.kmT = h.centreOfBuoyancy.z() + h.bmT + v.draft;
    s.kmL = h.centreOfBuoyancy.z() + h.bmL + v.draft;
    s.gmT = metacentricHeightT(h, zG);
    s.gmL = metacentricHeightL(h, zG);
    const Matrix6d c = vesselRestoring(v, p.buoyancy, p.g > 0.0 ? p.g : 9.80665);
    s.c44 = c(3, 3);
    s.c55 = c(4, 4);
    return s;
}

void checkStaticStability(const Vessel& v, const PreparedVessel& p)
{
    const StaticStability s = staticStability(v, p);
    if (s.stable())
        return;
    const bool roll = !(s.c44 > 0.0);
    const double zMax = (roll ? s.kmT : std::min(s.kmT, s.kmL)) - v.draft;
    char limit[120], fix[300];
    std::snprintf(limit, sizeof limit, "GM_T > 0 and GM_L > 0 (C44 > 0, C55 > 0)");
    std::snprintf(fix, sizeof fix,
                  "lower centre_of_gravity z (now %.3f m) well below %.3f m above the waterline "
                  "(the metacentre), or check the draft, the hull and external_stiffness",
                  vesselMassProperties(v).cog.z(), zMax);
    throw InputError(stabilityText(v, s, false),
                     "GM_T = " + metres(s.gmT) + ", GM_L = " + metres(s.gmL), limit, fix);
}

std::vector<double> naturalPeriodOmegas(const Vessel& vessel, const PreparedVessel& prepared,
                                        double g, int count)
{
    DAVIT_REQUIRE(count >= 2, "need at least 2 frequencies", std::to_string(count));
    const Matrix6d m = vesselMassMatrix(vessel);
    const Matrix6d c = vesselRestoring(vessel, prepared.buoyancy, g);
    double lo = 1e300, hi = 0.0;
    for (int i : {2, 3, 4}) {
        // Free surge/sway/yaw do not change the dry estimate's order of magnitude.
        if (c(i, i) > 0.0 && m(i, i) > 0.0) {
            const double w = std::sqrt(c(i, i) / m(i, i));
            lo = std::min(lo, w);
            hi = std::max(hi, w);
        }
    }
    DAVIT_REQUIRE(hi > 0.0,
                  "vessel '" + vessel.name + "' has no positive restoring in heave, roll or pitch",
                  {}, {}, "check the draft, the hull and the centre of gravity");
    std::vector<double> out;
    const double a = 0.35 * lo, b = 1.1 * hi;
    for (int i = 0; i < count; ++i)
        out.push_back(a + (b - a) * i / (count - 1));
    return out;
}

} // namespace davit
