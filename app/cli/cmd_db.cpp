// davit-cli db: the results cache and hydrodynamic database (core/store).
//   db build | info | export | prune | check | clear

#include "cli/cli.h"

#include "base/error.h"
#include "hydro/io/hydro_files.h"
#include "store/cache.h"
#include "study/pipeline.h"
#include "study/study.h"

#include <algorithm>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <optional>

using namespace davit;
namespace fs = std::filesystem;

namespace {

constexpr const char* kUsage =
    "Usage: davit-cli db SUBCOMMAND [--cache FILE] [--read-only]\n"
    "\n"
    "The cache holds every panel solution (one row per wave frequency), motion result and\n"
    "polar grid, keyed by a hash of what it depends on. Location: --cache FILE, else\n"
    "$DAVIT_CACHE, else $XDG_CACHE_HOME/davit/cache.sqlite (~/.cache/davit/cache.sqlite).\n"
    "Every entry carries a checksum: a damaged one is recomputed when it is needed. A cache that\n"
    "cannot be written (or --read-only) is used read-only: its entries are served, nothing is\n"
    "stored. A damaged file is moved aside to FILE.corrupt-<time> and replaced.\n"
    "\n"
    "Subcommands:\n"
    "  build STUDY [--omega-e-min W] [--omega-e-max W] [--omega-e-step W] [--quiet]\n"
    "                                compute the panel solutions (pair and each vessel alone)\n"
    "                                so that motions at any speed (0-30 kn), relative sea\n"
    "                                direction (15 deg steps) and wave frequency of the study\n"
    "                                follow without new solves; encounter frequencies default\n"
    "                                to 0.05-5.0 rad/s by 0.05 (the wave frequencies\n"
    "                                0.10-2.0 rad/s are always added). Resumable: Ctrl-C or a "
    "crash\n"
    "                                keeps every finished frequency\n"
    "  info                          what is stored: runs, frequencies, blobs, sizes\n"
    "  export KEY|latest --format csv|wamit --out DIR\n"
    "                                write a hydrodynamic run (KEY or a unique prefix of >= 6\n"
    "                                characters; 'latest' = most recently completed run)\n"
    "  prune --max-age-days N        drop entries not used for N days\n"
    "  prune --max-size-mb N         drop least-recently-used entries until <= N MB\n"
    "  check                         integrity, schema and checksum of every entry (exit 1 on\n"
    "                                problems, or when a damaged file had to be moved aside)\n"
    "  clear                         remove every entry\n"
    "\n"
    "--read-only                     open the cache without changing it (info, check, export)\n"
    "\n"
    "Exit codes: 0 ok, 1 bad input or a failed check, 2 usage error.";

std::string humanBytes(std::int64_t bytes)
{
    char buf[32];
    const double b = static_cast<double>(bytes);
    if (b < 1024.0)
        std::snprintf(buf, sizeof buf, "%" PRId64 " B", bytes);
    else if (b < 1024.0 * 1024.0)
        std::snprintf(buf, sizeof buf, "%.1f KiB", b / 1024.0);
    else if (b < 1024.0 * 1024.0 * 1024.0)
        std::snprintf(buf, sizeof buf, "%.1f MiB", b / (1024.0 * 1024.0));
    else
        std::snprintf(buf, sizeof buf, "%.2f GiB", b / (1024.0 * 1024.0 * 1024.0));
    return buf;
}

std::string isoTime(std::int64_t t)
{
    if (t <= 0)
        return "-";
    const std::time_t tt = static_cast<std::time_t>(t);
    std::tm tm{};
    gmtime_r(&tt, &tm);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d %H:%M", &tm);
    return buf;
}

/// --cache FILE and --read-only, taken out of the arguments by runDb before the subcommand is
/// looked for.
std::optional<std::string> g_cacheOption;
bool g_readOnly = false;

store::Cache openCache()
{
    store::CacheOptions o;
    o.readOnly = g_readOnly;
    return store::Cache::open(store::resolveCachePath(g_cacheOption), o);
}

/// "" or " (read-only: REASON)".
std::string accessNote(const store::Cache& cache)
{
    return cache.isReadOnly() ? " (read-only: " + cache.readOnlyReason() + ")" : std::string();
}

int runBuild(cli::Args& args)
{
    const bool quiet = cli::quietRequested(args);
    DatabaseRanges ranges;
    if (const auto v = args.number("--omega-e-min"))
        ranges.omegaEMin = *v;
    if (const auto v = args.number("--omega-e-max"))
        ranges.omegaEMax = *v;
    if (const auto v = args.number("--omega-e-step"))
        ranges.omegaEStep = *v;
    const auto positional = args.finish();
    if (positional.size() != 1)
        throw cli::UsageError("db build needs one study file");
    if (!(ranges.omegaEMin > 0.0 && ranges.omegaEMax > ranges.omegaEMin && ranges.omegaEStep > 0.0))
        throw cli::UsageError("need 0 < --omega-e-min < --omega-e-max and --omega-e-step > 0");
    const Study study = readStudy(positional.front());
    PipelineOptions options;
    options.cachePath = store::resolveCachePath(g_cacheOption);
    cli::TerminalFeedback feedback(quiet);
    const DatabaseReport r = buildDatabase(study, ranges, options, feedback);
    std::printf("hydrodynamic database in %s: %zu frequencies %.3g-%.3g rad/s x %d headings\n",
                options.cachePath.string().c_str(), r.omegas.size(),
                r.omegas.empty() ? 0.0 : r.omegas.front(), r.omegas.empty() ? 0.0 : r.omegas.back(),
                r.nHeadings);
    for (const auto& p : r.provenance)
        std::printf("  %-11s key %s: %d from cache, %d computed (%.1f s)\n",
                    p.configuration.c_str(), p.key.substr(0, 16).c_str(), p.fromCache, p.computed,
                    p.seconds);
    std::printf("panel-method frequencies solved: %d, wall time %.1f s\n", r.solverCalls,
                r.seconds);
    return 0;
}

int runInfo(cli::Args& args)
{
    args.finish();
    auto cache = openCache();
    const auto info = cache.info();
    std::printf("cache:     %s%s\n", info.path.string().c_str(), accessNote(cache).c_str());
    std::printf("schema:    version %d\n", info.schemaVersion);
    std::printf("file size: %s (payload %s, free %s)\n", humanBytes(info.fileBytes).c_str(),
                humanBytes(info.payloadBytes()).c_str(), humanBytes(info.freeBytes).c_str());
    std::printf("hydrodynamic runs: %" PRId64 " (%" PRId64 " complete), %" PRId64
                " frequency rows, %s\n",
                info.hydroRuns, info.hydroRunsComplete, info.hydroFrequencies,
                humanBytes(info.hydroBytes).c_str());
    const auto runs = cache.hydroRuns();
    if (!runs.empty()) {
        std::printf("  %-16s %-8s %5s %-17s %10s  %-16s %s\n", "key", "state", "freqs",
                    "omega [rad/s]", "size", "last used (UTC)", "description");
        for (const auto& r : runs) {
            char range[40] = "-";
            if (r.nFrequencies > 0)
                std::snprintf(range, sizeof range, "%.3g .. %.3g", r.omegaMin, r.omegaMax);
            std::printf("  %-16s %-8s %5" PRId64 " %-17s %10s  %-16s %s\n",
                        r.key.substr(0, 16).c_str(), r.complete ? "complete" : "partial",
                        r.nFrequencies, range, humanBytes(r.bytes).c_str(),
                        isoTime(r.lastUsed).c_str(), r.description.c_str());
        }
    }
    std::printf("result blobs:");
    if (info.blobs.empty())
        std::printf(" none\n");
    else
        std::printf("\n");
    for (const auto& b : info.blobs)
        std::printf("  %-12s %8" PRId64 " entries %10s\n", b.kind.c_str(), b.count,
                    humanBytes(b.bytes).c_str());
    return 0;
}

int runExport(cli::Args& args)
{
    const auto format = args.option("--format").value_or("csv");
    const auto out = args.option("--out");
    const auto positional = args.finish();
    if (positional.size() != 1)
        throw cli::UsageError("db export needs one KEY (or 'latest')");
    if (!out)
        throw cli::UsageError("db export needs --out DIR");
    if (format != "csv" && format != "wamit")
        throw cli::UsageError("--format must be csv or wamit, got '" + format + "'");
    auto cache = openCache();
    const std::string key = cache.resolveHydroKey(positional.front());
    const auto db = cache.loadHydroDatabase(key);
    const auto run = cache.hydroRun(key);
    if (!db && run && run->hasRunData)
        throw InputError("the run data of run " + key.substr(0, 16) + " in " +
                             cache.path().string() + " is damaged",
                         key, {},
                         "recompute the run (davit-cli run or db build with the same inputs "
                         "replaces it), or drop it with davit-cli db clear");
    if (!db)
        throw InputError("the run " + key.substr(0, 16) + " has no run data yet", key, {},
                         "finish the run first (it was interrupted before its first row)");
    if (run && static_cast<std::int64_t>(db->frequencies.size()) != run->nFrequencies)
        throw InputError("run " + key.substr(0, 16) + " in " + cache.path().string() + " has " +
                             std::to_string(run->nFrequencies -
                                            static_cast<std::int64_t>(db->frequencies.size())) +
                             " damaged frequency rows (named above); the export would lack them",
                         key, {},
                         "recompute the run (davit-cli run or db build with the same inputs "
                         "replaces damaged rows), or drop it with davit-cli db clear");
    const fs::path dir(*out);
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec)
        throw FileError(dir.string(), 0, "cannot create the export folder: " + ec.message(),
                        "choose a writable folder with --out DIR");
    // The writers of hydro/io (each file written to a temporary and renamed when complete).
    // Hydrostatics are not part of a cached run: hydrostatics.csv and davit.hst are left out.
    if (format == "csv") {
        writeAddedMassCsv(dir / "added_mass.csv", *db);
        writeDampingCsv(dir / "damping.csv", *db);
        if (db->addedMassZero.size() > 0 || db->addedMassInfinity.size() > 0)
            writeAddedMassLimitsCsv(dir / "added_mass_limits.csv", *db);
        writeExcitationCsv(dir / "excitation.csv", *db);
    } else {
        writeWamitFiles(dir / "davit", *db, {});
    }
    davit::HydroRunInfo info;
    info.commandLine = "davit-cli db export " + key + " --format " + format;
    info.settings = {{"cache", cache.path().string()},
                     {"cache_key", key},
                     {"description", run ? run->description : std::string()},
                     {"complete", run && run->complete ? "yes" : "no"},
                     {"metadata", run ? run->metadata : std::string()}};
    writeRunJson(dir / "run.json", *db, info);
    std::printf("exported run %s (%zu frequencies%s) as %s to %s\n", key.substr(0, 16).c_str(),
                db->frequencies.size(), run && run->complete ? "" : ", partial run", format.c_str(),
                dir.string().c_str());
    return 0;
}

