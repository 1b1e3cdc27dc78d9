#pragma once
// Small floating bodies solved with the project's panel method (core/hydro solveHydro) for the
// time-domain tests: a hemisphere (radius 5 m) and a box barge 20 x 8 x 2.5 m, free floating
// (m = ρ∇), on a uniform grid of 60 frequencies 0.05 .. 3.0 rad/s (Δω = 0.05 rad/s, so the
// memory resolves 2π/Δω = 126 s), with the ω -> ∞ limit A(∞), lids, symmetry. Each is solved
// once per test process.

#include "base/feedback.h"
#include "base/units.h"
#include "hydro/bem/solver.h"
#include "mesh/generators.h"
#include "mesh/hydrostatics.h"
#include "mesh/lid.h"

#include <vector>

namespace davit::test {

constexpr double kRho = 1025.0;
constexpr double kG = 9.80665;

inline std::vector<double> uniformOmegas(double w0, double w1, int n)
{
    std::vector<double> w;
    for (int i = 0; i < n; ++i)
        w.push_back(w0 + (w1 - w0) * i / (n - 1));
    return w;
}

struct SolvedBody {
    PanelMesh hull; ///< closed hull (wet + dry)
    PanelMesh bem;  ///< wet + lid
    Hydrostatics hydrostatics;
    HydroDatabase db;
};

inline SolvedBody solveBody(const PanelMesh& hull, const std::vector<double>& omegas,
                            const std::vector<double>& headings)
{
    SolvedBody s;
    s.hull = hull;
    s.bem = prepareBodyForBem(hull).mesh;
    s.hydrostatics = computeHydrostatics(s.bem);
    HydroOptions o;
    o.omegas = omegas;
    o.headings = headings;
    o.rho = kRho;
    o.g = kG;
    o.computeLimits = true;
    NullFeedback fb;
    s.db = solveHydro({HydroBody{"body", s.bem, Eigen::Vector3d::Zero(), 0.0}}, o, fb);
    return s;
}

inline const SolvedBody& hemisphereBody()
{
    static const SolvedBody s =
        solveBody(makeHemisphere(5.0, 500), uniformOmegas(0.05, 3.0, 60), {kPi});
    return s;
}

/// Box barge L 20, B 8, T 2.5, freeboard 2 m; headings 0..345° in 15° steps.
inline const SolvedBody& boxBody()
{
    static const SolvedBody s = [] {
        std::vector<double> headings;
        for (int k = 0; k < 24; ++k)
            headings.push_back(k * kPi / 12.0);
        return solveBody(makeBox(20.0, 8.0, 2.5, 2.0, 500), uniformOmegas(0.05, 3.0, 60), headings);
    }();
    return s;
}

} // namespace davit::test
