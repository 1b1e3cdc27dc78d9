// davit-cli run STUDY --out DIR: the whole study, headless (issue 8): a study session
// (study/study_session.h) run once, the same session the GUI shows.
#include "cli/cli.h"
#include "cli/plot_export.h"

#include "base/error.h"
#include "base/paths.h"
#include "base/units.h"
#include "base/version.h"
#include "motion/forward_speed.h"
#include "ops/cell_flags.h"
#include "ops/lar_parameters.h"
#include "ops/limits.h"
#include "study/pipeline.h"
#include "study/results_io.h"
#include "study/study.h"
#include "study/study_session.h"

#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

namespace davit::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const char* kUsage =
    "Usage: davit-cli run STUDY.davit --out DIR [--cache FILE | --no-cache] [--no-plots] "
    "[--quiet]\n"
    "\n"
    "Runs a study end to end: panel-method solutions of the pair and of each vessel alone\n"
    "(from the cache when possible), motions, and the launch-and-recovery statistics over\n"
    "speed x relative sea direction. Configurations: alone (no interaction, boat held by its\n"
    "lines), interaction, free_floating (no interaction, no lines); difference = interaction\n"
    "- alone. Writes\n"
    "  DIR/polar/<parameter>_<configuration>.csv  speed_kn,heading_deg,value,flags\n"
    "  DIR/polar/<parameter>_<configuration>.png and .svg   the polar plots\n"
    "  DIR/polar/operability_<alone|interaction|free_floating>.csv|png|svg  every limit holds:\n"
    "                    utilisation (largest value/limit), operable, governing limit, flags\n"
    "  DIR/summary.json  parameters, units, statistic, sea state, maxima and where, flagged\n"
    "                    cells with reasons, operability, crane placement, provenance of every\n"
    "                    stage (panel solutions, motions, statistics, polar grids)\n"
    "Cache: --cache FILE, else $DAVIT_CACHE, else ~/.cache/davit/cache.sqlite.";

json maximumOf(const PolarGrid& g)
{
    double best = -INFINITY;
    long bi = -1, bj = -1;
    int finite = 0;
    for (long i = 0; i < g.values.rows(); ++i)
        for (long j = 0; j < g.values.cols(); ++j) {
            const double v = g.values(i, j);
            if (!std::isfinite(v))
                continue;
            ++finite;
            if (v > best) {
                best = v;
                bi = i;
                bj = j;
            }
        }
    json m;
    m["cells"] = g.values.size();
    m["finite_cells"] = finite;
    if (bi >= 0) {
        m["max"] = best;
        m["at_speed_kn"] =
            std::round(msToKnots(g.speeds[static_cast<std::size_t>(bi)]) * 1e6) / 1e6;
        m["at_heading_deg"] =
            std::round(radToDeg(g.headings[static_cast<std::size_t>(bj)]) * 1e6) / 1e6;
    }
    if (g.limit > 0) {
        int over = 0;
        for (long i = 0; i < g.values.rows(); ++i)
            for (long j = 0; j < g.values.cols(); ++j)
                over += g.values(i, j) > g.limit;
        m["limit"] = g.limit;
        m["cells_over_limit"] = over;
    }
    return m;
}

json vec(const Eigen::Vector3d& v)
{
    return {v.x(), v.y(), v.z()};
}

double rounded(double v)
{
    return std::round(v * 1e6) / 1e6;
}

/// The flagged cells of a grid: counts per flag and every flagged cell with its reasons.
json flagsOf(const PolarGrid& g)
{
    json f;
    int flagged = 0;
    json byFlag = json::object();
    for (const CellFlagInfo& i : cellFlagInfos())
        byFlag[i.name] = 0;
    json cells = json::array();
    for (long i = 0; i < g.values.rows(); ++i)
        for (long j = 0; j < g.values.cols(); ++j) {
            const std::uint16_t bits = g.flagsAt(i, j);
            if (!bits)
                continue;
            ++flagged;
            json names = json::array();
            for (const CellFlagInfo& info : cellFlagInfos())
                if (bits & static_cast<std::uint16_t>(info.flag)) {
                    byFlag[info.name] = byFlag[info.name].get<int>() + 1;
                    names.push_back(info.name);
                }
            cells.push_back(
                {{"speed_kn", rounded(msToKnots(g.speeds[static_cast<std::size_t>(i)]))},
                 {"heading_deg", rounded(radToDeg(g.headings[static_cast<std::size_t>(j)]))},
                 {"flags", names},
                 {"reasons", g.noteAt(i, j)}});
        }
    f["flagged_cells"] = flagged;
    f["by_flag"] = byFlag;
    f["cells"] = cells;
    return f;
}

