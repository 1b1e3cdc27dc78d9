#include "study/pipeline.h"

#include "base/error.h"
#include "base/log.h"
#include "base/units.h"
#include "base/version.h"
#include "hydro/bem/placement.h"
#include "motion/coefficients.h"
#include "ops/cell_flags.h"
#include "ops/limits.h"
#include "store/cache.h"
#include "store/content_hash.h"
#include "store/serialize.h"
#include "store/sqlite_db.h"
#include "study/invalidation.h"
#include "study/study_motions.h"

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

Vector6cd block(const Eigen::VectorXcd& xi, int body)
{
    return xi.segment<6>(6 * body);
}

// ---- cached results after the panel method (issue 9) ------------------------------------------

/// Version of the recipes below and of the code behind motions, statistics and grids: bump it
/// when solveCells / the motion model / the statistics compute differently for the same inputs
/// (a cached result of the old code would otherwise be reused).
constexpr int kResultRecipeVersion = 6; // 2: roll damping per frequency; alone = lines kept;
                                        // 3: encounter-frequency scattering (issue 16);
                                        // 4: appendage lift stiffness (issue 16);
                                        // 5: η(P) of the ship alone in every configuration, the
                                        // crane tip over the boat, free-floating configuration,
                                        // motion flags and cell flags (issue 17);
                                        // 6: restraint flags per body, external restraints
                                        // only (issue 17)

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
/// the launch-and-recovery parameters, g, the full sea state (incl. spreading and name, which
/// titles the grids) and the flags' inputs (Froude numbers follow from the speeds and the
/// vessel lengths in the motion keys; the linear-roll limits come from the closed hulls).
std::string larStatisticsKey(const std::array<std::string, 3>& motionKeys, const StudySetup& s,
                             const CellFlagInputs& flags)
{
    store::HashBuilder h("lar-statistics/v2");
    h.field("recipe").add(kResultRecipeVersion).field("davit").add(kVersion);
    for (const auto& k : motionKeys)
        h.field("motions").addKey(k);
    h.field("crane_tip").add(s.craneTip).field("lifting_point").add(s.liftingPoint);
    h.field("boat").add(s.boatPosition).add(s.boatYaw).field("g").add(s.study.g);
    const SeaStateSpec& sea = s.study.sea;
    h.field("sea").add(sea.name).add(sea.spectrum).add(sea.hs).add(sea.tp).add(sea.gamma);
    h.add(sea.spreadingS);
    h.field("froude").add(flags.shipFroude).add(flags.boatFroude);
    h.field("roll_limits").add(flags.shipRollLimit).add(flags.boatRollLimit);
    for (const auto& row : flags.instability) // follows from the motion keys; explicit anyway
        for (const SpeedInstability& u : row)
            h.field("static").add(static_cast<int>(u.reaches)).add(u.eigenvalue);
    return h.hex();
}

/// Key of the polar grids: the statistics, the statistic and the limits.
std::string polarGridsKey(const std::string& statisticsKey, const Study& st)
{
    store::HashBuilder h("polar-grids/v2");
    h.field("recipe").add(kResultRecipeVersion).field("davit").add(kVersion);
    h.field("statistics").addKey(statisticsKey).field("statistic").add(st.statistic);
    for (const auto& [name, value] : st.limits)
        h.field("limit").add(name).add(value);
    return h.hex();
}

