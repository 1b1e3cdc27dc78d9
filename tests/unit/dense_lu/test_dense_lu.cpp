// Unit tests of the mixed-precision dense LU solve (core/hydro/bem/dense_lu.h).
//
// Systems A x = b with a prescribed 2-norm condition number κ₂ are built as A = U Σ V with
// U, V unitary (QR of Gaussian matrices, fixed seeds) and Σ log-spaced from 1 to 1/κ₂.
// Tolerances come from the backward-error bound: the refinement stops when
// ‖b − A x‖∞ <= ‖x‖∞ ‖A‖∞ ε √n (ε = 2⁻⁵³), i.e. a normwise backward error <= ε √n, so that
// the forward error is <= κ∞ ε √n (κ∞ = ‖A‖∞ ‖A⁻¹‖∞, computed here from the explicit inverse).
// A double LU solve has the same bound (growth factor ~1 for these matrices); the two answers
// therefore agree within 2 κ∞ ε √n, and each lies within κ∞ ε √n of the exact solution
// (x_exact is known: b = A x_exact is formed in double, adding ‖A‖‖x‖ε·n rounding at most,
// covered by a factor n on the bound for the comparison with x_exact).
#include "base/error.h"
#include "hydro/bem/dense_lu.h"

#include <Eigen/Dense>
#include <QtTest>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <limits>
#include <random>

using namespace davit;
using cd = std::complex<double>;

namespace {

constexpr double kEps = 0.5 * std::numeric_limits<double>::epsilon(); // 2⁻⁵³

Eigen::MatrixXcd gaussian(int rows, int cols, std::mt19937_64& rng)
{
    std::normal_distribution<double> g(0.0, 1.0);
    Eigen::MatrixXcd m(rows, cols);
    for (int j = 0; j < cols; ++j)
        for (int i = 0; i < rows; ++i)
            m(i, j) = cd(g(rng), g(rng));
    return m;
}

Eigen::MatrixXcd unitary(int n, std::mt19937_64& rng)
{
    Eigen::HouseholderQR<Eigen::MatrixXcd> qr(gaussian(n, n, rng));
    return qr.householderQ() * Eigen::MatrixXcd::Identity(n, n);
}

/// A with singular values log-spaced in [1/κ₂, 1].
Eigen::MatrixXcd conditioned(int n, double kappa, unsigned seed)
{
    std::mt19937_64 rng(seed);
    Eigen::VectorXd s(n);
    for (int i = 0; i < n; ++i)
        s(i) = std::pow(kappa, -double(i) / double(n - 1));
    return unitary(n, rng) * s.asDiagonal() * unitary(n, rng);
}

double infNorm(const Eigen::MatrixXcd& a)
{
    return a.cwiseAbs().rowwise().sum().maxCoeff();
}

double relDiff(const Eigen::MatrixXcd& a, const Eigen::MatrixXcd& b)
{
    return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

struct Solved {
    Eigen::MatrixXcd x;
    bool mixed = false;
    int corrections = 0;
    double rcond = 0.0;
};

/// Solves op(a) x = b with op = identity or transpose (the matrix is passed as stored).
Solved solveWith(const Eigen::MatrixXcd& stored, const Eigen::MatrixXcd& b, bool transposed,
                 bem::LuPrecision p)
{
    bem::DenseLu<cd> lu;
    lu.setPrecision(p);
    Eigen::MatrixXcd a = stored;
    lu.factorise(std::move(a), transposed);
    Solved s;
    s.rcond = lu.reciprocalCondition();
    s.x = b;
    lu.solve(s.x);
    s.mixed = lu.isMixed();
    s.corrections = lu.lastCorrections();
    return s;
}

} // namespace

class TestDenseLu : public QObject {
    Q_OBJECT

private slots:
    void mixedMatchesDouble_data()
    {
        QTest::addColumn<double>("kappa");
        QTest::addColumn<bool>("transposed");
        QTest::addRow("kappa 10") << 10.0 << false;
        QTest::addRow("kappa 10, transposed") << 10.0 << true;
        QTest::addRow("kappa 1e4") << 1e4 << false;
        QTest::addRow("kappa 1e4, transposed") << 1e4 << true;
    }
    void mixedMatchesDouble()
    {
        QFETCH(double, kappa);
        QFETCH(bool, transposed);
        const int n = 300, k = 8;
        const Eigen::MatrixXcd a = conditioned(n, kappa, 7);
        std::mt19937_64 rng(11);
        const Eigen::MatrixXcd xExact = gaussian(n, k, rng);
        const Eigen::MatrixXcd op = transposed ? Eigen::MatrixXcd(a.transpose()) : a;
        const Eigen::MatrixXcd b = op * xExact;
        const double kInf = infNorm(op) * infNorm(op.inverse());

        bem::resetDenseLuStatistics();
        const Solved m = solveWith(a, b, transposed, bem::LuPrecision::Automatic);
        const Solved d = solveWith(a, b, transposed, bem::LuPrecision::Double);
        QVERIFY(m.mixed);
        QVERIFY(!d.mixed);
        const bem::DenseLuStatistics st = bem::denseLuStatistics();
        QCOMPARE(st.mixedFactorisations, std::int64_t(1));
        QCOMPARE(st.fallbacks, std::int64_t(0));
        // Each correction divides the error by ~1/(κ ε_single); 30 is zcgesv's limit.
        QVERIFY2(m.corrections >= 1 && m.corrections <= 30,
                 qPrintable(QString::number(m.corrections)));

        const double bound = kInf * kEps * std::sqrt(double(n));
        const double dm = relDiff(m.x, d.x);
        qInfo("kappa2 %.0e kappaInf %.2e corrections %d  |x_mixed - x_double| / |x| = %.2e "
              "(bound %.2e)  |x_mixed - x_exact| = %.2e",
              kappa, kInf, m.corrections, dm, 2 * bound, relDiff(m.x, xExact));
        QVERIFY(dm <= 2 * bound);
        QVERIFY(relDiff(m.x, xExact) <= n * bound);
        QVERIFY(relDiff(d.x, xExact) <= n * bound);
        // The brief's target: the double-LU answer to ~1e-12 relative.
        QVERIFY(dm <= 1e-12 * std::max(1.0, kappa / 1e2));

        // Condition estimates (LAPACK xGECON) of the single and double factors: lower bounds of
        // the exact ‖A⁻¹‖₁, usually within a factor 3 (Higham, "Accuracy and Stability", 15.3);
        // perturbing A by ε_single κ (<= 1e-3 here) changes ‖A⁻¹‖ by as little.
        const double rcExact = 1.0 / (a.cwiseAbs().colwise().sum().maxCoeff() *
                                      a.inverse().cwiseAbs().colwise().sum().maxCoeff());
        for (double rc : {m.rcond, d.rcond}) {
            QVERIFY2(rc >= rcExact * (1 - 1e-3) && rc <= 3 * rcExact * (1 + 1e-3),
                     qPrintable(QString("rcond %1 exact %2").arg(rc).arg(rcExact)));
        }
    }

