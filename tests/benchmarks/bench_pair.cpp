// The frigate + RHIB demo pair (resources/demo/demo.davit: RHIB 1.5 m off the starboard side,
// lids on both, set up exactly as the study pipeline does) solved at a few frequencies of the
// demo grid: seconds per frequency split into wave assembly, LU and solves (HydroTimings), with
// the run's one-off Rankine assembly and limits reported separately. Peak memory: run under
// /usr/bin/time -v. Arguments: number of frequencies (taken evenly from the demo grid) and the
// gap damping ε (0 = off).
#include "base/feedback.h"
#include "hydro/bem/solver.h"
#include "study/pipeline.h"
#include "study/study.h"

#include <benchmark/benchmark.h>

#include <chrono>

using namespace davit;

static void BM_demoPair(benchmark::State& state)
{
    const Study study = readStudy(std::string(DAVIT_RESOURCES) + "/demo/demo.davit");
    const StudySetup setup = prepareStudy(study);
    HydroOptions options = setup.hydroOptions(true);
    const int nF = static_cast<int>(state.range(0));
    const std::vector<double> all = setup.hydroOmegas;
    options.omegas.clear();
    for (int k = 0; k < nF; ++k)
        options.omegas.push_back(all[(all.size() - 1) * (2 * k + 1) / (2 * nF)]);
    options.gapDamping = 0.01 * static_cast<double>(state.range(1));
    for (auto _ : state) {
        Feedback fb;
        const HydroDatabase db = solveHydro(setup.pairBodies(), options, fb);
        const auto& t = db.timings;
        const double f = t.nFrequencies;
        state.counters["unknowns"] = db.nUnknowns;
        state.counters["gap_panels"] = db.nGapPanels;
        state.counters["headings"] = static_cast<double>(db.headings.size());
        state.counters["rankine_s"] = t.rankine;
        state.counters["limits_s"] = t.limits;
        state.counters["assembly_s_per_freq"] = t.waveAssembly / f;
        state.counters["lu_s_per_freq"] = t.factorisation / f;
        state.counters["solves_s_per_freq"] = t.solves / f;
        state.counters["per_freq_s"] = (t.waveAssembly + t.factorisation + t.solves) / f;
        state.counters["total_s"] = t.total;
    }
}
BENCHMARK(BM_demoPair)->Args({3, 0})->Iterations(1)->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