/// The three panel problems of `setup` (pair, ship alone, boat alone), each from the cache
/// where stored; progress over [0, top] in shares of the cubic cost of each. `out` may be
/// null (database building keeps only the cache rows).
void solveProblems(const StudySetup& setup, store::Cache* cache, Feedback& feedback, double top,
                   std::array<HydroDatabase*, 3> out, std::vector<HydroProvenance>& provenance,
                   int& solverCalls)
{
    const double nShip = setup.ship.prepared.bem.nPanels(),
                 nBoat = setup.boat.prepared.bem.nPanels();
    const std::array<double, 3> cost = {std::pow(nShip + nBoat, 3), std::pow(nShip, 3) / 4,
                                        std::pow(nBoat, 3)};
    const double total = cost[0] + cost[1] + cost[2];
    provenance.resize(3);
    double from = 0.0;
    for (std::size_t k = 0; k < 3; ++k) {
        const HydroProblem problem = kHydroProblems[k];
        const double to = from + top * cost[k] / total;
        SubFeedback fb(feedback, from, to);
        HydroDatabase db = solveConfiguration(toString(problem), setup.bodies(problem),
                                              setup.hydroOptions(problem), setup.scattering.get(),
                                              cache, fb, provenance[k], solverCalls);
        if (out[k])
            *out[k] = std::move(db);
        from = to;
    }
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
                        Feedback& feedback, double from, double to, StudyResults& r,
                        bool singularIsNaN = false)
{
    const auto encode = [&](const CellMotions& c) {
        store::MotionCells m;
        m.speeds = st.speeds;
        m.headings = st.headings;
        m.omegas = st.omegas;
        m.nModes = sys.nModes();
        m.xi = c.xi;
        m.elevation = c.elevation;
        m.flags = c.flags;
        m.probeOmegas = c.probeOmegas;
        m.probeXi = c.probeXi;
        m.probeElevation = c.probeElevation;
        return store::encodeMotionCells(m);
    };
    const auto decode = [&](const store::Bytes& bytes, const std::string& what) {
        store::MotionCells m = store::decodeMotionCells(bytes, what);
        if (m.speeds != st.speeds || m.headings != st.headings || m.omegas != st.omegas ||
            m.nModes != sys.nModes() || m.flags.size() != m.nCells() ||
            m.probeOmegas != tailProbeFrequencies(st.omegas.back()))
            throw InputError("the cached " + what + " are for another grid", {}, {},
                             "they are recomputed");
        return CellMotions{std::move(m.xi),      std::move(m.elevation),
                           std::move(m.flags),   std::move(m.probeOmegas),
                           std::move(m.probeXi), std::move(m.probeElevation)};
    };
    CellMotions out = cachedResult<CellMotions>(
        "motions " + label, key, store::kBlobMotion, cache, r,
        [&] {
            ++r.motionSolves;
            return solveCells(sys, st, sea, feedback, from, to, singularIsNaN);
        },
        encode, decode);
    feedback.progress(to);
    return out;
}

/// Stage-1 input of the three configurations, on the study's ω grid or (`probes`) at the tail
/// probes above it. Parameter 2's η(P) is the ship-alone elevation below P in every
/// configuration (conventions.md: the boat is not in the water); the pair's gap elevation only
/// adds MotionFlag::GapResonant to the interaction cells (none at the probes).
LarInput larInput(const StudySetup& setup, const CellMotions& pair, const CellMotions& alone,
                  const CellMotions& free, bool probes)
{
    const Study& st = setup.study;
    LarInput in;
    in.speeds = st.speeds;
    in.headings = st.headings;
    in.omegas = probes ? pair.probeOmegas : st.omegas;
    in.g = st.g;
    if (std::isfinite(st.depth))
        for (double w : in.omegas)
            in.wavenumbers.push_back(waveNumber(w, st.g, st.depth));
    in.geometry.shipReference = Eigen::Vector3d::Zero();
    in.geometry.boatReference = setup.boatPosition;
    in.geometry.boatYaw = setup.boatYaw;
    in.geometry.craneTip = setup.craneTip;
    in.geometry.liftingPoint = setup.liftingPoint;
    in.allocate();
    LarMotionSet& inter = in.set(Configuration::Interaction);
    LarMotionSet& lines = in.set(Configuration::Alone);
    LarMotionSet& floating = in.set(Configuration::FreeFloating);
    const auto xi = [probes](const CellMotions& m) -> const std::vector<Eigen::VectorXcd>& {
        return probes ? m.probeXi : m.xi;
    };
    const auto eta = [probes](const CellMotions& m) -> const std::vector<Complex>& {
        return probes ? m.probeElevation : m.elevation;
    };
    const auto of = [&](Configuration c) -> const CellMotions& {
        return c == Configuration::Interaction ? pair : c == Configuration::Alone ? alone : free;
    };
    const auto& etaInter = eta(of(surfaceConfiguration(Configuration::Interaction)));
    const auto& etaLines = eta(of(surfaceConfiguration(Configuration::Alone)));
    const auto& etaFloating = eta(of(surfaceConfiguration(Configuration::FreeFloating)));
    for (LarMotionSet* m : {&inter, &lines, &floating})
        m->flags.assign(in.nCells(), 0);
    for (std::size_t c = 0; c < in.nCells(); ++c) {
        inter.ship[c] = block(xi(pair)[c], 0);
        inter.boat[c] = block(xi(pair)[c], 1);
        inter.surfaceElevationAtP[c] = etaInter[c];
        lines.ship[c] = block(xi(alone)[c], 0);
        lines.boat[c] = block(xi(alone)[c], 1);
        lines.surfaceElevationAtP[c] = etaLines[c];
        floating.ship[c] = block(xi(free)[c], 0);
        floating.boat[c] = block(xi(free)[c], 1);
        floating.surfaceElevationAtP[c] = etaFloating[c];
        if (probes)
            continue;
        inter.flags[c] = pair.flags[c];
        if (std::abs(pair.elevation[c]) > kGapAmplification)
            inter.flags[c] |= MotionFlag::GapResonant;
        lines.flags[c] = alone.flags[c];
        floating.flags[c] = free.flags[c];
    }
    return in;
}