json craneOf(const StudySetup& s)
{
    const CranePlacement& c = s.crane;
    json j;
    j["tip_m"] = vec(c.tip);
    j["lifting_point_m"] = vec(c.liftingPoint);
    j["horizontal_offset_m"] = c.horizontalOffset;
    j["over_the_lifting_point"] = c.horizontalOffset <= 0.05;
    j["pinned"] = c.pinned;
    j["side_served"] = c.sideServed;
    j["within_reach"] = c.withinReach;
    if (c.pedestal)
        j["pedestal_m"] = vec(*c.pedestal);
    if (std::isfinite(c.reachNeeded))
        j["reach_needed_m"] = c.reachNeeded;
    j["warnings"] = c.warnings;
    return j;
}

json definitions()
{
    json d;
    json configs = json::array();
    for (Configuration c : kConfigurations)
        configs.push_back({{"name", toString(c)}, {"title", configurationTitle(c)}});
    configs.push_back({{"name", "difference"}, {"title", configurationTitle("difference")}});
    d["configurations"] = configs;
    json flags = json::array();
    for (const CellFlagInfo& i : cellFlagInfos())
        flags.push_back({{"name", i.name}, {"meaning", i.meaning}});
    d["cell_flags"] = flags;
    d["cell_flag_thresholds"] = {{"share_of_m0", kShareThreshold},
                                 {"gap_band_share_of_m0", kGapDominance},
                                 {"gap_amplification", kGapAmplification},
                                 {"froude_number", kMaxValidFroudeNumber}};
    return d;
}

/// polar/operability_<configuration>.csv|png|svg and their summary (the session's maps).
json writeOperability(const StudySession& session, const fs::path& dir, bool plots)
{
    const OperatorLimits limits = session.limits();
    std::vector<OperabilityMap> maps;
    std::vector<PolarGrid> grids;
    for (Configuration c : kConfigurations) {
        OperabilityView v = session.operability(c, session.statistic());
        maps.push_back(std::move(v.map));
        grids.push_back(std::move(v.utilisation));
    }
    json out = json::array();
    for (std::size_t k = 0; k < maps.size(); ++k) {
        const std::string stem = "operability_" + grids[k].configuration;
        writeOperabilityCsv(maps[k], grids[k], limits, dir / "polar" / (stem + ".csv"));
        json files = json::array({"polar/" + stem + ".csv"});
        if (plots)
            for (const char* ext : {".png", ".svg"}) {
                exportPolarPlot(grids[k], grids, dir / "polar" / (stem + ext));
                files.push_back("polar/" + stem + ext);
            }
        json governing = json::object();
        for (long i = 0; i < maps[k].governing.size(); ++i) {
            const int p = maps[k].governing.data()[i];
            if (p >= 0) {
                const char* name = larParameters()[static_cast<std::size_t>(p)].name;
                governing[name] = governing.value(name, 0) + 1;
            }
        }
        out.push_back({{"configuration", grids[k].configuration},
                       {"title", configurationTitle(grids[k].configuration)},
                       {"statistic", grids[k].statistic},
                       {"operable_fraction", maps[k].operableFraction},
                       {"governing_cells", governing},
                       {"flags", flagsOf(grids[k])},
                       {"files", files}});
    }
    return out;
}