int runPrune(cli::Args& args)
{
    store::PruneOptions o;
    o.maxAgeDays = args.number("--max-age-days");
    if (const auto mb = args.number("--max-size-mb")) {
        if (*mb < 0)
            throw cli::UsageError("--max-size-mb must be >= 0");
        o.maxBytes = static_cast<std::int64_t>(std::llround(*mb * 1024.0 * 1024.0));
    }
    args.finish();
    if (!o.maxAgeDays && !o.maxBytes)
        throw cli::UsageError("db prune needs --max-age-days N or --max-size-mb N");
    auto cache = openCache();
    const auto r = cache.prune(o);
    std::printf("removed %" PRId64 " hydrodynamic runs and %" PRId64 " result blobs (%s)\n",
                r.hydroRunsRemoved, r.blobsRemoved, humanBytes(r.bytesRemoved).c_str());
    return 0;
}

int runCheck(cli::Args& args)
{
    args.finish();
    auto cache = openCache();
    const std::string path = cache.path().string();
    const auto report = cache.check();
    for (const auto& p : report.problems)
        std::fprintf(stderr, "%s: %s\n", path.c_str(), p.c_str());
    if (cache.setAsidePath()) {
        // The damage was found and dealt with at open; it is still a failed check.
        std::fprintf(stderr,
                     "davit-cli: error: the cache %s was damaged (%s): moved it to %s and created "
                     "a fresh cache\n",
                     path.c_str(), cache.setAsideReason().c_str(),
                     cache.setAsidePath()->string().c_str());
        return 1;
    }
    if (report.ok()) {
        std::printf("%s: ok%s\n", path.c_str(), accessNote(cache).c_str());
        return 0;
    }
    std::fprintf(stderr,
                 "davit-cli: error: the cache %s has %zu problem(s) (%" PRId64
                 " damaged entries, recomputed when needed); 'davit-cli db clear' starts "
                 "afresh\n",
                 path.c_str(), report.problems.size(), report.damagedEntries);
    return 1;
}

