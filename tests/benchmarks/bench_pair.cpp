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

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <string>

using namespace davit;

namespace {

double processCpuSeconds()
{
    rusage u{};
    getrusage(RUSAGE_SELF, &u);
    return double(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
           1e-6 * double(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

/// Process CPU time (all threads; robust to other load) at each frequency's start and at the
/// end of its wave assembly (solveHydro reports progress p0 + 0.8 (p1 − p0) after the last
/// assembly block, p0 = 0.1 + 0.9 f / nF).
class CpuMarks final : public Feedback {
public:
    explicit CpuMarks(int nF) : m_nF(nF) {}
    std::vector<double> start, assemblyEnd;
    void stage(std::string_view text) override
    {
        if (text.rfind("ω =", 0) == 0)
            start.push_back(processCpuSeconds());
    }
    void progress(double fraction) override
    {
        const int f = static_cast<int>(start.size()) - 1;
        if (f < 0)
            return;
        const double p0 = 0.1 + 0.9 * f / m_nF, p1 = 0.1 + 0.9 * (f + 1) / m_nF;
        if (std::abs(fraction - (p0 + 0.8 * (p1 - p0))) < 1e-9 && assemblyEnd.size() < start.size())
            assemblyEnd.push_back(processCpuSeconds());
    }

private:
    int m_nF;
};

} // namespace

static void BM_demoPair(benchmark::State& state)
{
    const Study study = readStudy(std::string(DAVIT_RESOURCES) + "/demo/demo.davit");
    const StudySetup setup = prepareStudy(study);
    HydroOptions options = setup.hydroOptions(HydroProblem::Pair);
    const int nF = static_cast<int>(state.range(0));
    const std::vector<double> all = setup.hydroOmegas;
    options.omegas.clear();
    for (int k = 0; k < nF; ++k)
        options.omegas.push_back(all[(all.size() - 1) * (2 * k + 1) / (2 * nF)]);
    options.gapDamping = 0.01 * static_cast<double>(state.range(1)); // 5: ε = 0.05
    for (auto _ : state) {
        CpuMarks fb(nF);
        std::vector<double> end;
        options.onFrequency = [&](const HydroFrequencyResult&) {
            end.push_back(processCpuSeconds());
        };
        const HydroDatabase db = solveHydro(setup.bodies(HydroProblem::Pair), options, fb);
        double cpuAsm = 0, cpuRest = 0;
        for (int f = 0; f < nF && f < int(fb.assemblyEnd.size()) && f < int(end.size()); ++f) {
            cpuAsm += fb.assemblyEnd[std::size_t(f)] - fb.start[std::size_t(f)];
            cpuRest += end[std::size_t(f)] - fb.assemblyEnd[std::size_t(f)];
            std::printf("omega %.3f: CPU assembly %.2f s, LU + solves %.2f s\n",
                        options.omegas[std::size_t(f)],
                        fb.assemblyEnd[std::size_t(f)] - fb.start[std::size_t(f)],
                        end[std::size_t(f)] - fb.assemblyEnd[std::size_t(f)]);
        }
        state.counters["cpu_assembly_per_freq"] = cpuAsm / nF;
        state.counters["cpu_lu_solves_per_freq"] = cpuRest / nF;
        const auto& t = db.timings;
        const double f = t.nFrequencies;
        int failed = 0;
        for (const auto& fr : db.frequencies)
            failed += !fr.ok;
        state.counters["failed"] = failed;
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
BENCHMARK(BM_demoPair)->Args({3, 0})->Args({3, 5})->Iterations(1)->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