    // κ₂ = 1e9: single precision cannot solve it (κ ε_single ~ 60); the solver must notice and
    // factorise in double, giving the same answer as the double LU.
    void hopelessInSingleFallsBack()
    {
        const int n = 200, k = 3;
        const Eigen::MatrixXcd a = conditioned(n, 1e9, 3);
        std::mt19937_64 rng(5);
        const Eigen::MatrixXcd xExact = gaussian(n, k, rng);
        const Eigen::MatrixXcd b = a * xExact;
        const double kInf = infNorm(a) * infNorm(a.inverse());
        bem::resetDenseLuStatistics();
        const Solved m = solveWith(a, b, false, bem::LuPrecision::Automatic);
        const Solved d = solveWith(a, b, false, bem::LuPrecision::Double);
        QVERIFY(!m.mixed);
        QCOMPARE(bem::denseLuStatistics().fallbacks, std::int64_t(1));
        // The same double factorisation of the same matrix: the same answer to round-off of
        // the back-substitution order (none: identical calls), and within κ ε n of the truth.
        QVERIFY(relDiff(m.x, d.x) <= 1e-15);
        const double err = relDiff(m.x, xExact);
        qInfo("kappaInf %.2e  |x - x_exact| / |x| = %.2e  rcond %.2e", kInf, err, m.rcond);
        QVERIFY(err <= n * kInf * kEps * std::sqrt(double(n)));
        // The estimate (now from the double factors) reports the ill-conditioning: a lower
        // bound of the exact ‖A⁻¹‖₁, within a factor 3 (as in mixedMatchesDouble).
        const double rcExact = 1.0 / (a.cwiseAbs().colwise().sum().maxCoeff() *
                                      a.inverse().cwiseAbs().colwise().sum().maxCoeff());
        QVERIFY(m.rcond >= rcExact * (1 - 1e-3) && m.rcond <= 3 * rcExact * (1 + 1e-3));
    }

    // A row 1e-45 times smaller than the rest: it underflows to zero in the single copy (the
    // copy is scaled so that max |a_ij| ~ 1, and single precision ends at ~1.4e-45), which is
    // then singular: the double factorisation takes over. Row scaling leaves partial pivoting's
    // double solve accurate (κ of the row-equilibrated matrix is the unscaled one's).
    void underflowInSingleFallsBack()
    {
        const int n = 200;
        Eigen::MatrixXcd a = conditioned(n, 10.0, 9);
        a.row(17) *= 1e-46;
        std::mt19937_64 rng(6);
        const Eigen::MatrixXcd xExact = gaussian(n, 2, rng);
        const Eigen::MatrixXcd b = a * xExact;
        bem::resetDenseLuStatistics();
        const Solved m = solveWith(a, b, false, bem::LuPrecision::Automatic);
        QVERIFY(!m.mixed);
        QCOMPARE(bem::denseLuStatistics().fallbacks, std::int64_t(1));
        const Solved d = solveWith(a, b, false, bem::LuPrecision::Double);
        QVERIFY(relDiff(m.x, d.x) <= 1e-15);
        // κ = 10 after row equilibration: error ~ 10 ε √n, checked with the factor n margin.
        QVERIFY(relDiff(m.x, xExact) <= n * 10.0 * kEps * std::sqrt(double(n)));
    }