int runClear(cli::Args& args)
{
    args.finish();
    auto cache = openCache();
    const auto before = cache.info();
    cache.clear();
    std::printf("cleared %s (%" PRId64 " runs, %s)\n", cache.path().string().c_str(),
                before.hydroRuns, humanBytes(before.payloadBytes()).c_str());
    return 0;
}

int runDb(cli::Args& args)
{
    g_cacheOption = args.option("--cache");
    g_readOnly = args.flag("--read-only");
    auto& tokens = args.tokens();
    const auto it = std::find_if(tokens.begin(), tokens.end(),
                                 [](const std::string& t) { return t.empty() || t[0] != '-'; });
    if (it == tokens.end())
        throw cli::UsageError("db needs a subcommand");
    const std::string sub = *it;
    tokens.erase(it);
    if (sub == "build")
        return runBuild(args);
    if (sub == "info")
        return runInfo(args);
    if (sub == "export")
        return runExport(args);
    if (sub == "prune")
        return runPrune(args);
    if (sub == "check")
        return runCheck(args);
    if (sub == "clear")
        return runClear(args);
    throw cli::UsageError("unknown db subcommand '" + sub + "'");
}

} // namespace

DAVIT_CLI_COMMAND({"db", "the results cache and hydrodynamic database", kUsage, &runDb});
