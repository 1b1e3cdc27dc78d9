#pragma once
// Internal to core/hydro/green: the per-(K, h) tables of the fast finite-depth Green function
// (finite_depth_green.h explains the split W = 2KF + C1 + C2 near, propagating + E far).
// A table holds a smooth real function f(R, s) and its derivatives f_R, f_s on 2-D Chebyshev
// patches: bands in R (found through a lookup table), each divided uniformly in s.

#include <vector>

namespace davit::green {

inline constexpr int kFdN = 10; ///< Chebyshev coefficients per direction of a patch

using FdV4 = double __attribute__((vector_size(32)));

struct alignas(64) FdPatch {
    double x0 = 0, xScale = 0, y0 = 0, yScale = 0;
    FdV4 c[kFdN * kFdN]; ///< lanes: f, f_R, f_s, 0
};

struct FdBand {
    double r0 = 0, r1 = 0; ///< R range
    int m = 1;             ///< patches in s
    int offset = 0;        ///< index of its first patch
    double invDs = 0;      ///< m / (sMax − sMin)
};

struct FdTable {
    double rMin = 0, rMax = 0, sMin = 0, sMax = 0;
    std::vector<FdBand> bands;
    std::vector<int> lut; ///< band of the start of each lookup cell
    double lutScale = 0;  ///< cells per metre
    std::vector<FdPatch> patches;

    /// f, f_R, f_s at rMin <= R <= rMax, sMin <= s <= sMax (clamped).
    void eval(double R, double s, double out[3]) const;
};

/// A function as a separable sum f(R, s) = Σ_j a_j(R) b_j(s) (e.g. a quadrature rule in μ:
/// a_j = J0(μ_j R), b_j = w_j D(μ_j, s)); the table fitter needs only a, a' and b, b'.
class SeparableSum {
public:
    virtual ~SeparableSum() = default;
    virtual int size() const = 0;
    virtual void rowR(double R, double* a, double* da) const = 0;
    virtual void colS(double s, double* b, double* db) const = 0;
};

/// Fits `table` to f on [rMin, rMax] × [sMin, sMax]: bands of width <= bandWidth, each split
/// in s (from m0 patches, doubling) and in R until f, f_R, f_s at 6 × 6 check points between
/// the nodes of every patch are within tol0, tol1, tol1 (absolute). Throws InternalError when
/// a band narrower than 1e-4 (rMax − rMin) still fails.
void fitTable(FdTable& table, const SeparableSum& f, double rMin, double rMax, double sMin,
              double sMax, double bandWidth, int m0, double tol0, double tol1);

} // namespace davit::green
