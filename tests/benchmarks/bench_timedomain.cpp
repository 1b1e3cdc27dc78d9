// A 30-minute time-domain simulation of a pair (12 modes with the hydrodynamic cross terms):
// a 60 x 14 x 4.5 m barge and a 9 x 3 x 0.7 m boat 4 m off its starboard side, held alongside
// by a soft painter/fender spring (motion/alongside.h), zero speed, short-crested JONSWAP
// Hs 1.25 m Tp 7.5 s (cos^2 spreading in 15° steps: 11 directions x 200 frequencies), bow
// quartering μ = 150°, Δt = 0.05 s (36 000 RK4 steps), quadratic roll damping on both.
// The panel solution (coarse meshes, 40 frequencies) is set up once outside the timing;
// reported: the state-space fit, the excitation synthesis and the integration.
#include "base/feedback.h"
#include "base/units.h"
#include "hydro/bem/solver.h"
#include "mesh/generators.h"
#include "mesh/hydrostatics.h"
#include "mesh/lid.h"
#include "motion/alongside.h"
#include "motion/coefficients.h"
#include "timedomain/simulation.h"

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>

using namespace davit;

namespace {

struct PairSetup {
    HydroDatabase db;
    TimeDomainInput input;
};

TimeDomainBody freeBody(const PanelMesh& bem, double zG, double rxx, double ryy)
{
    const Hydrostatics h = computeHydrostatics(bem);
    const MassProperties mp = massFromDisplacement(h, 1025.0, zG, rxx, ryy, ryy);
    TimeDomainBody b;
    b.mass = rigidBodyMassMatrix(mp);
    b.stiffness = hydrostaticStiffness(h, mp, 1025.0, 9.80665);
    b.displacement = mp.mass;
    return b;
}

PairSetup& pair()
{
    static PairSetup s = [] {
        PairSetup p;
        const PanelMesh ship = prepareBodyForBem(makeBox(60, 14, 4.5, 4, 500)).mesh;
        const PanelMesh boat = prepareBodyForBem(makeBox(9, 3, 0.7, 0.6, 150)).mesh;
        const Eigen::Vector3d boatAt(0.0, -(7.0 + 4.0 + 1.5), 0.0);
        HydroOptions o;
        for (int i = 0; i < 40; ++i)
            o.omegas.push_back(0.1 + 2.9 * i / 39.0);
        for (int k = 0; k < 24; ++k)
            o.headings.push_back(k * kPi / 12.0);
        NullFeedback fb;
        const auto t0 = std::chrono::steady_clock::now();
        p.db = solveHydro({HydroBody{"ship", ship, Eigen::Vector3d::Zero(), 0.0},
                           HydroBody{"boat", boat, boatAt, 0.0}},
                          o, fb);
        std::printf("setup: panel method %.1f s (%d unknowns)\n",
                    std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(),
                    p.db.nUnknowns);
        TimeDomainInput& in = p.input;
        in.bodies = {freeBody(ship, 0.0, 0.35 * 14, 0.25 * 60), freeBody(boat, 0.0, 0.35 * 3, 2.2)};
        for (TimeDomainBody& b : in.bodies)
            b.quadraticRollDamping = 0.05 * b.mass(3, 3);
        Matrix6d k = Matrix6d::Zero();
        k(0, 0) = k(1, 1) = 2e3; // N/m: painter and fenders, soft
        k(5, 5) = 2e4;           // N m/rad
        in.couplingStiffness = alongsideCoupling(k, Eigen::Vector3d::Zero(), boatAt, 0.0);
        in.radiation = radiationTable(p.db);
        in.spectrum = WaveSpectrum::jonswap(1.25, 7.5);
        in.sea.meanHeading = degToRad(150.0);
        in.sea.spreading = DirectionalSpreading::cosine2s(1.0, degToRad(15.0));
        in.sea.nFrequencies = 200;
        in.sea.omegaMin = o.omegas.front();
        in.sea.omegaMax = o.omegas.back();
        const HydroDatabase* db = &p.db;
        in.excitation = [db](double omega, double mu) {
            const ExcitationCoefficients e =
                interpolateExcitation(*db, findHeading(*db, mu), omega);
            return Eigen::VectorXcd(e.froudeKrylov + e.diffraction);
        };
        in.duration = 1800.0;
        in.timeStep = 0.05;
        return p;
    }();
    return s;
}

} // namespace

static void BM_pairThirtyMinutes(benchmark::State& state)
{
    PairSetup& p = pair();
    for (auto _ : state) {
        NullFeedback fb;
        const TimeDomainResult r = simulate(p.input, fb);
        benchmark::DoNotOptimize(r.position.data());
        state.counters["modes"] = double(r.position.cols());
        state.counters["memory_pairs"] = double(r.memory.entries.size());
        state.counters["complex_states"] = r.memory.nComplexStates();
        state.counters["components"] =
            double(p.input.sea.nFrequencies * p.input.sea.spreading.offsets.size());
        state.counters["steps"] = double(r.time.size() - 1);
        state.counters["roll_ship_rms_deg"] = radToDeg(r.modeStatistics[3].rms);
        state.counters["roll_boat_rms_deg"] = radToDeg(r.modeStatistics[9].rms);
        state.counters["memory_s"] = r.timings.memory;
        state.counters["excitation_s"] = r.timings.excitation;
        state.counters["integration_s"] = r.timings.integration;
    }
}
BENCHMARK(BM_pairThirtyMinutes)->Iterations(1)->Unit(benchmark::kSecond);

BENCHMARK_MAIN();