    // Uniformly huge or tiny matrices (beyond single precision's range) still run in single
    // precision thanks to the power-of-two scaling, and give the double answer.
    void scaledBeyondSingleRange()
    {
        const int n = 200;
        const Eigen::MatrixXcd a0 = conditioned(n, 100.0, 21);
        std::mt19937_64 rng(8);
        const Eigen::MatrixXcd xExact = gaussian(n, 2, rng);
        for (double s : {1e200, 1e-200}) {
            const Eigen::MatrixXcd a = a0 * s;
            const Eigen::MatrixXcd b = a * xExact * 1e100; // right-hand side out of range too
            const Solved m = solveWith(a, b, false, bem::LuPrecision::Automatic);
            const Solved d = solveWith(a, b, false, bem::LuPrecision::Double);
            QVERIFY(m.mixed);
            const double kInf = infNorm(a0) * infNorm(a0.inverse());
            QVERIFY(relDiff(m.x, d.x) <= 2 * kInf * kEps * std::sqrt(double(n)));
            QVERIFY(relDiff(m.x / 1e100, xExact) <= n * kInf * kEps * std::sqrt(double(n)));
            // reciprocalCondition is scale-free.
            QVERIFY(std::abs(m.rcond / d.rcond - 1.0) < 0.1);
        }
    }

    void realMatrices()
    {
        const int n = 250;
        std::mt19937_64 rng(4);
        std::normal_distribution<double> g(0.0, 1.0);
        Eigen::MatrixXd a(n, n), xExact(n, 4);
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                a(i, j) = g(rng) + (i == j ? 3.0 * std::sqrt(double(n)) : 0.0);
        for (int j = 0; j < 4; ++j)
            for (int i = 0; i < n; ++i)
                xExact(i, j) = g(rng);
        for (bool transposed : {false, true}) {
            const Eigen::MatrixXd op = transposed ? Eigen::MatrixXd(a.transpose()) : a;
            const Eigen::MatrixXd b = op * xExact;
            const double kInf = op.cwiseAbs().rowwise().sum().maxCoeff() *
                                op.inverse().cwiseAbs().rowwise().sum().maxCoeff();
            Eigen::MatrixXd xm = b, xd = b;
            bem::DenseLu<double> lum, lud;
            lud.setPrecision(bem::LuPrecision::Double);
            Eigen::MatrixXd c1 = a, c2 = a;
            lum.factorise(std::move(c1), transposed);
            lud.factorise(std::move(c2), transposed);
            lum.solve(xm);
            lud.solve(xd);
            QVERIFY(lum.isMixed());
            const double bound = kInf * kEps * std::sqrt(double(n));
            QVERIFY((xm - xd).cwiseAbs().maxCoeff() <= 2 * bound * xd.cwiseAbs().maxCoeff());
            QVERIFY((xm - xExact).cwiseAbs().maxCoeff() <=
                    n * bound * xExact.cwiseAbs().maxCoeff());
        }
    }

    void environmentForcesDouble()
    {
        const Eigen::MatrixXcd a = conditioned(150, 10.0, 2);
        const Eigen::MatrixXcd b = a * Eigen::MatrixXcd::Ones(150, 1);
        qputenv("DAVIT_LU", "double");
        const Solved d = solveWith(a, b, false, bem::LuPrecision::Automatic);
        qunsetenv("DAVIT_LU");
        const Solved m = solveWith(a, b, false, bem::LuPrecision::Automatic);
        QVERIFY(!d.mixed);
        QVERIFY(m.mixed);
    }

    // Small systems (< 128 unknowns) are factorised in double; errors are thrown as before.
    void smallAndSingular()
    {
        const Eigen::MatrixXcd a = conditioned(50, 10.0, 1);
        const Solved s =
            solveWith(a, a * Eigen::MatrixXcd::Ones(50, 1), false, bem::LuPrecision::Automatic);
        QVERIFY(!s.mixed);
        QVERIFY(relDiff(s.x, Eigen::MatrixXcd::Ones(50, 1)) < 1e-13);
        bem::DenseLu<cd> lu;
        Eigen::MatrixXcd z = Eigen::MatrixXcd::Zero(200, 200);
        QVERIFY_THROWS_EXCEPTION(NumericalError, lu.factorise(std::move(z)));
        Eigen::MatrixXcd nan = conditioned(200, 10.0, 1);
        nan(3, 4) = std::numeric_limits<double>::quiet_NaN();
        QVERIFY_THROWS_EXCEPTION(NumericalError, lu.factorise(std::move(nan)));
        // Exactly singular but nonzero (a zero row stays exactly zero under elimination):
        // singular in single precision, then in double, which throws.
        Eigen::MatrixXcd two = conditioned(200, 10.0, 1);
        two.row(5).setZero();
        QVERIFY_THROWS_EXCEPTION(NumericalError, lu.factorise(std::move(two)));
    }
};

QTEST_APPLESS_MAIN(TestDenseLu)
#include "test_dense_lu.moc"