int runRun(Args& args)
{
    const bool quiet = quietRequested(args);
    const auto out = args.option("--out");
    const auto cacheOpt = args.option("--cache");
    const bool noCache = args.flag("--no-cache");
    const bool noPlots = args.flag("--no-plots");
    const auto pos = args.finish();
    if (pos.size() != 1)
        throw UsageError("give exactly one study file");
    if (!out)
        throw UsageError("--out DIR is required");
    if (noCache && cacheOpt)
        throw UsageError("--cache and --no-cache exclude each other");

    StudySession session(readStudy(pos[0]));
    const Study& study = session.study();
    {
        std::error_code ec;
        if (fs::exists(*out, ec) && !fs::is_directory(*out, ec))
            throw InputError("--out '" + *out + "' exists and is not a folder", {}, {},
                             "give a folder for the results");
    }
    PipelineOptions options;
    if (!noCache)
        options.cachePath = cacheOpt ? fs::path(*cacheOpt) : defaultCachePath();
    session.setOptions(options);
    TerminalFeedback feedback(quiet);
    const auto t0 = std::chrono::steady_clock::now();
    session.update(feedback, true); // the GUI's Study > Run, headless
    const StudyResults& r = *session.results();
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    const fs::path dir(*out);
    fs::create_directories(dir / "polar");
    json summary;
    summary["davit_version"] = std::string(kVersion);
    summary["study"] = fs::absolute(pos[0]).string();
    summary["name"] = study.name;
    summary["statistic"] = study.statistic;
    summary["sea_state"] = r.statistics.seaState;
    summary["wave_energy_coverage"] = r.statistics.waveEnergyCoverage;
    summary["conventions"] =
        "heading_deg = relative sea direction mu: direction the waves travel from the ship's x "
        "axis counter-clockwise; 0 following, 90 from starboard, 180 head seas, 270 from port. "
        "Speeds in knots. e^{i omega t}. Statistic of the response over the spectrum integrated "
        "over absolute wave frequency.";
    summary["boat_position_m"] = vec(r.setup.boatPosition);
    summary["crane"] = craneOf(r.setup);
    summary["surface_point_below_crane_tip_m"] = {r.setup.surfacePointBelowP.x(),
                                                  r.setup.surfacePointBelowP.y()};
    summary["gap_surface_point_m"] = {r.setup.gapSurfacePoint.x(), r.setup.gapSurfacePoint.y()};
    summary["definitions"] = definitions();
    json params = json::array();
    int plots = 0;
    for (const PolarGrid& g : r.grids) {
        writePolarCsv(g, dir / "polar" / (polarFileStem(g) + ".csv"));
        if (!noPlots) {
            for (const char* ext : {".png", ".svg"})
                exportPolarPlot(g, r.grids, dir / "polar" / (polarFileStem(g) + ext));
            plots += 2;
        }
        json p;
        p["parameter"] = g.parameter;
        p["label"] = g.label;
        p["unit"] = g.unit;
        p["configuration"] = g.configuration;
        p["configuration_title"] = configurationTitle(g.configuration);
        p["statistic"] = g.statistic;
        p["summary"] = maximumOf(g);
        p["flags"] = flagsOf(g);
        params.push_back(p);
    }
    summary["parameters"] = params;
    summary["operability"] = writeOperability(session, dir, !noPlots);
    if (!noPlots)
        plots += 2 * kConfigurationCount;
    json prov = json::array();
    for (const auto& p : r.provenance)
        prov.push_back({{"configuration", p.configuration},
                        {"key", p.key},
                        {"frequencies_from_cache", p.fromCache},
                        {"frequencies_computed", p.computed},
                        {"seconds", p.seconds}});
    summary["hydrodynamics"] = prov;
    summary["solver_calls"] = r.solverCalls;
    // Where motions, statistics and polar grids came from ("computed", "from cache").
    json results = json::array();
    for (const auto& p : r.resultProvenance)
        results.push_back({{"stage", p.stage},
                           {"key", p.key},
                           {"source", p.source},
                           {"seconds", p.seconds},
                           {"stored_seconds", p.storedSeconds}});
    summary["results"] = results;
    summary["motion_solves"] = r.motionSolves;
    summary["cache"] = options.cachePath.string();
    summary["timings_s"] = {{"total", seconds},
                            {"hydro", r.secondsHydro},
                            {"motions", r.secondsMotions},
                            {"statistics", r.secondsStatistics}};
    summary["warnings"] = r.warnings;
    writeFileAtomically(dir / "summary.json", summary.dump(2) + "\n");
    if (!quiet)
        std::printf("davit-cli run: %zu polar grids (%d plots) in %s/polar, summary.json; %d "
                    "panel-method frequencies solved, %.1f s\n",
                    r.grids.size(), plots, dir.string().c_str(), r.solverCalls, seconds);
    if (!quiet) {
        for (const auto& p : r.provenance)
            std::printf("  panel solution %-10s %d frequencies from cache, %d computed\n",
                        p.configuration.c_str(), p.fromCache, p.computed);
        for (const auto& p : r.resultProvenance)
            std::printf("  %-25s %s (%.2f s)\n", p.stage.c_str(), p.source.c_str(), p.seconds);
    }
    return 0;
}

} // namespace

DAVIT_CLI_COMMAND({"run", "run a study end to end into a folder (polar grids, plots, summary)",
                   kUsage, &runRun});

} // namespace davit::cli