/// Motions -> transfer functions -> statistics and flags -> grids (everything after the panel
/// method), each stage from the cache (or, for the motions, from the previous run in `r`) when
/// its key is stored.
void motionsAndStatistics(StudyResults& r, store::Cache* cache, Feedback& feedback)
{
    const Study& st = r.setup.study;
    const SeaCondition sea = studySeaCondition(st);
    auto t0 = Clock::now();
    feedback.stage("motions");
    const ConfigurationSystems sys =
        makeConfigurationSystems(r.setup, r.pair, r.shipAlone, r.boatAlone, r.warnings);
    r.flagInputs.instability = staticInstabilities(sys, st.speeds, r.warnings);
    const std::string aloneKey = r.provenance[1].key + r.provenance[2].key;
    const std::vector<const StudyVessel*> vessels = {&r.setup.ship, &r.setup.boat};
    const std::array<std::string, 3> motionKeys = {
        motionKey(r.provenance[0].key, sys.pair, vessels, st),
        motionKey(aloneKey, sys.alone, vessels, st), motionKey(aloneKey, sys.free, vessels, st)};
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
        const CellMotions alone =
            cachedCells("alone", sys.alone, motionKeys[1], cache, st, sea, feedback, 0.90, 0.94, r);
        // The free-floating boat is an extra view: a cell singular without the lines (no
        // restoring in surge, sway, yaw at ω_e -> 0) is NaN with a warning, not a failed run.
        const CellMotions free = cachedCells("free_floating", sys.free, motionKeys[2], cache, st,
                                             sea, feedback, 0.94, 0.98, r, true);
        const std::size_t nw = st.omegas.size();
        std::size_t singular = 0;
        for (std::size_t c = 0; c < free.xi.size(); c += nw) // a singular cell: NaN at every ω
            singular += !free.xi[c].allFinite() && !free.xi[c + nw - 1].allFinite();
        if (singular > 0)
            r.warnings.push_back(
                "free_floating: the motions of " + std::to_string(singular) + " of " +
                std::to_string(free.xi.size() / nw) +
                " (speed, heading) cells are singular (the free boat has no restoring in surge, "
                "sway or yaw at an encounter frequency near 0) and are left as NaN; give the "
                "boat external_stiffness (its helm) to see them");
        r.transfer = computeLarTransferFunctions(larInput(r.setup, pair, alone, free, false));
        r.probeTransfer = computeLarTransferFunctions(larInput(r.setup, pair, alone, free, true));
        r.secondsMotions = secondsSince(t0);
    }

    t0 = Clock::now();
    feedback.stage("statistics");
    const std::string statisticsKey = larStatisticsKey(motionKeys, r.setup, r.flagInputs);
    r.statistics = cachedResult<LarStatistics>(
        "statistics", statisticsKey, store::kBlobStatistics, cache, r,
        [&] {
            LarStatistics s = computeLarStatistics(r.transfer, sea);
            s.doubts = computeCellDoubts(r.transfer, s, sea, r.flagInputs, &r.probeTransfer);
            return s;
        },
        &store::encodeLarStatistics, &store::decodeLarStatistics);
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

