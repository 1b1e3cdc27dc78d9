// davit-cli simulate STUDY: one cell of a study in the time domain (issue 21, phase 2).
#include "cli/cli.h"

#include "base/error.h"
#include "base/paths.h"
#include "base/units.h"
#include "study/pipeline.h"
#include "study/study.h"
#include "study/study_simulation.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

namespace davit::cli {
namespace {

namespace fs = std::filesystem;

const char* kUsage =
    "Usage: davit-cli simulate STUDY.davit --speed-kn S --heading-deg MU --duration T --seed N\n"
    "                          --out DIR [--linear] [--dt DT]\n"
    "                          [--configuration interaction|alone|free_floating]\n"
    "                          [--components N] [--cache FILE | --no-cache] [--quiet]\n"
    "\n"
    "Simulates one cell (speed S, relative sea direction MU, both among the study's) in the\n"
    "time domain: Cummins' equations of the pair (interaction, default), of the two vessels\n"
    "alone (the boat held by its lines) or alone with the boat free-floating (no lines), with\n"
    "the forward-speed model of the cell, in an irregular sea realised from the\n"
    "study's spectrum and spreading with seed N, for T seconds with step DT (default 0.05 s).\n"
    "Roll damping is quadratic and the roll restoring the hull's GZ curve unless --linear.\n"
    "The study's panel solutions come from the cache (or are computed as by `run`).\n"
    "Writes\n"
    "  DIR/timeseries.csv   time, every mode of each vessel, the seven launch-and-recovery\n"
    "                       parameters, boat and ship roll, wave elevation\n"
    "  DIR/statistics.json  per parameter: time_domain {rms, significant, max, limit,\n"
    "                       limit_exceedances} and frequency_domain {rms, significant} of the\n"
    "                       same cell and configuration\n"
    "--components N: wave components per direction (default 400).\n"
    "Cache: --cache FILE, else $DAVIT_CACHE, else ~/.cache/davit/cache.sqlite.";

/// A required number option (UsageError naming it when absent).
double required(Args& args, const std::string& name, const Range& range)
{
    const auto v = args.number(name, range);
    if (!v)
        throw UsageError(name + " is required");
    return *v;
}

SimulationRequest parseRequest(Args& args)
{
    SimulationRequest q;
    q.speed = knotsToMs(required(args, "--speed-kn", kSpeedKnRange));
    q.heading = degToRad(required(args, "--heading-deg", kHeadingRange));
    const auto duration = args.number("--duration");
    if (!duration)
        throw UsageError("--duration is required");
    q.duration = *duration;
    const auto seed = args.number("--seed");
    if (!seed)
        throw UsageError("--seed is required");
    if (!(*seed >= 0.0 && *seed <= 9007199254740992.0 && std::floor(*seed) == *seed))
        throw InputError("--seed must be a whole number", std::to_string(*seed), "0 .. 2^53",
                         "give e.g. --seed 1");
    q.seed = static_cast<std::uint64_t>(*seed);
    if (const auto dt = args.number("--dt"))
        q.timeStep = *dt;
    if (const auto n = args.number("--components")) {
        if (!(*n >= 1.0 && *n <= 10000.0 && std::floor(*n) == *n))
            throw InputError("--components must be a whole number", std::to_string(*n),
                             "1 .. 10000", "give e.g. --components 400");
        q.nFrequencies = static_cast<int>(*n);
    }
    q.linear = args.flag("--linear");
    if (const auto c = args.option("--configuration")) {
        std::string names;
        for (Configuration k : kConfigurations) {
            if (*c == toString(k)) {
                q.configuration = k;
                return q;
            }
            names += std::string(names.empty() ? "" : "|") + toString(k);
        }
        throw InputError("--configuration '" + *c + "' is unknown", *c, names,
                         "give --configuration " + names);
    }
    return q;
}

int runSimulate(Args& args)
{
    const bool quiet = quietRequested(args);
    const auto out = args.option("--out");
    const auto cacheOpt = args.option("--cache");
    const bool noCache = args.flag("--no-cache");
    const SimulationRequest request = parseRequest(args);
    const auto pos = args.finish();
    if (pos.size() != 1)
        throw UsageError("give exactly one study file");
    if (!out)
        throw UsageError("--out DIR is required");
    if (noCache && cacheOpt)
        throw UsageError("--cache and --no-cache exclude each other");

    const Study study = readStudy(pos[0]);
    checkSimulationRequest(study, request); // before any panel solve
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
    StudyResults results;
    {
        SubFeedback sub(feedback, 0.0, 0.5);
        results = runStudy(study, options, sub);
    }
    StudySimulation sim;
    {
        SubFeedback sub(feedback, 0.5, 1.0);
        sim = simulateStudyCell(results, request, sub);
    }
    writeSimulationFiles(sim, study, fs::path(*out));
    if (!quiet) {
        std::printf("davit-cli simulate: %.4g kn, μ = %.4g°, %s, %s: %zu samples of %.4g s in "
                    "%s/timeseries.csv, statistics.json; %d memory states; %.1f s\n",
                    msToKnots(request.speed), radToDeg(request.heading),
                    toString(request.configuration), request.linear ? "linear" : "nonlinear roll",
                    sim.result.time.size(), request.timeStep, out->c_str(),
                    sim.result.memory.nComplexStates(), sim.seconds);
        for (const auto& w : sim.warnings)
            std::printf("  warning: %s\n", w.c_str());
    }
    return 0;
}

} // namespace

DAVIT_CLI_COMMAND({"simulate",
                   "simulate one cell of a study in the time domain (time series, statistics)",
                   kUsage, &runSimulate});

} // namespace davit::cli
