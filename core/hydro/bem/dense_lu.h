#pragma once
// Dense LU solve with partial pivoting by LAPACK (OpenBLAS), in mixed precision by default.
//
// Mixed precision (the method of LAPACK's zcgesv/dsgesv; Buttari, Dongarra, Langou et al.,
// "Mixed precision iterative refinement techniques for the solution of dense linear systems",
// Int. J. High Perf. Comput. Appl. 21, 2007): factorise() keeps the double matrix A and
// factorises a single-precision copy (cgetrf / sgetrf, about twice the rate of zgetrf / dgetrf
// and half the memory traffic). solve() starts from the single-precision solution and refines it
// with residuals r = b − A x computed in double (zgemm / dgemm):
//   x ← x + A_s⁻¹ r   until, for every right-hand side, ‖r‖∞ <= ‖x‖∞ ‖A‖∞ ε √n
// (ε = 2⁻⁵³, the stopping test of zcgesv; then x has the backward error of a double LU solve)
// for at most 30 corrections. It falls back to a double factorisation (zgetrf / dgetrf of the
// kept matrix, automatically, once and for good) when
//   - the single copy is singular, or over/underflows (the copy is scaled by a power of two so
//     that max |a_ij| ~ 1, and each residual likewise, so only a dynamic range beyond single
//     precision's ~1e±38 triggers this),
//   - the condition estimate of the single factors is worse than 1e-6 (refinement would
//     converge too slowly to pay: each correction divides the error by ~1/(cond · 6e-8)),
//   - refinement stalls (a correction reduces ‖r‖ by less than half) or does not converge,
//   - a correction is not finite.
// Double only: setPrecision(LuPrecision::Double) or the environment variable DAVIT_LU=double
// (for comparisons); systems smaller than 128 unknowns are always solved in double.
//
// Memory: mixed precision keeps the double matrix (n² · sizeof(Scalar)) and the single factors
// (n² · sizeof(Scalar) / 2): for complex n² · 24 bytes instead of n² · 16 (384 MB instead of
// 256 MB at n = 4000). After a fallback the single copy is freed.
//
// The matrix is column-major (Eigen default). One factorisation serves any number of
// right-hand sides. Measured on this machine in tests/benchmarks/bench_bem.cpp (BM_zgetrf,
// BM_mixedLu); LAPACK was measured faster than Eigen::PartialPivLU.

#include <Eigen/Core>

#include <complex>
#include <cstdint>
#include <vector>

namespace davit::bem {

enum class LuPrecision {
    Automatic, ///< mixed precision with refinement, double when needed (default)
    Double,    ///< always a double-precision factorisation
};

/// Counters over every DenseLu in the process (atomic; for benchmarks and diagnostics).
struct DenseLuStatistics {
    std::int64_t factorisations = 0;      ///< factorise() calls with n > 0
    std::int64_t mixedFactorisations = 0; ///< of which factorised in single precision
    std::int64_t fallbacks = 0;           ///< single-precision factorisations replaced by double
    std::int64_t solves = 0;              ///< solve() calls refined in mixed precision
    std::int64_t corrections = 0;         ///< refinement corrections over those solves
    int maxCorrections = 0;               ///< most corrections in one solve
};
DenseLuStatistics denseLuStatistics();
void resetDenseLuStatistics();

template <typename Scalar> class DenseLu {
public:
    using Matrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

    /// Chooses mixed or double precision for the next factorise() (default Automatic; the
    /// environment variable DAVIT_LU=double overrides Automatic).
    void setPrecision(LuPrecision p) { m_precision = p; }
    LuPrecision precision() const { return m_precision; }

    /// Factorises `a` (moved in). When `transposed` is true, solve() solves aᵀ x = b instead
    /// (lets the caller assemble rows of the system as contiguous columns).
    /// Throws NumericalError when the matrix is exactly singular or holds NaN/Inf.
    void factorise(Matrix&& a, bool transposed = false);
    /// Reciprocal condition number estimate in the 1-norm of the stored matrix (LAPACK xGECON on
    /// the factors in use, with the 1-norm of the double matrix), in [0, 1]. From the single
    /// factors it is accurate to the usual factor of a few as long as it is above 1e-6; below
    /// that the double factors are used.
    double reciprocalCondition() const { return m_rcond; }
    /// Solves in place: b (n x nrhs) becomes the solution. Not for concurrent calls on one
    /// object (a fallback to double precision happens inside solve()).
    void solve(Matrix& b) const;
    int size() const { return static_cast<int>(m_a.rows()); }
    /// True while the factors in use are single precision (refined solves).
    bool isMixed() const { return m_mixed; }
    /// Refinement corrections of the last solve() (0 in double precision, or when the single
    /// precision solution already passed the test).
    int lastCorrections() const { return m_lastCorrections; }
    /// Hands the stored matrix (original or factors) back to the caller and leaves the object
    /// empty, keeping its single-precision buffer for the next factorise() of the same size:
    /// a caller that factorises one matrix per frequency reuses both allocations (no
    /// first-touch page faults per frequency).
    Matrix release()
    {
        Matrix a = std::move(m_a);
        m_a.resize(0, 0);
        m_pivots.clear();
        m_mixed = false;
        m_rcond = 0.0;
        return a;
    }
    void clear()
    {
        m_a.resize(0, 0);
        m_low.resize(0, 0);
        m_pivots.clear();
        m_mixed = false;
    }

private:
    using Real = typename Eigen::NumTraits<Scalar>::Real;
    using LowScalar =
        std::conditional_t<Eigen::NumTraits<Scalar>::IsComplex, std::complex<float>, float>;
    using LowMatrix = Eigen::Matrix<LowScalar, Eigen::Dynamic, Eigen::Dynamic>;

    void factoriseDouble() const;
    bool refine(Matrix& b) const;

    // Mutable: a fallback inside solve() replaces the single factors by double ones.
    mutable Matrix m_a;      ///< the double matrix (mixed), or its LU factors (double)
    mutable LowMatrix m_low; ///< single-precision LU factors of m_scale · a (mixed)
    mutable std::vector<int> m_pivots, m_lowPivots;
    mutable double m_rcond = 0.0;
    mutable bool m_mixed = false;
    mutable int m_lastCorrections = 0;
    double m_anorm1 = 0.0;  ///< 1-norm of the stored matrix
    double m_anormOp = 0.0; ///< ∞-norm of the operator solved (a or aᵀ)
    double m_scale = 1.0;   ///< power of two applied to the single copy
    bool m_transposed = false;
    LuPrecision m_precision = LuPrecision::Automatic;
};

extern template class DenseLu<double>;
extern template class DenseLu<std::complex<double>>;

} // namespace davit::bem
