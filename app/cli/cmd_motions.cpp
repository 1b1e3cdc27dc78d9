// davit-cli motions: RAOs of a vessel alone or of a coupled pair, and motions of named points.

#include "cli/cli.h"

#include "base/atomic_file.h"
#include "base/error.h"
#include "base/text.h"
#include "base/units.h"
#include "hydro/bem/placement.h"
#include "hydro/bem/solver.h"
#include "motion/alongside.h"
#include "motion/coefficients.h"
#include "motion/forward_speed.h"
#include "motion/motion_system.h"
#include "motion/vessel.h"
#include "motion/vessel_hydro.h"
#include "motion/vessel_model.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

using namespace davit;
namespace fs = std::filesystem;

namespace {

constexpr const char* kUsage =
    "Usage: davit-cli motions VESSEL.json [--with OTHER.json [--at x,y,z[,yawDeg]]]\n"
    "                         --speeds-kn LIST --headings LIST --omega LIST --out DIR\n"
    "                         [--no-speed-correction] [--quiet]\n"
    "\n"
    "Solves the panel method for the vessel (and OTHER placed at x, y, z in VESSEL's axes,\n"
    "turned by yawDeg; default: alongside to starboard, 1.5 m gap at the waterline as in\n"
    "`run`), then the coupled\n"
    "equations of motion at every speed (knots), heading (relative sea direction μ in degrees:\n"
    "0 following, 90 from starboard, 180 head seas) and wave frequency ω (rad/s). The panel\n"
    "method is run at the ω list and on a 0.1 rad/s grid covering the encounter frequencies.\n"
    "LIST: 0,5,10 or a:b:n.\n"
    "\n"
    "Writes DIR/raos.csv   vessel,speed_kn,heading_deg,omega,omega_e,dof,re,im\n"
    "                      (dof 1-6 surge..yaw; m/m and rad/m of wave amplitude; phase relative\n"
    "                      to the incident crest at VESSEL's origin; e^{iωt})\n"
    "       DIR/points.csv vessel,point,speed_kn,heading_deg,omega,omega_e,quantity,axis,re,im\n"
    "                      (named points: displacement m/m, velocity m/s/m, acceleration\n"
    "                      m/s²/m along x, y, z of VESSEL's axes; free_surface = elevation below\n"
    "                      the point incl. incident, diffracted and radiated waves; with --with\n"
    "                      also relative motion of every point pair of the two vessels)\n"
    "       DIR/motions.txt conventions, restraints (external stiffness; OTHER's alongside\n"
    "                      lines, applied as in `run`) and warnings\n"
    "Exit codes: 0 ok, 1 bad input, 2 usage.";

std::string num(double v)
{
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.6g", v);
    return buf;
}

struct Placed {
    Vessel vessel;
    PreparedVessel prepared;
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    double yaw = 0.0;
    Eigen::Vector3d toStudy(const Eigen::Vector3d& pWater) const
    {
        return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * pWater + position;
    }
};

std::vector<double> parseAt(const std::string& s)
{
    std::vector<double> v = cli::parseNumberList(s, "--at", &cli::kPositionRange);
    if (v.size() != 3 && v.size() != 4)
        throw cli::UsageError("--at needs x,y,z or x,y,z,yawDeg");
    if (v.size() == 4)
        cli::checkRange("--at yaw", v[3], cli::kHeadingRange);
    return v;
}

/// Reads and prepares a vessel for motions: it must be statically stable (vessel_hydro.h).
Placed loadPlaced(const std::string& file, double rho, double g)
{
    Placed p{readVessel(file), {}, Eigen::Vector3d::Zero(), 0.0};
    p.prepared = prepareVessel(p.vessel, rho, g);
    checkStaticStability(p.vessel, p.prepared);
    for (const std::string& n : p.prepared.notes)
        std::fprintf(stderr, "note: %s\n", n.c_str());
    return p;
}

int runMotions(cli::Args& args)
{
    const bool quiet = cli::quietRequested(args);
    const auto with = args.option("--with");
    const auto at = args.option("--at");
    const auto speedsText = args.option("--speeds-kn");
    const auto headingsText = args.option("--headings");
    const auto omegaText = args.option("--omega");
    const auto outDir = args.option("--out");
    const bool noCorrection = args.flag("--no-speed-correction");
    auto pos = args.finish();
    if (pos.size() != 1)
        throw cli::UsageError("motions needs exactly one VESSEL.json");
    if (!speedsText || !headingsText || !omegaText || !outDir)
        throw cli::UsageError("motions needs --speeds-kn, --headings, --omega and --out");
    if (at && !with)
        throw cli::UsageError("--at needs --with");
    const std::vector<double> speedsKn =
        cli::parseNumberList(*speedsText, "--speeds-kn", &cli::kSpeedKnRange);
    const std::vector<double> headingsDeg =
        cli::parseNumberList(*headingsText, "--headings", &cli::kHeadingRange);
    const std::vector<double> omegas =
        cli::parseNumberList(*omegaText, "--omega", &cli::kOmegaRange);

    const double cases = static_cast<double>(speedsKn.size()) *
                         static_cast<double>(headingsDeg.size()) *
                         static_cast<double>(omegas.size());
    if (cases > 1e6)
        throw InputError("--speeds-kn × --headings × --omega is too many motion cases",
                         formatNumber(cases), "at most 1e6",
                         "give fewer speeds, headings or "
                         "frequencies");

    const double rho = kRhoDefault, g = kGravityDefault;
    std::vector<Placed> placed;
    placed.push_back(loadPlaced(pos[0], rho, g));
    if (with) {
        Placed b = loadPlaced(*with, rho, g);
        if (at) {
            const auto v = parseAt(*at);
            b.position = Eigen::Vector3d(v[0], v[1], v[2]);
            b.yaw = v.size() == 4 ? degToRad(v[3]) : 0.0;
        } else {
            // Alongside to starboard, 1.5 m at the waterline at the boat's station x = 0: the
            // placement rule of `run` (bem::placeAlongside).
            b.position =
                bem::placeAlongside(placed[0].prepared.bem, b.prepared.bem, true, 1.5, 0.0, 0.0);
        }
        placed.push_back(std::move(b));
    }

    // Field points below every named point (study frame).
    std::vector<std::pair<int, std::string>> pointOwner;
    HydroOptions o;
    for (std::size_t i = 0; i < placed.size(); ++i)
        for (const auto& [name, p] : placed[i].vessel.points) {
            (void)p;
            Eigen::Vector3d s = placed[i].toStudy(placed[i].vessel.point(name));
            s.z() = 0.0;
            o.fieldPoints.push_back(s);
            pointOwner.emplace_back(static_cast<int>(i), name);
        }
    // Frequencies: the ω list plus a 0.1 rad/s grid over the encounter frequencies.
    std::set<double> solve(omegas.begin(), omegas.end());
    double weMin = 1e300, weMax = 0.0;
    for (double u : speedsKn)
        for (double h : headingsDeg)
            for (double w : omegas) {
                const double we = std::abs(
                    encounterFrequency(w, waveNumber(w, g, std::numeric_limits<double>::infinity()),
                                       knotsToMs(u), degToRad(h)));
                weMin = std::min(weMin, we);
                weMax = std::max(weMax, we);
            }
    const double wFirst = *solve.begin(), wLast = *solve.rbegin();
    const double gridLo = std::max(0.1, weMin), gridHi = std::min(6.0, weMax);
    for (double w = gridLo; w <= gridHi + 1e-9; w += 0.1)
        if (w < wFirst - 0.05 || w > wLast + 0.05)
            solve.insert(w);
    o.omegas.assign(solve.begin(), solve.end());
    for (double h : headingsDeg)
        o.headings.push_back(degToRad(h));
    o.rho = rho;
    o.g = g;
    // At speed the diffraction is the scattering of the true incident wave at ω_e, as in
    // `run` (motion/forward_speed.h): every (μ, ω) this command needs, on the solved grid.
    const double maxSpeed = knotsToMs(*std::max_element(speedsKn.begin(), speedsKn.end()));
    if (maxSpeed > 0.0)
        useScatteringPlan(o, std::make_shared<const ScatteringPlan>(
                                 planScattering(o.omegas, o.headings, omegas, maxSpeed, g)));

    std::vector<HydroBody> bodies;
    for (const Placed& p : placed)
        bodies.push_back({p.vessel.name, p.prepared.bem, p.position, p.yaw});
    cli::TerminalFeedback fb(quiet);
    SubFeedback hydroFb(fb, 0.0, 0.9);
    const HydroDatabase db = solveHydro(bodies, o, hydroFb);

    MotionSystem sys;
    sys.hydro = &db;
    sys.speedCorrections = !noCorrection;
    std::vector<std::string> warnings;
    for (const Placed& p : placed)
        warnings.insert(warnings.end(), p.prepared.warnings.begin(), p.prepared.warnings.end());
    for (std::size_t i = 0; i < placed.size(); ++i) {
        VesselDynamics d = makeVesselDynamics(placed[i].vessel, placed[i].prepared.buoyancy, db,
                                              static_cast<int>(i));
        warnings.insert(warnings.end(), d.warnings.begin(), d.warnings.end());
        sys.bodies.push_back(std::move(d.body));
    }
    // The second vessel's alongside lines (painter, fenders, helm) hold it relative to the
    // first, as in `run` and the app (motion/alongside.h; both configurations of a study).
    std::string restraints;
    if (placed.size() == 2) {
        const Vessel& b = placed[1].vessel;
        if (!b.alongsideStiffness.isZero() || !b.alongsideDamping.isZero()) {
            sys.couplingStiffness = alongsideCoupling(b.alongsideStiffness, Eigen::Vector3d::Zero(),
                                                      placed[1].position, placed[1].yaw);
            sys.couplingDamping = alongsideCoupling(b.alongsideDamping, Eigen::Vector3d::Zero(),
                                                    placed[1].position, placed[1].yaw);
            restraints += b.name + " held alongside " + placed[0].vessel.name +
                          " by its alongside_stiffness/alongside_damping (surge, sway, yaw: " +
                          num(b.alongsideStiffness(0, 0)) + " N/m, " +
                          num(b.alongsideStiffness(1, 1)) + " N/m, " +
                          num(b.alongsideStiffness(5, 5)) + " N m/rad)";
        }
    }
    std::vector<double> speeds;
    for (double u : speedsKn)
        speeds.push_back(knotsToMs(u));
    SubFeedback raoFb(fb, 0.9, 1.0);
    const RaoTable t = computeRaos(sys, speeds, o.headings, omegas, raoFb);
    warnings.insert(warnings.end(), t.warnings.begin(), t.warnings.end());
    warnings.insert(warnings.end(), db.checks.warnings.begin(), db.checks.warnings.end());

    fs::create_directories(*outDir);
    AtomicFile raos(fs::path(*outDir) / "raos.csv");
    AtomicFile pts(fs::path(*outDir) / "points.csv");
    raos.print("vessel,speed_kn,heading_deg,omega,omega_e,dof,re,im\n");
    pts.print("vessel,point,speed_kn,heading_deg,omega,omega_e,quantity,axis,re,im\n");
    const char* axes[] = {"x", "y", "z"};
    for (std::size_t is = 0; is < speeds.size(); ++is)
        for (std::size_t ih = 0; ih < t.headings.size(); ++ih)
            for (std::size_t iw = 0; iw < omegas.size(); ++iw) {
                const MotionSolution& s = t.at(is, ih, iw);
                const double hd = headingsDeg[ih];
                for (std::size_t b = 0; b < placed.size(); ++b)
                    for (int j = 0; j < 6; ++j) {
                        const auto x = s.xi(static_cast<int>(6 * b) + j);
                        raos.print("%s,%.6g,%.6g,%.6g,%.6g,%d,%.9g,%.9g\n",
                                   placed[b].vessel.name.c_str(), speedsKn[is], hd, s.omega,
                                   s.omegaE, j + 1, x.real(), x.imag());
                    }
                // Point motions in the study frame (VESSEL's axes).
                std::vector<std::pair<std::string, Eigen::Vector3cd>> disp(pointOwner.size());
                for (std::size_t p = 0; p < pointOwner.size(); ++p) {
                    const auto& [b, name] = pointOwner[p];
                    const Placed& pl = placed[static_cast<std::size_t>(b)];
                    const Eigen::Vector3cd d =
                        pointDisplacement(s.xi, b, pl.toStudy(pl.vessel.point(name)), pl.position);
                    disp[p] = {name, d};
                    const ElevationParts e = freeSurfaceElevation(sys, s, static_cast<int>(p));
                    const Eigen::Vector3cd q[3] = {d, pointVelocity(d, s.omegaE),
                                                   pointAcceleration(d, s.omegaE)};
                    const char* qn[3] = {"displacement", "velocity", "acceleration"};
                    for (int k = 0; k < 3; ++k)
                        for (int ax = 0; ax < 3; ++ax)
                            pts.print("%s,%s,%.6g,%.6g,%.6g,%.6g,%s,%s,%.9g,%.9g\n",
                                      pl.vessel.name.c_str(), name.c_str(), speedsKn[is], hd,
                                      s.omega, s.omegaE, qn[k], axes[ax], q[k](ax).real(),
                                      q[k](ax).imag());
                    pts.print("%s,%s,%.6g,%.6g,%.6g,%.6g,free_surface,z,%.9g,%.9g\n",
                              pl.vessel.name.c_str(), name.c_str(), speedsKn[is], hd, s.omega,
                              s.omegaE, e.total().real(), e.total().imag());
                }
                // Relative motion of every point of vessel 0 to every point of vessel 1.
                for (std::size_t p = 0; p < pointOwner.size(); ++p)
                    for (std::size_t q = 0; q < pointOwner.size(); ++q) {
                        if (pointOwner[p].first != 0 || pointOwner[q].first != 1)
                            continue;
                        const Eigen::Vector3cd r = disp[p].second - disp[q].second;
                        const std::string name = disp[p].first + "-" + disp[q].first;
                        const Eigen::Vector3cd rq[2] = {r, pointVelocity(r, s.omegaE)};
                        const char* rn[2] = {"displacement", "velocity"};
                        for (int k = 0; k < 2; ++k)
                            for (int ax = 0; ax < 3; ++ax)
                                pts.print("relative,%s,%.6g,%.6g,%.6g,%.6g,%s,%s,%.9g,%.9g\n",
                                          name.c_str(), speedsKn[is], hd, s.omega, s.omegaE, rn[k],
                                          axes[ax], rq[k](ax).real(), rq[k](ax).imag());
                    }
            }
    AtomicFile info(fs::path(*outDir) / "motions.txt");
    info.print("davit-cli motions: %zu vessel(s), %zu speeds x %zu headings x %zu frequencies\n",
               placed.size(), speeds.size(), t.headings.size(), omegas.size());
    info.print("conventions: ../shared/conventions.md; e^{iωt}; x forward, y port, z up; phases "
               "relative to the incident crest at the first vessel's origin;\n"
               "forward speed: %s\n",
               noCorrection ? "encounter frequency only"
                            : "encounter frequency, scattering of the incident wave at ω_e and "
                              "the speed terms of motion/forward_speed.h");
    for (const Placed& p : placed)
        info.print("%s at (%.3f, %.3f, %.3f) m, yaw %.2f deg\n", p.vessel.name.c_str(),
                   p.position.x(), p.position.y(), p.position.z(), radToDeg(p.yaw));
    for (const Placed& p : placed)
        info.print("restraints: %s external_stiffness diagonal surge %s N/m, sway %s N/m, yaw %s "
                   "N m/rad\n",
                   p.vessel.name.c_str(), num(p.vessel.externalStiffness(0, 0)).c_str(),
                   num(p.vessel.externalStiffness(1, 1)).c_str(),
                   num(p.vessel.externalStiffness(5, 5)).c_str());
    if (!restraints.empty())
        info.print("restraints: %s\n", restraints.c_str());
    info.print("panel method: %zu frequencies, %d unknowns, %.1f s\n", db.frequencies.size(),
               db.nUnknowns, db.timings.total);
    for (const std::string& w : warnings)
        info.print("warning: %s\n", w.c_str());
    raos.commit();
    pts.commit();
    info.commit();
    for (const std::string& w : warnings)
        std::fprintf(stderr, "warning: %s\n", w.c_str());
    if (!quiet)
        std::fprintf(stderr, "wrote %s/raos.csv, points.csv, motions.txt\n", outDir->c_str());
    return 0;
}

} // namespace

DAVIT_CLI_COMMAND({"motions", "RAOs and point motions of a vessel or a coupled pair", kUsage,
                   &runMotions});
