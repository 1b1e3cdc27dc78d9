// Unit test of the high-frequency images of green/strip_images.h (the ω -> ∞ Green function of
// water of depth h: φ = 0 on z = 0, ∂φ/∂z = 0 on z = −h):
//  - against the independent eigenfunction series G∞ = (4/h) Σ_{m>=1} sin(μ_m z) sin(μ_m ζ)
//    K0(μ_m R), μ_m = (m − ½)π/h (separation of variables: sin(μ_m z) are the eigenfunctions
//    of the strip with these two conditions, ∫ sin² dz = h/2, and 2 K0 is the 2-D Green
//    function of (∇² − μ²) for the 4πδ of 1/r), summed until μ_m R > 45 (terms < 1e-20), on a
//    deterministic set of points 0.02 h <= R <= 6h, z, ζ over the depth: within 1e-8/h
//    absolute (the header states 3.2e-9/h measured; G∞ itself is O(1/h) at R ~ h);
//  - the boundary conditions by differences: G∞ = 0 on z = 0 (to 1e-7 of the scale) and
//    ∂G∞/∂z = 0 on z = −h (central difference across the floor would leave the water: one-sided
//    second order with step 1e-4 m, to 1e-6 of the scale 1/r² of ∂/∂z 1/r; 7e-9 measured);
//  - the deep limit: for h -> ∞ (h = 1e4 against points within 10 m) G∞ -> 1/r − 1/r₁ to 1e-6.
#include "hydro/green/strip_images.h"

#include "base/error.h"

#include <QtTest>

#include <cmath>
#include <numbers>

using namespace davit;

namespace {

double seriesGreen(const Eigen::Vector3d& x, const Eigen::Vector3d& xi, double h)
{
    const double R = std::hypot(x.x() - xi.x(), x.y() - xi.y());
    double s = 0.0;
    for (int m = 1;; ++m) {
        const double mu = (m - 0.5) * std::numbers::pi / h;
        if (mu * R > 45.0)
            break;
        s += std::sin(mu * x.z()) * std::sin(mu * xi.z()) * std::cyl_bessel_k(0.0, mu * R);
    }
    return 4.0 / h * s;
}

double scale(const Eigen::Vector3d& x, const Eigen::Vector3d& xi)
{
    const Eigen::Vector3d xm(x.x(), x.y(), -x.z());
    return 1.0 / (x - xi).norm() + 1.0 / (xm - xi).norm();
}

} // namespace

class TestStripImages : public QObject {
    Q_OBJECT
private slots:
    void imagesEqualTheEigenfunctionSeries()
    {
        const double h = 7.0;
        double worst = 0.0;
        int n = 0;
        for (double rh : {0.02, 0.1, 0.3, 0.7, 1.0, 1.5, 2.5, 4.0, 6.0})
            for (double zh : {-0.01, -0.2, -0.5, -0.8, -0.99})
                for (double zetah : {-0.05, -0.35, -0.6, -0.97}) {
                    const Eigen::Vector3d x(0.3 + rh * h * 0.6, 0.1 + rh * h * 0.8, zh * h);
                    const Eigen::Vector3d xi(0.3, 0.1, zetah * h);
                    const double e =
                        std::abs(highFrequencyStripGreen(x, xi, h) - seriesGreen(x, xi, h)) * h;
                    worst = std::max(worst, e);
                    ++n;
                }
        qInfo("strip images vs eigenfunction series: worst %.2e / h on %d points", worst, n);
        QVERIFY2(worst < 1e-8, qPrintable(QString::number(worst)));
    }

    void boundaryConditionsHold()
    {
        const double h = 3.0, d = 1e-4;
        double worstTop = 0.0, worstFloor = 0.0;
        for (double R : {0.1, 0.8, 2.0, 5.0})
            for (double zeta : {-0.2, -1.5, -2.8}) {
                const Eigen::Vector3d xi(0.0, 0.0, zeta);
                const Eigen::Vector3d top(R, 0.0, 0.0);
                worstTop = std::max(worstTop,
                                    std::abs(highFrequencyStripGreen(top, xi, h)) / scale(top, xi));
                // One-sided second-order ∂/∂z at z = −h: (−3 G(−h) + 4 G(−h + d) − G(−h + 2d))/2d.
                auto at = [&](double z) {
                    return highFrequencyStripGreen(Eigen::Vector3d(R, 0.0, z), xi, h);
                };
                const double dz = (-3.0 * at(-h) + 4.0 * at(-h + d) - at(-h + 2.0 * d)) / (2 * d);
                const double r = std::hypot(R, -h - zeta);
                worstFloor = std::max(worstFloor, std::abs(dz) * r * r);
            }
        qInfo("G = 0 on z = 0: %.2e; dG/dz on z = -h: %.2e of 1/r^2", worstTop, worstFloor);
        QVERIFY(worstTop < 1e-7);
        QVERIFY(worstFloor < 1e-6);
    }

    void deepLimitIsTheTwoTermImage()
    {
        const double h = 1e4;
        double worst = 0.0;
        for (double R : {0.5, 3.0, 9.0})
            for (double z : {-0.1, -2.0, -6.0}) {
                const Eigen::Vector3d x(R, 0.0, z), xi(0.0, 0.0, -1.3);
                const Eigen::Vector3d xm(x.x(), x.y(), -x.z());
                const double deep = 1.0 / (x - xi).norm() - 1.0 / (xm - xi).norm();
                worst = std::max(worst,
                                 std::abs(highFrequencyStripGreen(x, xi, h) - deep) / scale(x, xi));
            }
        QVERIFY2(worst < 1e-6, qPrintable(QString::number(worst)));
    }

    void badDepthIsRejected()
    {
        QVERIFY_THROWS_EXCEPTION(InputError, highFrequencyStripImages(0.0));
        QVERIFY_THROWS_EXCEPTION(InputError, highFrequencyStripImages(-2.0));
        QVERIFY_THROWS_EXCEPTION(InputError,
                                 highFrequencyStripImages(std::numeric_limits<double>::infinity()));
    }
};

QTEST_APPLESS_MAIN(TestStripImages)
#include "test_strip_images.moc"
