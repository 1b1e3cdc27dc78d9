#include "study/pipeline.h"

#include "base/error.h"
#include "base/log.h"
#include "base/units.h"
#include "base/version.h"
#include "hydro/bem/placement.h"
#include "motion/alongside.h"
#include "motion/coefficients.h"
#include "motion/vessel_model.h"
#include "ops/limits.h"
#include "store/cache.h"
#include "store/content_hash.h"
#include "store/serialize.h"
#include "store/sqlite_db.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <memory>
#include <optional>

namespace davit {

namespace {

using Clock = std::chrono::steady_clock;
double secondsSince(Clock::time_point t0)
{
    return std::chrono::duration<double>(Clock::now() - t0).count();
}

/// Revision of the panel method's numerics within a release: bump it whenever a change moves
/// any computed coefficient (quadrature rules, tolerances, formulation), so that caches
/// written by the earlier code are not reused. 2: 2 × 2 Gauss points for far panels with
/// 0.25 < K·radius <= 1 (were 3 × 3). 3: rows hold the encounter-frequency scattering sets. 4:
/// Haskind/energy identity and thin-part warnings stored with the rows (finite depth in the solver;
/// deep-water arithmetic unchanged).
constexpr int kPanelMethodRevision = 4;

/// Solver identity for cache keys: a change of the panel method must change this string.
std::string solverVersion()
{
    return std::string("davit-bem/") + kVersion + "/r" + std::to_string(kPanelMethodRevision);
}

/// Reads and prepares the vessel of the study's `key` ("ship" or "boat"), and under
/// StabilityRule::Require checks its static stability (docs/cli.md). Errors name the study file
/// and the key before the vessel's own message (FileError stays a FileError).
StudyVessel loadVessel(const Study& study, const char* key, StabilityRule stability)
{
    const std::string file = study.file.empty() ? "the study" : study.file.string();
    const std::string where = std::string("key '") + key + "': ";
    try {
        StudyVessel v;
        v.vessel = readVessel(key == std::string("ship") ? study.ship : study.boat);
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

/// Waterline segments (z = 0 edges of wet panels) of a mesh after a transform to the study
/// frame.
struct Segment {
    Eigen::Vector2d a, b;
};
std::vector<Segment> waterlineSegments(const PanelMesh& mesh, const Eigen::Matrix3d& R,
                                       const Eigen::Vector3d& t)
{
    std::vector<Segment> segs;
    const auto [lo, hi] = mesh.bounds();
    const double tol = 1e-7 * std::max(1.0, (hi - lo).norm());
    for (int i = 0; i < mesh.nPanels(); ++i) {
        const Panel& p = mesh.panel(i);
        if (p.kind != PanelKind::WetHull)
            continue;
        const int n = p.nVertices();
        for (int k = 0; k < n; ++k) {
            const Eigen::Vector3d& a = mesh.vertex(p.vertices[static_cast<std::size_t>(k)]);
            const Eigen::Vector3d& b =
                mesh.vertex(p.vertices[static_cast<std::size_t>((k + 1) % n)]);
            if (std::abs(a.z()) <= tol && std::abs(b.z()) <= tol) {
                const Eigen::Vector3d A = R * a + t, B = R * b + t;
                segs.push_back({A.head<2>(), B.head<2>()});
            }
        }
    }
    return segs;
}

/// Extreme y of the waterline at station x (min for starboard, max for port); nullopt when the
/// waterline does not reach x.
std::optional<double> sideAt(const std::vector<Segment>& segs, double x, bool starboard)
{
    std::optional<double> best;
    for (const Segment& s : segs) {
        const double x0 = std::min(s.a.x(), s.b.x()), x1 = std::max(s.a.x(), s.b.x());
        if (x < x0 || x > x1)
            continue;
        double y;
        if (x1 - x0 < 1e-12)
            y = starboard ? std::min(s.a.y(), s.b.y()) : std::max(s.a.y(), s.b.y());
        else
            y = s.a.y() + (s.b.y() - s.a.y()) * (x - s.a.x()) / (s.b.x() - s.a.x());
        if (!best || (starboard ? y < *best : y > *best))
            best = y;
    }
    return best;
}

/// Is (x, y) inside the closed waterline given as segments (crossing number)?
bool insideWaterline(const std::vector<Segment>& segs, const Eigen::Vector2d& q)
{
    int crossings = 0;
    for (const Segment& s : segs) {
        if ((s.a.y() > q.y()) != (s.b.y() > q.y())) {
            const double x =
                s.a.x() + (q.y() - s.a.y()) * (s.b.x() - s.a.x()) / (s.b.y() - s.a.y());
            if (x > q.x())
                ++crossings;
        }
    }
    return crossings % 2 == 1;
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

} // namespace

PanelMesh StudyVessel::display() const
{
    PanelMesh m = prepared.bem;
    m.append(prepared.dry);
    m.name = vessel.name;
    return m;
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

std::vector<HydroBody> StudySetup::pairBodies() const
{
    return {makeBody(ship, Eigen::Vector3d::Zero(), 0.0, study.hydro.lids),
            makeBody(boat, boatPosition, boatYaw, study.hydro.lids)};
}
std::vector<HydroBody> StudySetup::shipBodies() const
{
    return {makeBody(ship, Eigen::Vector3d::Zero(), 0.0, study.hydro.lids)};
}
std::vector<HydroBody> StudySetup::boatBodies() const
{
    return {makeBody(boat, boatPosition, boatYaw, study.hydro.lids)};
}

HydroOptions StudySetup::hydroOptions(bool withFieldPoint, bool pair) const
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
    o.gapDamping = pair ? study.hydro.gapDamping : 0.0;
    if (withFieldPoint)
        o.fieldPoints = {surfacePointBelowP};
    if (scattering)
        useScatteringPlan(o, scattering);
    return o;
}

StudySetup prepareStudy(const Study& study, StabilityRule stability)
{
    study.validate();
    StudySetup s;
    s.study = study;
    s.ship = loadVessel(study, "ship", stability);
    s.boat = loadVessel(study, "boat", stability);
    for (const StudyVessel* v : {&s.ship, &s.boat}) // each names its vessel
        s.warnings.insert(s.warnings.end(), v->prepared.warnings.begin(),
                          v->prepared.warnings.end());
    s.craneTip = s.ship.vessel.point("crane_tip");
    s.liftingPoint = s.boat.vessel.point("lifting_point");

    // Placement: boat reference x = crane tip x + offset; y such that the smallest lateral
    // distance between the two waterlines, over the boat's waterline stations, is the gap.
    const bool starboard = study.placement.side == BoatSide::Starboard;
    s.boatYaw = study.placement.yaw;
    const double xBoat = s.craneTip.x() + study.placement.longitudinalOffset;
    const auto shipWl = waterlineSegments(s.ship.prepared.bem, Eigen::Matrix3d::Identity(),
                                          Eigen::Vector3d::Zero());
    const auto boatWl =
        waterlineSegments(s.boat.prepared.bem, rotZ(s.boatYaw), Eigen::Vector3d::Zero());
    DAVIT_REQUIRE(!shipWl.empty() && !boatWl.empty(), "a hull has no waterline", {}, {},
                  "check the drafts: each hull must cross the calm waterline");
    std::optional<double> yBoat;
    for (const Segment& seg : boatWl)
        for (const Eigen::Vector2d& q : {seg.a, seg.b}) {
            const auto side = sideAt(shipWl, xBoat + q.x(), starboard);
            if (!side)
                continue;
            // starboard: boat point y_b + q.y <= side - gap  ->  y_b <= side - gap - q.y
            const double c = starboard ? *side - study.placement.gap - q.y()
                                       : *side + study.placement.gap - q.y();
            if (!yBoat || (starboard ? c < *yBoat : c > *yBoat))
                yBoat = c;
        }
    DAVIT_REQUIRE(yBoat.has_value(), "the boat is not alongside the ship",
                  "boat at x = " + std::to_string(xBoat) + " m", "within the ship's length",
                  "reduce placement.longitudinal_offset_m");
    s.boatPosition = Eigen::Vector3d(xBoat, *yBoat, 0.0);

    // The free surface below P: P's (x, y); if a waterplane covers it there (the boat under the
    // crane), the nearest free surface is the gap between the hulls at that station.
    Eigen::Vector2d below = s.craneTip.head<2>();
    const auto boatWlStudy =
        waterlineSegments(s.boat.prepared.bem, rotZ(s.boatYaw), s.boatPosition);
    if (insideWaterline(shipWl, below))
        throw InputError("the crane tip is above the ship's own waterplane",
                         "y = " + std::to_string(below.y()) + " m", "outboard of the ship's side",
                         "move the crane_tip point outboard");
    if (insideWaterline(boatWlStudy, below)) {
        const auto side = sideAt(shipWl, below.x(), starboard);
        const auto boatSide = sideAt(boatWlStudy, below.x(), !starboard);
        if (side && boatSide) {
            below.y() = 0.5 * (*side + *boatSide);
            s.warnings.push_back("the point below the crane tip lies inside the boat's waterplane;"
                                 " the free surface for parameter 2 is taken in the gap at y = " +
                                 std::to_string(below.y()) + " m");
        }
    }
    s.surfacePointBelowP = Eigen::Vector3d(below.x(), below.y(), 0.0);
    s.hydroOmegas = hydroFrequencyGrid(study);
    s.scattering = std::make_shared<const ScatteringPlan>(planScattering(
        s.hydroOmegas, study.headings, study.omegas,
        *std::max_element(study.speeds.begin(), study.speeds.end()), study.g, 0.0, study.depth));
    // Overlap and gap checks of the solver (names both bodies on overlap).
    std::vector<bem::PlacedHull> placed;
    for (const HydroBody& b : s.pairBodies()) {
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

// ---------------------------------------------------------------------------------------------
namespace {

/// `have` holds every wave of `need` (a stored row solved for a wider plan serves a narrower one).
bool holdsWaves(const ScatteringSet& have, const std::vector<IncidentWave>& need)
{
    return std::all_of(need.begin(), need.end(),
                       [&](const IncidentWave& w) { return have.find(w) >= 0; });
}

/// The stored waves followed by the needed ones they lack.
std::vector<IncidentWave> unionWaves(std::vector<IncidentWave> stored,
                                     const std::vector<IncidentWave>& need)
{
    for (const IncidentWave& w : need)
        if (std::find(stored.begin(), stored.end(), w) == stored.end())
            stored.push_back(w);
    return stored;
}

/// Solves one configuration, reusing every stored frequency of the same content key and
/// storing each new frequency as soon as it is solved (a crash loses at most the frequency
/// under way).
HydroDatabase solveConfiguration(const std::string& label, const std::vector<HydroBody>& bodies,
                                 const HydroOptions& options, const ScatteringPlan* plan,
                                 store::Cache* cache, Feedback& feedback, HydroProvenance& prov,
                                 int& solverCalls)
{
    const auto t0 = Clock::now();
    prov.configuration = label;
    std::vector<HydroFrequencyResult> have;
    std::optional<HydroDatabase> stored;
    // The key also names the motions derived from this solution (with or without a cache).
    prov.key = store::panelSolutionKey(bodies, options, options.depth, solverVersion());
    if (cache) {
        cache->beginHydroRun(prov.key, label);
        stored = cache->loadHydroDatabase(prov.key);
        have = cache->loadHydroFrequencies(prov.key, options.omegas, 1e-9, false);
    }
    // A stored row serves when it holds every scattering wave the plan asks of it (the row's
    // ω and its waves are the row; the content key covers everything else); otherwise it is
    // solved again for its stored waves and the new ones.
    std::vector<double> missing;
    std::vector<std::pair<double, std::vector<IncidentWave>>> rowWaves;
    for (double w : options.omegas) {
        const std::vector<IncidentWave> need = plan ? plan->at(w) : std::vector<IncidentWave>();
        const auto it = std::find_if(have.begin(), have.end(), [&](const HydroFrequencyResult& f) {
            return std::abs(f.omega - w) <= 1e-9;
        });
        if (it != have.end() && holdsWaves(it->scattering, need))
            continue;
        missing.push_back(w);
        rowWaves.emplace_back(w, it != have.end() ? unionWaves(it->scattering.waves, need) : need);
        if (it != have.end())
            have.erase(it);
    }
    const std::vector<IncidentWave> needZero = plan ? plan->zero : std::vector<IncidentWave>();
    const bool zeroOk = stored && holdsWaves(stored->scatteringZero, needZero);
    HydroDatabase db;
    if (!missing.empty() || !zeroOk) {
        HydroOptions o = options;
        o.omegas = missing;
        // Nothing missing but no usable run data (an interrupted first run, or K = 0 waves
        // missing): solve one frequency to get the run-level data (limits, checks) back.
        if (o.omegas.empty()) {
            o.omegas = {options.omegas.front()};
            rowWaves.emplace_back(o.omegas.front(),
                                  plan ? plan->at(o.omegas.front()) : std::vector<IncidentWave>());
        }
        o.scatteringWaves = [&rowWaves](double w) {
            for (const auto& [omega, waves] : rowWaves)
                if (std::abs(omega - w) <= 1e-9)
                    return waves;
            return std::vector<IncidentWave>();
        };
        o.scatteringWavesZero =
            stored ? unionWaves(stored->scatteringZero.waves, needZero) : needZero;
        feedback.stage(label + ": solving " + std::to_string(o.omegas.size()) + " frequencies");
        if (cache)
            o.onFrequency = [&](const HydroFrequencyResult& f) {
                if (f.ok)
                    cache->storeHydroFrequency(prov.key, f);
            };
        db = solveHydro(bodies, o, feedback);
        solverCalls += static_cast<int>(o.omegas.size());
        prov.computed = static_cast<int>(o.omegas.size());
        if (cache)
            cache->storeHydroRunData(prov.key, db);
    } else {
        db = *stored;
        db.frequencies.clear();
    }
    // Merge stored and new rows, ascending ω, only the requested ones.
    for (auto& f : have) {
        const bool dup =
            std::any_of(db.frequencies.begin(), db.frequencies.end(),
                        [&](const auto& g) { return std::abs(g.omega - f.omega) <= 1e-9; });
        if (!dup) {
            db.frequencies.push_back(std::move(f));
            ++prov.fromCache;
        }
    }
    std::sort(db.frequencies.begin(), db.frequencies.end(),
              [](const auto& a, const auto& b) { return a.omega < b.omega; });
    // Complete only when every requested frequency is there and solved: a run with failed
    // frequencies is retried for those next time.
    const bool allOk = db.frequencies.size() == options.omegas.size() &&
                       std::all_of(db.frequencies.begin(), db.frequencies.end(),
                                   [](const HydroFrequencyResult& f) { return f.ok; });
    if (cache && allOk)
        cache->markHydroRunComplete(prov.key, label);
    for (const auto& f : db.frequencies)
        if (!f.ok)
            db.checks.warnings.push_back(label + ": ω = " + std::to_string(f.omega) +
                                         " rad/s failed: " + f.failure);
    prov.seconds = secondsSince(t0);
    return db;
}

/// Motions of every cell for one system: per speed and heading, the amplitude-dependent roll
/// damping of each body is linearised for the sea (long-crested spectrum of the mean
/// direction), then the equations are solved at every wave frequency.
struct CellMotions {
    std::vector<Eigen::VectorXcd> xi; ///< per cell
    std::vector<Complex> elevation;   ///< η at field point 0 per cell (if the db has one)
};

CellMotions solveCells(const MotionSystem& base, const Study& study, const SeaCondition& sea,
                       Feedback& feedback, double progressFrom, double progressTo)
{
    const int ns = static_cast<int>(study.speeds.size());
    const int nh = static_cast<int>(study.headings.size());
    const int nw = static_cast<int>(study.omegas.size());
    CellMotions out;
    out.xi.resize(static_cast<std::size_t>(ns * nh * nw));
    out.elevation.assign(out.xi.size(), Complex(0.0, 0.0));
    const bool hasField = !base.hydro->fieldPoints.empty();
    const auto spectrum = [&](double w) { return sea.spectrum.density(w); };
    int done = 0;
    std::atomic<bool> stop{false}; // cancelled, or a cell failed: the other threads skip
    // No exception may leave the parallel region (std::terminate): the first one is kept, with
    // the cell it came from, and rethrown after the loop.
    std::exception_ptr failure;
    std::string failedCell;
#pragma omp parallel for collapse(2) schedule(dynamic)
    for (int is = 0; is < ns; ++is)
        for (int ih = 0; ih < nh; ++ih) {
            if (stop.load(std::memory_order_relaxed))
                continue;
            const double speed = study.speeds[static_cast<std::size_t>(is)];
            double omega = 0.0;
            try {
                MotionSystem sys = base;
                // Two sweeps so that coupled bodies see each other's linearised damping.
                for (int sweep = 0; sweep < (sys.bodies.size() > 1 ? 2 : 1); ++sweep)
                    for (int b = 0; b < static_cast<int>(sys.bodies.size()); ++b)
                        if (sys.bodies[static_cast<std::size_t>(b)].viscousDamping)
                            linearizeRollDamping(sys, b, speed, ih, study.omegas, spectrum);
                for (int iw = 0; iw < nw; ++iw) {
                    const std::size_t c = (static_cast<std::size_t>(is) * nh + ih) * nw + iw;
                    omega = study.omegas[static_cast<std::size_t>(iw)];
                    const MotionSolution m = solveMotions(sys, speed, ih, omega);
                    out.xi[c] = m.xi;
                    if (hasField)
                        out.elevation[c] = freeSurfaceElevation(sys, m, 0).total();
                }
            } catch (...) {
#pragma omp critical(davit_pipeline_failure)
                if (!failure) {
                    failure = std::current_exception();
                    char buf[128];
                    // ω = 0: the failure came from the roll-damping linearisation (every ω).
                    std::snprintf(buf, sizeof buf,
                                  omega > 0.0 ? "%.4g kn, μ = %.4g°, ω = %.4g rad/s"
                                              : "%.4g kn, μ = %.4g°",
                                  msToKnots(speed),
                                  radToDeg(study.headings[static_cast<std::size_t>(ih)]), omega);
                    failedCell = buf;
                }
                stop = true;
            }
#pragma omp critical(davit_pipeline_progress)
            {
                ++done;
                feedback.progress(progressFrom + (progressTo - progressFrom) * done / (ns * nh));
                if (feedback.isCancelled())
                    stop = true;
            }
        }
    if (failure) {
        try {
            std::rethrow_exception(failure);
        } catch (const NumericalError& e) {
            throw NumericalError("the motions failed at " + failedCell + ": " + e.problem(),
                                 e.value(), e.limit(), e.fix());
        }
    }
    feedback.checkCancelled();
    return out;
}

Vector6cd block(const Eigen::VectorXcd& xi, int body)
{
    return xi.segment<6>(6 * body);
}

// ---- cached results after the panel method (issue 9) ------------------------------------------

/// Version of the recipes below and of the code behind motions, statistics and grids: bump it
/// when solveCells / the motion model / the statistics compute differently for the same inputs
/// (a cached result of the old code would otherwise be reused).
constexpr int kResultRecipeVersion = 4; // 2: roll damping per frequency; alone = lines kept;
                                        // 3: encounter-frequency scattering (issue 16)

/// Key of the motions of one configuration: its panel solution, what the equations of motion
/// are made of (mass, restoring, external and coupling matrices; the vessel definitions for
/// the damping models and appendages; hull file and named points left out, they enter through
/// the panel key or not at all), the grids, and the sea spectrum when a body's roll damping is
/// linearised for the sea.
std::string motionKey(const std::string& panelKey, const MotionSystem& sys,
                      const std::vector<const StudyVessel*>& vessels, const Study& st)
{
    store::HashBuilder h("motions/v1");
    h.field("recipe").add(kResultRecipeVersion).field("davit").add(kVersion);
    h.field("panel-solution").addKey(panelKey);
    bool seaDependent = false;
    for (const MotionBody& b : sys.bodies) {
        h.field("body").add(b.name).add(b.mass).add(b.stiffness).add(b.externalStiffness);
        h.add(b.externalDamping).add(b.liftStiffness).add(b.length).add(b.rollVelocityAmplitude);
        h.add(static_cast<bool>(b.viscousDamping));
        seaDependent = seaDependent || static_cast<bool>(b.viscousDamping);
    }
    for (const StudyVessel* v : vessels) {
        Vessel d = v->vessel;
        d.hullFile.clear();
        d.baseDir.clear();
        d.points.clear();
        d.targetRollPeriod.reset();
        h.field("vessel").add(vesselToJson(d));
    }
    h.field("coupling").add(sys.couplingStiffness).add(sys.couplingDamping);
    h.add(sys.speedCorrections);
    h.field("speeds").add(st.speeds).field("headings").add(st.headings);
    h.field("omegas").add(st.omegas).field("rho").add(st.rho).field("g").add(st.g);
    if (seaDependent)
        h.field("sea").add(st.sea.spectrum).add(st.sea.hs).add(st.sea.tp).add(st.sea.gamma);
    return h.hex();
}

/// Key of the stage-2 statistics: the motions of the three configurations, the geometry of
/// the launch-and-recovery parameters, g and the full sea state (incl. spreading and name,
/// which titles the grids).
std::string larStatisticsKey(const std::array<std::string, 3>& motionKeys, const StudySetup& s)
{
    store::HashBuilder h("lar-statistics/v1");
    h.field("recipe").add(kResultRecipeVersion).field("davit").add(kVersion);
    for (const auto& k : motionKeys)
        h.field("motions").addKey(k);
    h.field("crane_tip").add(s.craneTip).field("lifting_point").add(s.liftingPoint);
    h.field("boat").add(s.boatPosition).add(s.boatYaw).field("g").add(s.study.g);
    const SeaStateSpec& sea = s.study.sea;
    h.field("sea").add(sea.name).add(sea.spectrum).add(sea.hs).add(sea.tp).add(sea.gamma);
    h.add(sea.spreadingS);
    return h.hex();
}

/// Key of the polar grids: the statistics, the statistic and the limits.
std::string polarGridsKey(const std::string& statisticsKey, const Study& st)
{
    store::HashBuilder h("polar-grids/v1");
    h.field("recipe").add(kResultRecipeVersion).field("davit").add(kVersion);
    h.field("statistics").addKey(statisticsKey).field("statistic").add(st.statistic);
    for (const auto& [name, value] : st.limits)
        h.field("limit").add(name).add(value);
    return h.hex();
}

/// The result of `key` from the cache when it is stored and decodes, else compute() (stored
/// afterwards). A cache that cannot be written (busy beyond the timeout, full disk) costs the
/// reuse next time, not this run: it is logged.
template <typename T, typename Compute, typename Encode, typename Decode>
T cachedResult(const std::string& stage, const std::string& key, std::string_view kind,
               store::Cache* cache, StudyResults& r, Compute compute, Encode encode, Decode decode)
{
    const auto t0 = Clock::now();
    ResultProvenance p;
    p.stage = stage;
    p.key = key;
    if (cache) {
        if (auto hit = cache->loadBlob(kind, key)) {
            try {
                T value = decode(hit->data, stage + " " + key.substr(0, 12));
                p.source = "from cache";
                p.storedSeconds = hit->seconds;
                p.seconds = secondsSince(t0);
                r.resultProvenance.push_back(p);
                return value;
            } catch (const InputError& e) {
                logWarning(std::string(e.what()) + "; recomputing the " + stage);
            }
        }
    }
    T value = compute();
    p.seconds = secondsSince(t0);
    if (cache) {
        try {
            cache->storeBlob(kind, key, encode(value), stage, p.seconds);
        } catch (const store::SqliteError& e) {
            logWarning("the " + stage + " could not be stored in the cache: " + e.what());
        }
    }
    r.resultProvenance.push_back(p);
    return value;
}

CellMotions cachedCells(const std::string& label, const MotionSystem& sys, const std::string& key,
                        store::Cache* cache, const Study& st, const SeaCondition& sea,
                        Feedback& feedback, double from, double to, StudyResults& r)
{
    const auto encode = [&](const CellMotions& c) {
        store::MotionCells m;
        m.speeds = st.speeds;
        m.headings = st.headings;
        m.omegas = st.omegas;
        m.nModes = sys.nModes();
        m.xi = c.xi;
        m.elevation = c.elevation;
        return store::encodeMotionCells(m);
    };
    const auto decode = [&](const store::Bytes& bytes, const std::string& what) {
        store::MotionCells m = store::decodeMotionCells(bytes, what);
        if (m.speeds != st.speeds || m.headings != st.headings || m.omegas != st.omegas ||
            m.nModes != sys.nModes())
            throw InputError("the cached " + what + " are for another grid", {}, {},
                             "they are recomputed");
        return CellMotions{std::move(m.xi), std::move(m.elevation)};
    };
    CellMotions out = cachedResult<CellMotions>(
        "motions " + label, key, store::kBlobMotion, cache, r,
        [&] {
            ++r.motionSolves;
            return solveCells(sys, st, sea, feedback, from, to);
        },
        encode, decode);
    feedback.progress(to);
    return out;
}

/// Motions -> transfer functions -> statistics -> grids (everything after the panel method),
/// each stage from the cache (or, for the motions, from the previous run in `r`) when its key
/// is stored.
void motionsAndStatistics(StudyResults& r, store::Cache* cache, Feedback& feedback)
{
    const Study& st = r.setup.study;
    const SeaCondition sea = studySeaCondition(st);
    auto t0 = Clock::now();
    feedback.stage("motions");
    StudyMotionSystems sys = studyMotionSystems(r, r.warnings);
    const std::array<std::string, 3> motionKeys = {
        motionKey(r.provenance[0].key, sys.pair, {&r.setup.ship, &r.setup.boat}, st),
        motionKey(r.provenance[1].key + r.provenance[2].key, sys.ship,
                  {&r.setup.ship, &r.setup.boat}, st),
        motionKey(r.provenance[1].key + r.provenance[2].key, sys.boat,
                  {&r.setup.ship, &r.setup.boat}, st)};
    // What-if with unchanged motions (limits, statistic, or a sea that no damping depends on):
    // the stage-1 transfer functions of the previous run are still exact.
    const bool keep = !r.transfer.speeds.empty() && r.resultProvenance.size() >= 3 &&
                      r.resultProvenance[0].key == motionKeys[0] &&
                      r.resultProvenance[1].key == motionKeys[1] &&
                      r.resultProvenance[2].key == motionKeys[2];
    std::vector<ResultProvenance> previous = std::move(r.resultProvenance);
    r.resultProvenance.clear();
    r.motionSolves = 0;
    if (keep) {
        for (int k = 0; k < 3; ++k) {
            ResultProvenance p = previous[static_cast<std::size_t>(k)];
            p.source = "kept";
            p.seconds = 0.0;
            r.resultProvenance.push_back(p);
        }
        r.secondsMotions = secondsSince(t0);
        feedback.progress(0.98);
    } else {
        const CellMotions pair =
            cachedCells("pair", sys.pair, motionKeys[0], cache, st, sea, feedback, 0.80, 0.90, r);
        const CellMotions ship = cachedCells("ship alone", sys.ship, motionKeys[1], cache, st, sea,
                                             feedback, 0.90, 0.94, r);
        const CellMotions boat = cachedCells("boat alone", sys.boat, motionKeys[2], cache, st, sea,
                                             feedback, 0.94, 0.98, r);

        LarInput in;
        in.speeds = st.speeds;
        in.headings = st.headings;
        in.omegas = st.omegas;
        in.g = st.g;
        if (std::isfinite(st.depth))
            for (double w : in.omegas)
                in.wavenumbers.push_back(waveNumber(w, st.g, st.depth));
        in.geometry.shipReference = Eigen::Vector3d::Zero();
        in.geometry.boatReference = r.setup.boatPosition;
        in.geometry.boatYaw = r.setup.boatYaw;
        in.geometry.craneTip = r.setup.craneTip;
        in.geometry.liftingPoint = r.setup.liftingPoint;
        in.allocate();
        LarMotionSet& inter = in.set(Configuration::Interaction);
        LarMotionSet& alone = in.set(Configuration::Alone);
        for (std::size_t c = 0; c < in.nCells(); ++c) {
            inter.ship[c] = block(pair.xi[c], 0);
            inter.boat[c] = block(pair.xi[c], 1);
            inter.surfaceElevationAtP[c] = pair.elevation[c];
            alone.ship[c] = block(ship.xi[c], 0);
            alone.boat[c] = block(boat.xi[c], 1);
            alone.surfaceElevationAtP[c] = ship.elevation[c];
        }
        r.transfer = computeLarTransferFunctions(in);
        r.secondsMotions = secondsSince(t0);
    }

    t0 = Clock::now();
    feedback.stage("statistics");
    const std::string statisticsKey = larStatisticsKey(motionKeys, r.setup);
    r.statistics = cachedResult<LarStatistics>(
        "statistics", statisticsKey, store::kBlobStatistics, cache, r,
        [&] { return computeLarStatistics(r.transfer, sea); }, &store::encodeLarStatistics,
        &store::decodeLarStatistics);
    r.grids = cachedResult<std::vector<PolarGrid>>(
        "polar grids", polarGridsKey(statisticsKey, st), store::kBlobPolar, cache, r,
        [&] {
            const OperatorLimits limits = studyLimits(st);
            return allLarPolarGrids(r.statistics, studyStatistic(st), &limits);
        },
        &store::encodePolarGrids, &store::decodePolarGrids);
    if (r.statistics.waveEnergyCoverage < 0.95)
        r.warnings.push_back("the wave-frequency grid covers only " +
                             std::to_string(100 * r.statistics.waveEnergyCoverage) +
                             " % of the sea's energy: widen omega_rad_s");
    r.secondsStatistics = secondsSince(t0);
    feedback.progress(1.0);
}

} // namespace

StudyMotionSystems studyMotionSystems(const StudyResults& r, std::vector<std::string>& warnings)
{
    const StudySetup& s = r.setup;
    VesselModelOptions vo;
    vo.rho = s.study.rho;
    vo.g = s.study.g;
    StudyMotionSystems sys;
    auto body = [&](const StudyVessel& v, const HydroDatabase& db, int index) {
        VesselDynamics d = makeVesselDynamics(v.vessel, v.prepared.buoyancy, db, index, vo);
        for (auto& w : d.warnings)
            warnings.push_back(v.vessel.name + ": " + w);
        return d.body;
    };
    sys.pair.hydro = &r.pair;
    sys.pair.bodies = {body(s.ship, r.pair, 0), body(s.boat, r.pair, 1)};
    // The boat's lines/fenders/helm hold it alongside: the same coupling in both configurations.
    const Vessel& boat = s.boat.vessel;
    if (!boat.alongsideStiffness.isZero() || !boat.alongsideDamping.isZero()) {
        sys.pair.couplingStiffness = alongsideCoupling(
            boat.alongsideStiffness, Eigen::Vector3d::Zero(), s.boatPosition, s.boatYaw);
        sys.pair.couplingDamping = alongsideCoupling(boat.alongsideDamping, Eigen::Vector3d::Zero(),
                                                     s.boatPosition, s.boatYaw);
    }
    sys.alone =
        std::make_shared<HydroDatabase>(combineWithoutInteraction(r.shipAlone, r.boatAlone));
    sys.ship.hydro = sys.alone.get();
    sys.ship.bodies = {body(s.ship, r.shipAlone, 0), body(s.boat, r.boatAlone, 0)};
    // Alone, the ship is the ship without the boat: the lines' reaction on it (a 7 t boat on a
    // 3700 t ship) is left out (rows 1-6 zero), so that its motions are exactly those of the
    // ship alone; the boat is held relative to that ship motion.
    sys.ship.couplingStiffness = sys.pair.couplingStiffness;
    sys.ship.couplingDamping = sys.pair.couplingDamping;
    if (sys.ship.couplingStiffness.size())
        sys.ship.couplingStiffness.topRows(6).setZero();
    if (sys.ship.couplingDamping.size())
        sys.ship.couplingDamping.topRows(6).setZero();
    sys.boat = sys.ship;
    return sys;
}

const PolarGrid& StudyResults::grid(const std::string& parameter,
                                    const std::string& configuration) const
{
    for (const PolarGrid& g : grids)
        if (g.parameter == parameter && g.configuration == configuration)
            return g;
    throw InputError("no polar grid for this parameter and configuration",
                     parameter + " / " + configuration, {},
                     "use a parameter name of docs/cli.md and alone, interaction or difference");
}

namespace {

/// The cache of a run (none without a path). A read-only cache or a damaged file set aside
/// goes into the run's warnings (summary.json, the GUI's messages), not only the log.
std::optional<store::Cache> openCache(StudyResults& r)
{
    if (r.cachePath.empty())
        return std::nullopt;
    store::CacheOptions o;
    o.readOnly = r.cacheReadOnly;
    std::optional<store::Cache> cache(store::Cache::open(r.cachePath, o));
    if (cache->setAsidePath())
        r.warnings.push_back("the cache " + r.cachePath.string() + " was damaged (" +
                             cache->setAsideReason() + "): moved it to " +
                             cache->setAsidePath()->string() + " and started a new one");
    if (cache->isReadOnly())
        r.warnings.push_back("the cache " + r.cachePath.string() + " is read-only (" +
                             cache->readOnlyReason() +
                             "): results found in it are used, results computed now are not "
                             "stored");
    return cache;
}

} // namespace

StudyResults runStudy(const Study& study, const PipelineOptions& options, Feedback& feedback)
{
    StudyResults r;
    feedback.stage("preparing vessels and meshes");
    r.setup = prepareStudy(study);
    r.warnings = r.setup.warnings;
    r.cachePath = options.cachePath;
    r.cacheReadOnly = options.cacheReadOnly;
    std::optional<store::Cache> cache = openCache(r);
    store::Cache* c = cache ? &*cache : nullptr;

    const auto t0 = Clock::now();
    // Cost shares for the progress bar: the pair dominates (all panels of both hulls).
    const double nShip = r.setup.ship.prepared.bem.nPanels(),
                 nBoat = r.setup.boat.prepared.bem.nPanels();
    const double wPair = std::pow(nShip + nBoat, 3), wShip = std::pow(nShip, 3) / 4,
                 wBoat = std::pow(nBoat, 3);
    const double total = wPair + wShip + wBoat;
    const double p1 = 0.8 * wPair / total, p2 = p1 + 0.8 * wShip / total;
    r.provenance.resize(3);
    {
        SubFeedback fb(feedback, 0.0, p1);
        r.pair =
            solveConfiguration("pair", r.setup.pairBodies(), r.setup.hydroOptions(true, true),
                               r.setup.scattering.get(), c, fb, r.provenance[0], r.solverCalls);
    }
    {
        SubFeedback fb(feedback, p1, p2);
        r.shipAlone =
            solveConfiguration("ship alone", r.setup.shipBodies(), r.setup.hydroOptions(true),
                               r.setup.scattering.get(), c, fb, r.provenance[1], r.solverCalls);
    }
    {
        SubFeedback fb(feedback, p2, 0.8);
        r.boatAlone =
            solveConfiguration("boat alone", r.setup.boatBodies(), r.setup.hydroOptions(false),
                               r.setup.scattering.get(), c, fb, r.provenance[2], r.solverCalls);
    }
    r.secondsHydro = secondsSince(t0);
    for (const HydroDatabase* db : {&r.pair, &r.shipAlone, &r.boatAlone})
        for (const auto& w : db->checks.warnings)
            r.warnings.push_back(w);
    motionsAndStatistics(r, c, feedback);
    return r;
}

void recomputeStatistics(StudyResults& r, const Study& study, Feedback& feedback)
{
    Study a = r.setup.study, b = study;
    // Everything but the sea, the statistic and the limits must be unchanged.
    a.sea = b.sea;
    a.statistic = b.statistic;
    a.limits = b.limits;
    a.name = b.name;
    a.file = b.file;
    if (studyToJson(a) != studyToJson(b))
        throw InputError("only the sea state, statistic and limits may change for a quick "
                         "recompute",
                         {}, {}, "run the whole study (runStudy)");
    r.setup.study = study;
    r.warnings = r.setup.warnings;
    std::optional<store::Cache> cache = openCache(r);
    motionsAndStatistics(r, cache ? &*cache : nullptr, feedback);
}

DatabaseReport buildDatabase(const Study& study, const DatabaseRanges& ranges,
                             const PipelineOptions& options, Feedback& feedback)
{
    DAVIT_REQUIRE(!options.cachePath.empty(), "the hydrodynamic database needs a cache file", {},
                  {}, "give --cache FILE or set DAVIT_CACHE");
    DAVIT_REQUIRE(ranges.omegaEStep > 0 && ranges.omegaEMin > 0 &&
                      ranges.omegaEMax > ranges.omegaEMin,
                  "impossible encounter-frequency range",
                  std::to_string(ranges.omegaEMin) + ".." + std::to_string(ranges.omegaEMax),
                  "0 < min < max", "fix the ranges");
    DAVIT_REQUIRE(ranges.headingStepDeg > 0 && ranges.headingStepDeg <= 90,
                  "impossible heading step", std::to_string(ranges.headingStepDeg),
                  "0 < step <= 90°", "fix the ranges");
    const auto t0 = Clock::now();
    Study s = study;
    s.headings.clear();
    for (double h = 0; h < 360.0 - 1e-9; h += ranges.headingStepDeg)
        s.headings.push_back(degToRad(h));
    StudySetup setup = prepareStudy(s, StabilityRule::Report); // panel method only
    setup.hydroOmegas.clear();
    const int n = static_cast<int>(std::floor(
                      (ranges.omegaEMax - ranges.omegaEMin) / ranges.omegaEStep + 1e-9)) +
                  1;
    for (int k = 0; k < n; ++k)
        setup.hydroOmegas.push_back(std::round((ranges.omegaEMin + k * ranges.omegaEStep) * 1e9) /
                                    1e9);
    // Wave frequencies of the excitation grid must be solved too.
    for (double w = ranges.omegaMin; w <= ranges.omegaMax + 1e-9; w += ranges.omegaStep) {
        const double r = std::round(w * 1e9) / 1e9;
        if (std::none_of(setup.hydroOmegas.begin(), setup.hydroOmegas.end(),
                         [&](double x) { return std::abs(x - r) < 1e-9; }))
            setup.hydroOmegas.push_back(r);
    }
    std::sort(setup.hydroOmegas.begin(), setup.hydroOmegas.end());
    // The reference design's RadDifPair: scattering for every speed 0..max, direction and wave
    // frequency of the ranges at every encounter frequency.
    std::vector<double> waveOmegas;
    for (double w = ranges.omegaMin; w <= ranges.omegaMax + 1e-9; w += ranges.omegaStep)
        waveOmegas.push_back(std::round(w * 1e9) / 1e9);
    // Coverage 0.1 rad/s: a study whose encounter-frequency grid is a subset of the database's
    // with steps up to 0.1 rad/s (the default) finds every wave it needs in the stored rows.
    setup.scattering = std::make_shared<const ScatteringPlan>(
        planScattering(setup.hydroOmegas, s.headings, waveOmegas, knotsToMs(ranges.speedMaxKn), s.g,
                       std::max(0.1, ranges.omegaEStep), s.depth));
    store::Cache cache = store::Cache::open(options.cachePath);
    DatabaseReport rep;
    rep.omegas = setup.hydroOmegas;
    rep.nHeadings = static_cast<int>(s.headings.size());
    rep.provenance.resize(3);
    const double nShip = setup.ship.prepared.bem.nPanels(),
                 nBoat = setup.boat.prepared.bem.nPanels();
    const double wPair = std::pow(nShip + nBoat, 3), wShip = std::pow(nShip, 3) / 4,
                 wBoat = std::pow(nBoat, 3), total = wPair + wShip + wBoat;
    const double p1 = wPair / total, p2 = p1 + wShip / total;
    {
        SubFeedback fb(feedback, 0.0, p1);
        solveConfiguration("pair", setup.pairBodies(), setup.hydroOptions(true, true),
                           setup.scattering.get(), &cache, fb, rep.provenance[0], rep.solverCalls);
    }
    {
        SubFeedback fb(feedback, p1, p2);
        solveConfiguration("ship alone", setup.shipBodies(), setup.hydroOptions(true),
                           setup.scattering.get(), &cache, fb, rep.provenance[1], rep.solverCalls);
    }
    {
        SubFeedback fb(feedback, p2, 1.0);
        solveConfiguration("boat alone", setup.boatBodies(), setup.hydroOptions(false),
                           setup.scattering.get(), &cache, fb, rep.provenance[2], rep.solverCalls);
    }
    rep.seconds = secondsSince(t0);
    return rep;
}

SeaCondition studySeaCondition(const Study& s)
{
    return makeSeaCondition(s.sea.name, s.sea.spectrum, s.sea.hs, s.sea.tp, s.sea.gamma,
                            s.sea.spreadingS, s.headings);
}

Statistic studyStatistic(const Study& s)
{
    return s.statistic == "rms" ? Statistic::Rms : Statistic::Significant;
}

OperatorLimits studyLimits(const Study& s)
{
    OperatorLimits limits = OperatorLimits::defaults();
    for (const auto& [name, value] : s.limits)
        limits.setEdge(name, value, studyStatistic(s), "study");
    return limits;
}

} // namespace davit
