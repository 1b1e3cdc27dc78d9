#include "hydro/bem/dense_lu.h"

#include "base/error.h"
#include "hydro/bem/workspace.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

// Fortran LAPACK / BLAS prototypes (reference LAPACK / OpenBLAS, gfortran calling convention
// with hidden string lengths).
extern "C" {
void zgetrf_(const int* m, const int* n, std::complex<double>* a, const int* lda, int* ipiv,
             int* info);
void zgetrs_(const char* trans, const int* n, const int* nrhs, const std::complex<double>* a,
             const int* lda, const int* ipiv, std::complex<double>* b, const int* ldb, int* info,
             std::size_t transLen);
void zgecon_(const char* norm, const int* n, const std::complex<double>* a, const int* lda,
             const double* anorm, double* rcond, std::complex<double>* work, double* rwork,
             int* info, std::size_t normLen);
void dgetrf_(const int* m, const int* n, double* a, const int* lda, int* ipiv, int* info);
void dgetrs_(const char* trans, const int* n, const int* nrhs, const double* a, const int* lda,
             const int* ipiv, double* b, const int* ldb, int* info, std::size_t transLen);
void dgecon_(const char* norm, const int* n, const double* a, const int* lda, const double* anorm,
             double* rcond, double* work, int* iwork, int* info, std::size_t normLen);
void cgetrf_(const int* m, const int* n, std::complex<float>* a, const int* lda, int* ipiv,
             int* info);
void cgetrs_(const char* trans, const int* n, const int* nrhs, const std::complex<float>* a,
             const int* lda, const int* ipiv, std::complex<float>* b, const int* ldb, int* info,
             std::size_t transLen);
void cgecon_(const char* norm, const int* n, const std::complex<float>* a, const int* lda,
             const float* anorm, float* rcond, std::complex<float>* work, float* rwork, int* info,
             std::size_t normLen);
void sgetrf_(const int* m, const int* n, float* a, const int* lda, int* ipiv, int* info);
void sgetrs_(const char* trans, const int* n, const int* nrhs, const float* a, const int* lda,
             const int* ipiv, float* b, const int* ldb, int* info, std::size_t transLen);
void sgecon_(const char* norm, const int* n, const float* a, const int* lda, const float* anorm,
             float* rcond, float* work, int* iwork, int* info, std::size_t normLen);
void zgemm_(const char* ta, const char* tb, const int* m, const int* n, const int* k,
            const std::complex<double>* alpha, const std::complex<double>* a, const int* lda,
            const std::complex<double>* b, const int* ldb, const std::complex<double>* beta,
            std::complex<double>* c, const int* ldc, std::size_t taLen, std::size_t tbLen);
void dgemm_(const char* ta, const char* tb, const int* m, const int* n, const int* k,
            const double* alpha, const double* a, const int* lda, const double* b, const int* ldb,
            const double* beta, double* c, const int* ldc, std::size_t taLen, std::size_t tbLen);
}