const PolarGrid& StudyResults::grid(const std::string& parameter,
                                    const std::string& configuration) const
{
    for (const PolarGrid& g : grids)
        if (g.parameter == parameter && g.configuration == configuration)
            return g;
    throw InputError("no polar grid for this parameter and configuration",
                     parameter + " / " + configuration, {},
                     "use a parameter name of docs/cli.md and alone, interaction, free_floating "
                     "or difference");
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

StudyResults runStudy(const Study& study, const PipelineOptions& options, Feedback& feedback,
                      const VesselOverrides& vessels)
{
    StudyResults r;
    feedback.stage("preparing vessels and meshes");
    r.setup = prepareStudy(study, StabilityRule::Require, vessels);
    r.warnings = r.setup.warnings;
    r.cachePath = options.cachePath;
    r.cacheReadOnly = options.cacheReadOnly;
    std::optional<store::Cache> cache = openCache(r);
    store::Cache* c = cache ? &*cache : nullptr;

    const auto t0 = Clock::now();
    solveProblems(r.setup, c, feedback, 0.8, {&r.pair, &r.shipAlone, &r.boatAlone}, r.provenance,
                  r.solverCalls);
    r.secondsHydro = secondsSince(t0);
    for (const HydroDatabase* db : {&r.pair, &r.shipAlone, &r.boatAlone})
        for (const auto& w : db->checks.warnings)
            r.warnings.push_back(w);
    r.flagInputs = cellFlagInputs(r.setup, r.warnings);
    motionsAndStatistics(r, c, feedback);
    return r;
}

void recomputeStatistics(StudyResults& r, const Study& study, Feedback& feedback)
{
    const StudyInputs ran{r.setup.study, r.setup.ship.vessel, r.setup.boat.vessel};
    if (invalidation(ran, {study, ran.ship, ran.boat}) > Invalidation::Statistics)
        throw InputError("only the sea state, statistic and limits may change for a quick "
                         "recompute",
                         {}, {}, "run the whole study (runStudy)");
    r.setup.study = study;
    r.warnings = r.setup.warnings;
    std::optional<store::Cache> cache = openCache(r);
    motionsAndStatistics(r, cache ? &*cache : nullptr, feedback);
}

void recomputeGrids(StudyResults& r, const Study& study)
{
    const StudyInputs ran{r.setup.study, r.setup.ship.vessel, r.setup.boat.vessel};
    if (invalidation(ran, {study, ran.ship, ran.boat}) > Invalidation::Limits)
        throw InputError("only the statistic and the limits may change for a new drawing of the "
                         "grids",
                         {}, {}, "recompute the statistics (recomputeStatistics) or run the study");
    const auto t0 = Clock::now();
    const OperatorLimits limits = studyLimits(study); // throws before anything changes
    std::vector<PolarGrid> grids = allLarPolarGrids(r.statistics, studyStatistic(study), &limits);
    r.setup.study = study;
    r.grids = std::move(grids);
    for (ResultProvenance& p : r.resultProvenance) {
        if (p.stage != "polar grids")
            continue;
        const auto stats = std::find_if(r.resultProvenance.begin(), r.resultProvenance.end(),
                                        [](const auto& q) { return q.stage == "statistics"; });
        if (stats != r.resultProvenance.end())
            p.key = polarGridsKey(stats->key, study);
        p.source = "computed";
        p.seconds = secondsSince(t0);
        p.storedSeconds = 0.0;
    }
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
    solveProblems(setup, &cache, feedback, 1.0, {nullptr, nullptr, nullptr}, rep.provenance,
                  rep.solverCalls);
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
