// davit-cli run STUDY --out DIR: the whole study, headless (issue 8).
#include "cli/cli.h"
#include "cli/plot_export.h"

#include "base/error.h"
#include "base/paths.h"
#include "base/units.h"
#include "base/version.h"
#include "ops/lar_parameters.h"
#include "study/pipeline.h"
#include "study/results_io.h"
#include "study/study.h"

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
    "speed x relative sea direction. Writes\n"
    "  DIR/polar/<parameter>_<alone|interaction|difference>.csv  speed_kn,heading_deg,value\n"
    "  DIR/polar/<parameter>_<config>.png and .svg                the polar plots\n"
    "  DIR/summary.json  parameters, units, statistic, sea state, maxima and where, provenance\n"
    "                    of every stage (panel solutions, motions, statistics, polar grids:\n"
    "                    computed or from the cache)\n"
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

    const Study study = readStudy(pos[0]);
    {
        std::error_code ec;
        if (fs::exists(*out, ec) && !fs::is_directory(*out, ec))
            throw InputError("--out '" + *out + "' exists and is not a folder", {}, {},
                             "give a folder for the results");
    }
    PipelineOptions options;
    if (!noCache)
        options.cachePath = cacheOpt ? fs::path(*cacheOpt) : defaultCachePath();
    TerminalFeedback feedback(quiet);
    const auto t0 = std::chrono::steady_clock::now();
    const StudyResults r = runStudy(study, options, feedback);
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
    summary["boat_position_m"] = {r.setup.boatPosition.x(), r.setup.boatPosition.y(),
                                  r.setup.boatPosition.z()};
    summary["surface_point_below_crane_tip_m"] = {r.setup.surfacePointBelowP.x(),
                                                  r.setup.surfacePointBelowP.y()};
    json params = json::array();
    int plots = 0;
    for (const PolarGrid& g : r.grids) {
        writePolarCsv(g, dir / "polar" / (polarFileStem(g) + ".csv"));
        if (!noPlots) {
            for (const char* ext : {".png", ".svg"})
                exportPolarPlot(g, dir / "polar" / (polarFileStem(g) + ext));
            plots += 2;
        }
        json p;
        p["parameter"] = g.parameter;
        p["label"] = g.label;
        p["unit"] = g.unit;
        p["configuration"] = g.configuration;
        p["statistic"] = g.statistic;
        p["summary"] = maximumOf(g);
        params.push_back(p);
    }
    summary["parameters"] = params;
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