namespace davit::bem {

namespace {

using cd = std::complex<double>;
using cf = std::complex<float>;

constexpr int kMixedMinSize = 128;      // below: double (nothing to gain)
constexpr int kMaxCorrections = 30;     // as zcgesv's ITERMAX
constexpr double kMinMixedRcond = 1e-6; // below: refinement too slow, factorise in double
constexpr double kStallRatio = 0.5;     // a correction must at least halve the residual excess

// ---- LAPACK / BLAS overloads
void getrf(int n, double* a, int* ipiv, int& info)
{
    dgetrf_(&n, &n, a, &n, ipiv, &info);
}
void getrf(int n, cd* a, int* ipiv, int& info)
{
    zgetrf_(&n, &n, a, &n, ipiv, &info);
}
void getrf(int n, float* a, int* ipiv, int& info)
{
    sgetrf_(&n, &n, a, &n, ipiv, &info);
}
void getrf(int n, cf* a, int* ipiv, int& info)
{
    cgetrf_(&n, &n, a, &n, ipiv, &info);
}
void getrs(char t, int n, int nrhs, const double* a, const int* ipiv, double* b, int& info)
{
    dgetrs_(&t, &n, &nrhs, a, &n, ipiv, b, &n, &info, 1);
}
void getrs(char t, int n, int nrhs, const cd* a, const int* ipiv, cd* b, int& info)
{
    zgetrs_(&t, &n, &nrhs, a, &n, ipiv, b, &n, &info, 1);
}
void getrs(char t, int n, int nrhs, const float* a, const int* ipiv, float* b, int& info)
{
    sgetrs_(&t, &n, &nrhs, a, &n, ipiv, b, &n, &info, 1);
}
void getrs(char t, int n, int nrhs, const cf* a, const int* ipiv, cf* b, int& info)
{
    cgetrs_(&t, &n, &nrhs, a, &n, ipiv, b, &n, &info, 1);
}
double gecon(int n, const double* a, double anorm)
{
    std::vector<double> work(static_cast<std::size_t>(4 * n));
    std::vector<int> iwork(static_cast<std::size_t>(n));
    double rcond = 0.0;
    int info = 0;
    const char norm = '1';
    dgecon_(&norm, &n, a, &n, &anorm, &rcond, work.data(), iwork.data(), &info, 1);
    return info == 0 ? rcond : 0.0;
}
double gecon(int n, const cd* a, double anorm)
{
    std::vector<cd> work(static_cast<std::size_t>(2 * n));
    std::vector<double> rwork(static_cast<std::size_t>(2 * n));
    double rcond = 0.0;
    int info = 0;
    const char norm = '1';
    zgecon_(&norm, &n, a, &n, &anorm, &rcond, work.data(), rwork.data(), &info, 1);
    return info == 0 ? rcond : 0.0;
}
double gecon(int n, const float* a, double anorm)
{
    std::vector<float> work(static_cast<std::size_t>(4 * n));
    std::vector<int> iwork(static_cast<std::size_t>(n));
    float rcond = 0.0f;
    const float an = static_cast<float>(anorm);
    int info = 0;
    const char norm = '1';
    sgecon_(&norm, &n, a, &n, &an, &rcond, work.data(), iwork.data(), &info, 1);
    return info == 0 ? double(rcond) : 0.0;
}
double gecon(int n, const cf* a, double anorm)
{
    std::vector<cf> work(static_cast<std::size_t>(2 * n));
    std::vector<float> rwork(static_cast<std::size_t>(2 * n));
    float rcond = 0.0f;
    const float an = static_cast<float>(anorm);
    int info = 0;
    const char norm = '1';
    cgecon_(&norm, &n, a, &n, &an, &rcond, work.data(), rwork.data(), &info, 1);
    return info == 0 ? double(rcond) : 0.0;
}
/// c ← c − op(a) x  (a n×n, x and c n×k).
void residualUpdate(char t, int n, int k, const double* a, const double* x, double* c)
{
    const char nt = 'N';
    const double alpha = -1.0, beta = 1.0;
    dgemm_(&t, &nt, &n, &k, &n, &alpha, a, &n, x, &n, &beta, c, &n, 1, 1);
}
void residualUpdate(char t, int n, int k, const cd* a, const cd* x, cd* c)
{
    const char nt = 'N';
    const cd alpha = -1.0, beta = 1.0;
    zgemm_(&t, &nt, &n, &k, &n, &alpha, a, &n, x, &n, &beta, c, &n, 1, 1);
}

// ---- magnitudes
inline double magnitude(double x)
{
    return std::abs(x);
}
inline double magnitude(const cd& z)
{
    // √(x² + y²) directly (several times faster than std::hypot), hypot only where the squares
    // could over- or underflow.
    const double m = std::max(std::abs(z.real()), std::abs(z.imag()));
    if (m > 1e150 || m < 1e-150)
        return std::hypot(z.real(), z.imag());
    return std::sqrt(z.real() * z.real() + z.imag() * z.imag());
}
/// Largest |real| or |imaginary| component (what decides single-precision over/underflow).
inline double component(double x)
{
    return std::abs(x);
}
inline double component(const cd& z)
{
    return std::max(std::abs(z.real()), std::abs(z.imag()));
}
/// Power of two 2^-e with max component · 2^-e in [0.5, 1); 0 for a zero column.
double powerOfTwoScale(double maxComponent)
{
    if (!(maxComponent > 0.0))
        return 0.0;
    int e = 0;
    std::frexp(maxComponent, &e);
    return std::ldexp(1.0, -e);
}

bool doubleForcedByEnvironment()
{
    const char* v = std::getenv("DAVIT_LU");
    return v != nullptr && std::strcmp(v, "double") == 0;
}

// ---- process-wide statistics
struct AtomicStatistics {
    std::atomic<std::int64_t> factorisations{0}, mixed{0}, fallbacks{0}, solves{0}, corrections{0};
    std::atomic<int> maxCorrections{0};
};
AtomicStatistics& statistics()
{
    static AtomicStatistics s;
    return s;
}
void recordSolve(int corrections)
{
    AtomicStatistics& s = statistics();
    ++s.solves;
    s.corrections += corrections;
    int prev = s.maxCorrections.load();
    while (prev < corrections && !s.maxCorrections.compare_exchange_weak(prev, corrections)) {
    }
}

} // namespace

DenseLuStatistics denseLuStatistics()
{
    const AtomicStatistics& s = statistics();
    DenseLuStatistics out;
    out.factorisations = s.factorisations.load();
    out.mixedFactorisations = s.mixed.load();
    out.fallbacks = s.fallbacks.load();
    out.solves = s.solves.load();
    out.corrections = s.corrections.load();
    out.maxCorrections = s.maxCorrections.load();
    return out;
}

void resetDenseLuStatistics()
{
    AtomicStatistics& s = statistics();
    s.factorisations = 0;
    s.mixed = 0;
    s.fallbacks = 0;
    s.solves = 0;
    s.corrections = 0;
    s.maxCorrections = 0;
}

template <typename Scalar> void DenseLu<Scalar>::factorise(Matrix&& a, bool transposed)
{
    DAVIT_ASSERT(a.rows() == a.cols());
    m_a = std::move(a);
    m_lowPivots.clear(); // m_low keeps its allocation for reuse (release())
    m_transposed = transposed;
    m_mixed = false;
    m_lastCorrections = 0;
    const int n = static_cast<int>(m_a.rows());
    m_pivots.assign(static_cast<std::size_t>(n), 0);
    if (n == 0) {
        m_rcond = 1.0;
        return;
    }
    // One pass: finiteness, 1-norm (column sums), ∞-norm (row sums), largest component.
    std::vector<double> rowSums(static_cast<std::size_t>(n), 0.0);
    double colMax = 0.0, compMax = 0.0;
    bool finite = true;
    for (int j = 0; j < n; ++j) {
        const Scalar* col = m_a.data() + static_cast<std::ptrdiff_t>(j) * n;
        double s = 0.0, cm = 0.0;
        for (int i = 0; i < n; ++i) {
            const double m = magnitude(col[i]);
            s += m;
            rowSums[static_cast<std::size_t>(i)] += m;
            cm = std::max(cm, component(col[i]));
        }
        finite = finite && std::isfinite(s);
        colMax = std::max(colMax, s);
        compMax = std::max(compMax, cm);
    }
    if (!finite)
        throw NumericalError("influence matrix holds NaN or Inf before factorisation", {}, {},
                             "check the mesh for degenerate panels");
    const double rowMax = *std::max_element(rowSums.begin(), rowSums.end());
    // 1-norm of the stored matrix (the one factorised; cond(aᵀ) in the 1-norm when transposed,
    // which is cond(a) in the infinity norm: either is a fair measure of ill-conditioning).
    m_anorm1 = colMax;
    m_anormOp = transposed ? colMax : rowMax;
    ++statistics().factorisations;

    const bool wantMixed = n >= kMixedMinSize && m_precision == LuPrecision::Automatic &&
                           !doubleForcedByEnvironment() && compMax > 0.0;
    if (wantMixed) {
        m_scale = powerOfTwoScale(compMax);
        if (m_low.rows() != n || m_low.cols() != n) {
            m_low.resize(n, n);
            adviseHugePages(m_low.data(), sizeof(LowScalar) * std::size_t(n) * std::size_t(n));
        }
        m_low = (m_a * Scalar(m_scale)).template cast<LowScalar>();
        m_lowPivots.assign(static_cast<std::size_t>(n), 0);
        int info = 0;
        getrf(n, m_low.data(), m_lowPivots.data(), info);
        if (info < 0)
            throw InternalError("LAPACK getrf (single): illegal argument " + std::to_string(-info));
        // Condition estimate of the single factors with the norm of the scaled double matrix
        // (exact: the scale is a power of two).
        const double rc = info == 0 ? gecon(n, m_low.data(), m_anorm1 * m_scale) : 0.0;
        if (info == 0 && rc >= kMinMixedRcond) {
            m_rcond = rc;
            m_mixed = true;
            ++statistics().mixed;
            return;
        }
        // Singular in single precision (zero pivot, perhaps from underflow) or too
        // ill-conditioned for refinement to pay: factorise in double.
        ++statistics().fallbacks;
    }
    factoriseDouble();
}

template <typename Scalar> void DenseLu<Scalar>::factoriseDouble() const
{
    m_low.resize(0, 0);
    m_lowPivots.clear();
    m_mixed = false;
    const int n = static_cast<int>(m_a.rows());
    int info = 0;
    getrf(n, m_a.data(), m_pivots.data(), info);
    if (info > 0)
        throw NumericalError("influence matrix is singular (zero pivot " + std::to_string(info) +
                                 ")",
                             {}, {}, "check the mesh for duplicate or degenerate panels");
    if (info < 0)
        throw InternalError("LAPACK getrf: illegal argument " + std::to_string(-info));
    m_rcond = gecon(n, m_a.data(), m_anorm1);
}

// Iterative refinement (see the header). Returns false, with b unchanged, when the solve must be
// done in double precision.
template <typename Scalar> bool DenseLu<Scalar>::refine(Matrix& b) const
{
    const int n = static_cast<int>(m_a.rows());
    const int k = static_cast<int>(b.cols());
    const char trans = m_transposed ? 'T' : 'N';
    const double cte = m_anormOp * std::numeric_limits<double>::epsilon() * 0.5 *
                       std::sqrt(static_cast<double>(n)); // ε = 2⁻⁵³ as LAPACK's dlamch('E')
    LowMatrix low(n, k);
    std::vector<double> colScale(static_cast<std::size_t>(k));
    // d ← A⁻¹ r in single precision; false if not finite.
    auto lowSolve = [&](const Matrix& r, Matrix& d) {
        for (int c = 0; c < k; ++c) {
            double cm = 0.0;
            for (int i = 0; i < n; ++i)
                cm = std::max(cm, component(r(i, c)));
            const double t = powerOfTwoScale(cm);
            colScale[static_cast<std::size_t>(c)] = t;
            low.col(c) = (r.col(c) * Scalar(t)).template cast<LowScalar>();
        }
        int info = 0;
        getrs(trans, n, k, m_low.data(), m_lowPivots.data(), low.data(), info);
        if (info != 0)
            throw InternalError("LAPACK getrs (single): illegal argument " + std::to_string(-info));
        for (int c = 0; c < k; ++c) {
            const double t = colScale[static_cast<std::size_t>(c)];
            if (t == 0.0)
                d.col(c).setZero();
            else
                d.col(c) = low.col(c).template cast<Scalar>() * Scalar(m_scale / t);
        }
        return d.allFinite();
    };
    Matrix x(n, k), d(n, k), r(n, k);
    if (!lowSolve(b, x))
        return false;
    double prevExcess = std::numeric_limits<double>::infinity();
    for (int it = 0;; ++it) {
        r = b;
        residualUpdate(trans, n, k, m_a.data(), x.data(), r.data());
        // Excess of the worst column over its stopping threshold ‖x‖∞ ‖A‖∞ ε √n.
        double excess = 0.0;
        for (int c = 0; c < k; ++c) {
            double rn = 0.0, xn = 0.0;
            for (int i = 0; i < n; ++i) {
                rn = std::max(rn, magnitude(r(i, c)));
                xn = std::max(xn, magnitude(x(i, c)));
            }
            const double lim = xn * cte;
            excess = std::max(excess, rn == 0.0 ? 0.0 : (lim > 0.0 ? rn / lim : 1e300));
        }
        if (!(excess <= 1e300))
            return false; // NaN residual
        if (excess <= 1.0) {
            m_lastCorrections = it;
            recordSolve(it);
            b = x;
            return true;
        }
        if (it == kMaxCorrections || (it > 0 && excess > kStallRatio * prevExcess))
            return false;
        prevExcess = excess;
        if (!lowSolve(r, d))
            return false;
        x += d;
    }
}

template <typename Scalar> void DenseLu<Scalar>::solve(Matrix& b) const
{
    const int n = static_cast<int>(m_a.rows());
    DAVIT_ASSERT(b.rows() == n);
    m_lastCorrections = 0;
    if (n == 0 || b.cols() == 0)
        return;
    if (m_mixed) {
        if (refine(b))
            return;
        // Refinement stalled or broke down: double factorisation from now on.
        ++statistics().fallbacks;
        factoriseDouble();
    }
    int info = 0;
    getrs(m_transposed ? 'T' : 'N', n, static_cast<int>(b.cols()), m_a.data(), m_pivots.data(),
          b.data(), info);
    if (info != 0)
        throw InternalError("LAPACK getrs: illegal argument " + std::to_string(-info));
}

template class DenseLu<double>;
template class DenseLu<std::complex<double>>;

} // namespace davit::bem
